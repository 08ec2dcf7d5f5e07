inkwell_add_gtest(cli_tests
  LABELS cli error
  SOURCES cli_test.cpp
  LIBS OpenImageIO::OpenImageIO)
add_dependencies(cli_tests inkwell)
