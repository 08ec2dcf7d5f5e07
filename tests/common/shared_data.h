// Locating ../shared/data from a test. A user's clone has no ../shared: tests
// that need it skip and say so. Under CI (CI=true) its absence is a failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace inkwell::test {

inline std::string shared_data_dir() {
  const char* env = std::getenv("INKWELL_SHARED_DATA");
  return env ? env : "";
}

inline bool running_under_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

/// Path of `relative` inside the shared data folder, or "" if it is missing.
inline std::string shared_path(const std::string& relative) {
  const std::string root = shared_data_dir();
  if (root.empty()) return "";
  std::filesystem::path p = std::filesystem::path(root) / relative;
  return std::filesystem::exists(p) ? p.string() : "";
}

inline std::string source_dir() {
  const char* env = std::getenv("INKWELL_SOURCE_DIR");
  return env ? env : ".";
}

}  // namespace inkwell::test

/// Put `path` (a std::string) to the shared file `relative`, or skip / fail the test.
#define INKWELL_REQUIRE_SHARED(path, relative)                                              \
  std::string path = ::inkwell::test::shared_path(relative);                                \
  if (path.empty()) {                                                                       \
    if (::inkwell::test::running_under_ci()) {                                              \
      FAIL() << "CI=true but shared data is missing: " << (relative)                        \
             << " (INKWELL_SHARED_DATA=" << ::inkwell::test::shared_data_dir() << ")";     \
    }                                                                                       \
    GTEST_SKIP() << "shared data not found: " << (relative) << " (no ../shared in this clone)"; \
  }
