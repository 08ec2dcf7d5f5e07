// Double-precision 3-vector helpers shared by the silhouette geometry builders (private to
// inkwell_gl). Double: view-space coordinates reach 1e18 and the facing test compares signs.
#pragma once

#include <inkwell/scene/scene.h>

#include <array>
#include <cmath>

namespace inkwell::gl::detail::sil {

using Vec3 = std::array<double, 3>;
constexpr double kMaxView = 1e18;  // as gbuffer_pass_internal.h's kMaxViewCoordinate

inline Vec3 transform_point(const scene::Mat4& m, const float* p) {
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}

/// Finite and within kMaxView: the rasteriser's float can hold it without overflow.
inline bool usable(const Vec3& p) {
  for (double c : p)
    if (!std::isfinite(c) || std::abs(c) > kMaxView) return false;
  return true;
}

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// v / |v|, or 0 when |v| is 0 or not finite (degenerate faces: no direction, never NaN).
inline Vec3 unit_or_zero(const Vec3& v) {
  const double l = std::sqrt(dot(v, v));
  if (!(l > 0) || !std::isfinite(l)) return {0, 0, 0};
  return {v[0] / l, v[1] / l, v[2] / l};
}

inline void put(float* dst, const Vec3& v) {
  for (int i = 0; i < 3; ++i) dst[i] = static_cast<float>(v[i]);
}

}  // namespace inkwell::gl::detail::sil
