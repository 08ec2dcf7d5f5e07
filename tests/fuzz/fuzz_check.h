// FUZZ_CHECK: a property the code under test promises, checked on fuzzed input.
// A failure prints the values and aborts, so libFuzzer keeps the input as a crash
// and a replay (regressions/<target>/) fails loudly in the normal test suite.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace inkwell::fuzz {

[[noreturn]] inline void check_failed(const char* expr, const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "fuzz property failed: %s:%d: %s%s%s\n", file, line, expr, what.empty() ? "" : ": ",
               what.c_str());
  std::abort();
}

/// INKWELL_FUZZ_VERBOSE=1: targets print what each stage answered (for triage of one input).
inline bool verbose() {
  static const bool on = [] {
    const char* v = std::getenv("INKWELL_FUZZ_VERBOSE");
    return v && *v && std::string(v) != "0";
  }();
  return on;
}

inline void note(const std::string& stage, const std::string& what) {
  if (verbose()) std::fprintf(stderr, "  %s: %s\n", stage.c_str(), what.c_str());
}

}  // namespace inkwell::fuzz

#define FUZZ_CHECK(cond, what)                                                    \
  do {                                                                            \
    if (!(cond)) ::inkwell::fuzz::check_failed(#cond, __FILE__, __LINE__, (what)); \
  } while (0)
