# The in-tree build of samples/embed runs as a test, so the sample never rots.
if(TARGET embed_ink)
  add_test(NAME samples.embed_ink COMMAND embed_ink)
  set_tests_properties(samples.embed_ink PROPERTIES LABELS "compositor;unit" PASS_REGULAR_EXPRESSION "silhouette [1-9]")
endif()
# The turntable sample, two small frames: they exist and differ (the bunny turned), so the
# script keeps up with the fur sample and the scene it edits.
if(TARGET inkwell AND TARGET inkwell_gl)
  add_test(NAME samples.turntable
           COMMAND bash -c "out=$(mktemp -d) && INKWELL=$<TARGET_FILE:inkwell> bash ${PROJECT_SOURCE_DIR}/samples/turntable/turntable.sh \"$out\" 2 160x90 && test -s \"$out/fur.0001.png\" && test -s \"$out/fur.0002.png\" && ! cmp -s \"$out/fur.0001.png\" \"$out/fur.0002.png\"; rc=$?; rm -rf \"$out\"; exit $rc")
  set_tests_properties(samples.turntable PROPERTIES LABELS "gl;fur;samples" TIMEOUT 120)
endif()
# The Python sample (samples/python/crease_sweep.py) against the module in the build tree: fewer
# crease pixels at every larger angle is what it prints, and it writes both images.
if(TARGET inkwell_python)
  add_test(NAME samples.python
           COMMAND bash -c "out=$(mktemp -d) && PYTHONPATH=${CMAKE_BINARY_DIR}/python ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/samples/python/crease_sweep.py -o \"$out\" && test -s \"$out/strip.png\" && test -s \"$out/inked.png\"; rc=$?; rm -rf \"$out\"; exit $rc")
  set_tests_properties(samples.python PROPERTIES LABELS "python;samples" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "crease_deg= 90: ink pixels +[0-9]+, crease pixels +[0-9]+\ncrease_sweep: wrote")
endif()
