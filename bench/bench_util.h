// What the benches share: a stopwatch, the median of a run's timings, and (GL benches, which
// link inkwell::gl and inkwell::scene) a sample scene of the repository with an offscreen context.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace inkwell::bench {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The upper median (v is not empty).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace inkwell::bench
