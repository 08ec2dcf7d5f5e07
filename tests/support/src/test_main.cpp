// The test executables' main: GoogleTest's, except that a run in which nothing failed but some
// case skipped exits with $INKWELL_TEST_SKIP_CODE when it is set (ctest's SKIP_RETURN_CODE): a
// whole-executable ctest test that holds a skip is then reported "Skipped", never "Passed"
// (tests/CMakeLists.txt). The skipped cases are the "[  SKIPPED ]" lines of its output.
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  const char* code = std::getenv("INKWELL_TEST_SKIP_CODE");
  if (rc == 0 && code && *code && ::testing::UnitTest::GetInstance()->skipped_test_count() > 0) {
    return std::atoi(code);
  }
  return rc;
}
