inkwell_add_gtest(cli_tests SHARDS 2
  LABELS cli error
  SOURCES cli_test.cpp cli_renderers_test.cpp cli_color_test.cpp cli_production_test.cpp
  LIBS inkwell::gbuffer inkwell::filters OpenImageIO::OpenImageIO)
add_dependencies(cli_tests inkwell)
