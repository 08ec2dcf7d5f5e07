// Locating ../shared/data from a test. A user's clone has no ../shared: tests
// that need it skip and say so. Under CI (CI=true) its absence is a failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace inkwell::test {

#ifndef INKWELL_SHARED_DATA_DEFAULT
#define INKWELL_SHARED_DATA_DEFAULT ""
#endif
#ifndef INKWELL_SOURCE_DIR_DEFAULT
#define INKWELL_SOURCE_DIR_DEFAULT "."
#endif
#ifndef INKWELL_CLI_DEFAULT
#define INKWELL_CLI_DEFAULT "inkwell"
#endif

/// The environment variable wins over the path CMake compiled in.
inline std::string env_or(const char* name, const char* fallback) {
  const char* env = std::getenv(name);
  return env && *env ? env : fallback;
}

inline std::string shared_data_dir() { return env_or("INKWELL_SHARED_DATA", INKWELL_SHARED_DATA_DEFAULT); }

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

inline std::string source_dir() { return env_or("INKWELL_SOURCE_DIR", INKWELL_SOURCE_DIR_DEFAULT); }

/// The inkwell executable under test.
inline std::string cli_path() { return env_or("INKWELL_CLI", INKWELL_CLI_DEFAULT); }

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
