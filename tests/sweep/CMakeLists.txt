# Parameter sweeps (inkwell sweep), the line scorer they report and the reference reader.
# The scorer is checked against shared/tools/ink_score.py (python3-opencv) on real data.
inkwell_add_gtest(sweep_line_score_tests LABELS filters unit
  SOURCES line_score_test.cpp line_score_parity_test.cpp
  LIBS inkwell::filters inkwell::gbuffer OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
add_dependencies(sweep_line_score_tests inkwell)
inkwell_add_gtest(sweep_image_read_tests LABELS gbuffer unit
  SOURCES image_read_test.cpp
  LIBS inkwell::gbuffer OpenImageIO::OpenImageIO)
inkwell_add_gtest(sweep_tests LABELS compositor sweep
  SOURCES sweep_test.cpp sweep_errors_test.cpp
  LIBS inkwell::compositor nlohmann_json::nlohmann_json)
add_dependencies(sweep_tests inkwell)
inkwell_add_gtest(sweep_cli_tests LABELS cli sweep
  SOURCES sweep_cli_test.cpp
  LIBS inkwell::gbuffer)
add_dependencies(sweep_cli_tests inkwell)
