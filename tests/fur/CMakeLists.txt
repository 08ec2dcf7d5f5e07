# inkwell::fur: the shading formulas against a double-precision reference at the hard points,
# the procedural shell/fin textures (reproducibility, analytic coverage, wrap), and loading a
# shell stack from PNGs (written here with OpenImageIO directly, so the expected texels are exact).
inkwell_add_gtest(inkwell_fur_tests LABELS fur unit
  SOURCES shading_test.cpp textures_test.cpp strands_test.cpp load_shell_stack_test.cpp fur_pass_params_test.cpp
  LIBS inkwell::fur inkwell::gbuffer OpenImageIO::OpenImageIO)
