inkwell_add_gtest(cli_tests
  LABELS cli error
  SOURCES cli_test.cpp cli_renderers_test.cpp
  LIBS inkwell::gbuffer OpenImageIO::OpenImageIO)
add_dependencies(cli_tests inkwell)
