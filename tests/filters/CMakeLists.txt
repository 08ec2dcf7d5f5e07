# inkwell::filters tests, one executable per kind so that CTest labels slice them
# (ctest -L filters, ctest -L golden ...). OpenImageIO reaches the golden and sweep
# tests only: they read Blender's files directly, not through inkwell::gbuffer.
inkwell_add_gtest(inkwell_filters_unit_tests SHARDS 2 LABELS filters unit
  SOURCES kernels_test.cpp sobel_test.cpp ink_test.cpp ink_rules_test.cpp vector_isa_test.cpp
  LIBS inkwell::filters)
inkwell_add_gtest(inkwell_filters_error_tests LABELS filters error
  SOURCES error_test.cpp
  LIBS inkwell::filters)
inkwell_add_gtest(inkwell_filters_golden_tests LABELS filters golden
  SOURCES golden_sobel_test.cpp
  LIBS inkwell::filters OpenImageIO::OpenImageIO)
inkwell_add_gtest(inkwell_filters_sweep_tests LABELS filters sweep
  WHOLE_SCENE "InkSweep.StricterThresholdsNeverAddInkOnSuzanneTrio:InkSweep.StricterThresholdsNeverAddInkOnMechanical:InkSweep.StricterThresholdsNeverAddInkOnOpen:InkInvariance.SuzanneTrio:InkInvariance.Mechanical:InkInvariance.Open:InkInvariance.Bunny:InkInvariance.Far"
  SOURCES sweep_test.cpp ink_invariance_test.cpp
  LIBS inkwell::filters OpenImageIO::OpenImageIO)
# Packed G-buffer formats: codec bounds, hard cases, and a check on the public bunny / far scenes
# (read with OpenImageIO directly, like the golden tests; skipped without ../shared).
inkwell_add_gtest(inkwell_filters_format_tests LABELS filters unit
  SOURCES packed_format_test.cpp packed_format_cases_test.cpp packed_format_scene_test.cpp
  LIBS inkwell::filters OpenImageIO::OpenImageIO)
# Ink hard cases: non-finite and extreme inputs, tiny images, the OpenEXR test images as planes.
inkwell_add_gtest(inkwell_filters_ink_hard_cases_tests LABELS filters unit
  SOURCES ink_hard_cases_test.cpp
  LIBS inkwell::filters OpenImageIO::OpenImageIO)
