# gbuffer tests. Test code may use OIIO directly (to write synthetic files and
# to read reference values independently of the code under test).
set(INKWELL_GBUFFER_TEST_LIBS inkwell::gbuffer OpenImageIO::OpenImageIO)

inkwell_add_gtest(gbuffer_unit_tests LABELS gbuffer unit
  SOURCES gbuffer_test.cpp pass_presets_test.cpp depth_convention_test.cpp cryptomatte_test.cpp
  LIBS ${INKWELL_GBUFFER_TEST_LIBS})
inkwell_add_gtest(gbuffer_exr_tests LABELS gbuffer unit error
  SOURCES exr_read_test.cpp exr_lossy_test.cpp exr_layers_test.cpp exr_cryptomatte_test.cpp image_write_test.cpp camera_test.cpp render_camera_test.cpp gbuffer_write_test.cpp
  LIBS ${INKWELL_GBUFFER_TEST_LIBS})
inkwell_add_gtest(gbuffer_golden_tests LABELS gbuffer golden
  SOURCES exr_real_test.cpp
  LIBS ${INKWELL_GBUFFER_TEST_LIBS})
