// What the benches share: a stopwatch, the median of a run's timings, where ../shared/data is;
// bench_sample.h adds a sample scene of the repository with an offscreen context (GL benches).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef INKWELL_BENCH_SHARED_DATA  // inkwell_add_bench(... SHARED_DATA) compiles the real path in
#define INKWELL_BENCH_SHARED_DATA "../shared/data"
#endif

namespace inkwell::bench {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The shared data folder: `arg` when given, else $INKWELL_SHARED_DATA, else the path compiled in.
inline std::string shared_data_root(const char* arg) {
  if (arg && *arg) return arg;
  const char* env = std::getenv("INKWELL_SHARED_DATA");
  return env && *env ? env : INKWELL_BENCH_SHARED_DATA;
}

/// The upper median (v is not empty).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace inkwell::bench
