# Golden tests against a real line renderer: the default graph's ink on every scene
# of ../shared/data/scenes, ONE parameter set for all, scored by
# ../shared/tools/ink_score.py against Blender Freestyle (F1 within 2 px).
# Floors: the mean F1 published for the default parameters over the public scenes minus 0.01
# (--mean-floor), and a per-scene floor; without ids each public scene must beat the tuned-once
# Sobel peer. The per-scene floor is 0.94: `far` scores 0.948 with creases sampled 1 px from the
# centre, the default chosen over all 17 scenes (docs/ink-lines.md, "Crease").
add_test(NAME golden.ink_f1.with_ids
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/score_scenes.py $<TARGET_FILE:inkwell>
                 --mode ids --mean-floor 0.972 --scene-floor 0.94)
add_test(NAME golden.ink_f1.normal_depth_only
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/score_scenes.py $<TARGET_FILE:inkwell> --mode noids)
set_tests_properties(golden.ink_f1.with_ids golden.ink_f1.normal_depth_only PROPERTIES
                     LABELS "golden;filters" SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "${INKWELL_TEST_ENV}")

# Every composite output stays what the recorded build wrote (same_outputs.py; pixels hashed):
# one test per scene so that ctest -j runs them side by side. "sample" and "render" need no
# shared data.
foreach(scene sample render bunny far mechanical open suzanne_trio suzanne_trio_1080p)
  add_test(NAME golden.same_outputs.${scene}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/same_outputs.py $<TARGET_FILE:inkwell> --scene ${scene})
  set_tests_properties(golden.same_outputs.${scene} PROPERTIES LABELS "golden;compositor" SKIP_RETURN_CODE 77
                       TIMEOUT 600 ENVIRONMENT "${INKWELL_TEST_ENV}")
endforeach()

# Ink per edge type on every public scene and tests/scenes (score_ink_types.py, with
# ../shared/tools/ink_types_score.py): fails when a figure drops more than 0.01 below the one
# published in report/ink_types.json (bench/report.py --only "ink types" writes it).
add_test(NAME golden.ink_types
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/score_ink_types.py --cli $<TARGET_FILE:inkwell>
                 --public --corpus --check ${PROJECT_SOURCE_DIR}/report/ink_types.json)
set_tests_properties(golden.ink_types PROPERTIES LABELS "golden;filters" SKIP_RETURN_CODE 77 TIMEOUT 900 COST 100
                     ENVIRONMENT "${INKWELL_TEST_ENV}")
