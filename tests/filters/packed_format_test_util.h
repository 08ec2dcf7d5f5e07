// Reference bounds and inputs for the packed-format tests, derived in double
// precision from the design's formulas (packed_format.h), never from the code:
//   normal: step 2/N in [-1, 1], round to nearest -> |n' - n| <= h = 1/N;
//           renormalised unit input -> <= (1 + sqrt 3) h / (1 - sqrt 3 h).
//   depth:  ln z, code step L / N with L = ln(far / near), half of it L / (2N) ->
//           |z' - z| / z <= exp(L / (2N)) - 1 at every depth.
#pragma once

#include <inkwell/filters/packed_format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace inkwell::test {

constexpr double kFloatSlack = 1.2e-7;  // one float32 rounding of a decoded value (relative or on [-1, 1])

inline double max_code(filters::GBufferFormat f) { return f == filters::GBufferFormat::Rgba8 ? 255.0 : 65535.0; }

inline const std::vector<filters::GBufferFormat>& rgba_formats() {
  static const std::vector<filters::GBufferFormat> f = {filters::GBufferFormat::Rgba8,
                                                        filters::GBufferFormat::Rgba16};
  return f;
}

inline const std::vector<filters::GBufferFormat>& all_formats() {
  static const std::vector<filters::GBufferFormat> f = {
      filters::GBufferFormat::Float32, filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8};
  return f;
}

/// Half a quantization step of a normal component on [-1, 1]: 1/N.
inline double normal_half_step(filters::GBufferFormat f) { return 1.0 / max_code(f); }

/// Component error bound after renormalising a unit normal whose raw components err by <= h.
inline double renormalised_bound(double h) {
  const double s3 = std::sqrt(3.0);
  return (1 + s3) * h / (1 - s3 * h);
}

/// Relative depth error bound at true depth z for the range [near, far] with N codes: the log
/// code rounds ln z to within L / (2N) (L = ln(far / near)), so z' / z is within exp(+-L / (2N)).
/// The same at every depth (z is kept for the call sites' sake).
inline double depth_bound(double /*z*/, double near_d, double far_d, double N) {
  return std::expm1(std::log(far_d / near_d) / (2 * N));
}

/// The worst case of depth_bound over the range (every depth's).
inline double global_depth_bound(double near_d, double far_d, double N) { return depth_bound(far_d, near_d, far_d, N); }

/// A 1-row depth plane holding `depths`.
inline PlaneF row_plane(const std::vector<double>& depths) {
  PlaneF p(static_cast<int>(depths.size()), 1, 1);
  for (size_t i = 0; i < depths.size(); ++i) p.data[i] = static_cast<float>(depths[i]);
  return p;
}

/// Geometric ramp of n >= 2 depths from lo to hi (both included), rounded to float.
inline std::vector<double> geometric_ramp(double lo, double hi, int n) {
  std::vector<double> z(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) z[static_cast<size_t>(i)] = lo * std::pow(hi / lo, i / double(n - 1));
  z.front() = lo;
  z.back() = hi;
  for (double& v : z) v = static_cast<float>(v);
  return z;
}

}  // namespace inkwell::test
