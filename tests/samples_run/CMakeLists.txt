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
