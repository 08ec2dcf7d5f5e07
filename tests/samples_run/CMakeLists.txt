# The in-tree build of samples/embed runs as a test, so the sample never rots.
if(TARGET embed_ink)
  add_test(NAME samples.embed_ink COMMAND embed_ink)
  set_tests_properties(samples.embed_ink PROPERTIES LABELS "compositor;unit" PASS_REGULAR_EXPRESSION "silhouette [1-9]")
endif()
