inkwell_add_gtest(compositor_unit_tests
  LABELS compositor unit
  SOURCES blend_test.cpp frames_test.cpp params_test.cpp run_test.cpp sample_graphs_test.cpp
  LIBS inkwell::compositor inkwell::toon inkwell::fur)
inkwell_add_gtest(compositor_error_tests
  LABELS compositor error
  SOURCES graph_errors_test.cpp
  LIBS inkwell::compositor)
