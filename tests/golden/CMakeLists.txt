# Golden tests against a real line renderer: the default graph's ink on each
# public scene, scored by ../shared/tools/ink_score.py against Blender Freestyle
# (F1 within 2 px). Each floor is a regression guard set a little under the F1
# measured when it was last raised (README "Accuracy" has the measured figures).
set(INKWELL_GOLDEN_SCENES
  "bunny:0.92" "suzanne_trio:0.78" "mechanical:0.83" "open:0.91" "far:0.91" "suzanne_trio_1080p:0.70")
foreach(entry ${INKWELL_GOLDEN_SCENES})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 scene)
  list(GET parts 1 floor)
  add_test(NAME golden.ink_f1.${scene}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ink_f1.sh $<TARGET_FILE:inkwell> ${scene} ${floor})
  set_tests_properties(golden.ink_f1.${scene} PROPERTIES LABELS "golden;filters" SKIP_RETURN_CODE 77
                       TIMEOUT 300 ENVIRONMENT "${INKWELL_TEST_ENV}")
endforeach()
