# inkwell_test_support: what more than one test folder uses (include as <inkwell/test/...>):
# shared data and the CLI under test (shared_data.h, cli_run.h), scratch folders, the GL test
# context, the OpenImageIO readers of Blender's files, the filters/ink helpers and references,
# the render tests' meshes and ray caster, the G-buffer and toon pass cases the GL tests share,
# the hard G-buffer graphs run on, and the ink hard-case table every backend runs.
# Header-only (INTERFACE): a helper's dependencies (inkwell::gl, OpenImageIO) stay with the test
# targets that include it, so a CPU test links no GL. inkwell_add_gtest links it to every test.
add_library(inkwell_test_support INTERFACE)
target_include_directories(inkwell_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(inkwell_test_support INTERFACE GTest::gtest)
# Paths are compiled in (an environment variable of the same name still wins, shared_data.h):
# gtest_discover_tests does not carry list-valued ENVIRONMENT properties reliably.
target_compile_definitions(inkwell_test_support INTERFACE
  INKWELL_SHARED_DATA_DEFAULT="${INKWELL_SHARED_DATA}"
  INKWELL_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}"
  INKWELL_CLI_DEFAULT="$<TARGET_FILE:inkwell>")

# main() of every inkwell_add_gtest executable (src/test_main.cpp): GoogleTest's, and a run
# with a skipped case exits with $INKWELL_TEST_SKIP_CODE.
add_library(inkwell_test_main STATIC src/test_main.cpp)
target_link_libraries(inkwell_test_main PUBLIC GTest::gtest)
