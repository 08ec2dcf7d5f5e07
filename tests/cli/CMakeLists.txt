inkwell_add_gtest(cli_tests SHARDS 2
  LABELS cli error
  SOURCES cli_test.cpp cli_renderers_test.cpp cli_color_test.cpp
  LIBS inkwell::gbuffer OpenImageIO::OpenImageIO)
add_dependencies(cli_tests inkwell)
