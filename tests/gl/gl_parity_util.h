// Comparing a GLSL result with the OpenCV one under a derived float32 bound.
//
// Bound (u = 2^-24, the unit roundoff of float32). Let n be the larger tap count of the two
// axes and S(x, y) = sum_{i,j} |wx_i * wy_j * v(x+i-r, y+j-r)| (replicated border), computed
// here in double. Each path computes h_j = sum_i wx_i v_ij in float, then r = sum_j wy_j h_j.
// A float dot product of n terms (any order, fused or not, OpenCV's pairing of symmetric taps
// included) errs by at most gamma_n * sum|terms|, gamma_n = n u / (1 - n u) ~ n u (Higham 3.1).
// Horizontal: |dh_j| <= n u sum_i |wx_i v_ij|. Vertical, with perturbed inputs:
// |dr| <= sum_j |wy_j| |dh_j| + n u sum_j |wy_j h_j| <= 2 n u S (to first order). Two paths
// that each obey this differ by at most 4 n u S. With normalize both divide by s: OpenCV's
// division is correctly rounded (u), GLSL's a / b may err by 2.5 ulp (GLSL 4.50 §4.7.1; 5 u
// relative), so |d| <= (4 n u S + 6 u |r|) / s <= (4 n + 6) u S / s, since |r| <= S.
// Products or sums that fall below FLT_MIN may be flushed to zero on the GL side: at most
// 2 n^2 values each lose < FLT_MIN, so an absolute 2 n^2 FLT_MIN is added (negligible unless
// the data is subnormal). The weights of kernel_weights are small integers (exact in float)
// and any float taps are passed to both paths as the same floats, so only rounding differs.
#pragma once

#include <inkwell/gbuffer/plane.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace inkwell::test {

struct ParityStats {
  double max_abs = 0;    ///< max |gl - cpu|
  double max_ratio = 0;  ///< max |gl - cpu| / bound (must be <= 1)
  size_t violations = 0;
  std::string first_violation;
};

/// S(x, y, c) of the header, in double, for taps ax (along x) and ay (along y).
inline std::vector<double> abs_term_sum(const PlaneF& v, const std::vector<float>& ax, const std::vector<float>& ay) {
  const int rx = static_cast<int>(ax.size() / 2), ry = static_cast<int>(ay.size() / 2);
  const int w = v.width, h = v.height, ch = v.channels;
  std::vector<double> row(static_cast<size_t>(w) * h * ch), out(row.size());
  for (int y = 0; y < h; ++y)  // horizontal sum of |wx v|
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c) {
        double s = 0;
        for (size_t i = 0; i < ax.size(); ++i) {
          const int sx = std::clamp(x + static_cast<int>(i) - rx, 0, w - 1);
          s += std::abs(static_cast<double>(ax[i]) * v.at(sx, y, c));
        }
        row[(static_cast<size_t>(y) * w + x) * ch + c] = s;
      }
  for (int y = 0; y < h; ++y)  // vertical sum of |wy| * that
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c) {
        double s = 0;
        for (size_t j = 0; j < ay.size(); ++j) {
          const int sy = std::clamp(y + static_cast<int>(j) - ry, 0, h - 1);
          s += std::abs(static_cast<double>(ay[j])) * row[(static_cast<size_t>(sy) * w + x) * ch + c];
        }
        out[(static_cast<size_t>(y) * w + x) * ch + c] = s;
      }
  return out;
}

/// Compares gl with cpu value by value under the header's bound; `divisor` = 1 or step_response.
/// Values whose S exceeds `s_max` are left out (to report, say, depth away from the background).
inline ParityStats compare(const PlaneF& gl, const PlaneF& cpu, const std::vector<double>& S, size_t taps,
                           double divisor, bool normalized, double s_max = HUGE_VAL) {
  constexpr double u = 1.0 / 16777216.0;  // 2^-24
  const double n = static_cast<double>(taps);
  const double k = 4 * n + (normalized ? 6 : 0);
  const double floor_abs = 2 * n * n * FLT_MIN;
  ParityStats st;
  if (gl.data.size() != cpu.data.size() || gl.width != cpu.width || gl.channels != cpu.channels) {
    st.violations = 1;
    st.first_violation = "shape differs";
    return st;
  }
  for (size_t i = 0; i < gl.data.size(); ++i) {
    if (S[i] > s_max) continue;
    const double d = std::abs(static_cast<double>(gl.data[i]) - cpu.data[i]);
    const double bound = k * u * S[i] / divisor + floor_abs;
    st.max_abs = std::max(st.max_abs, d);
    st.max_ratio = std::max(st.max_ratio, d / bound);
    if (d > bound && st.violations++ == 0) {
      const size_t p = i / static_cast<size_t>(gl.channels);
      char buf[256];
      std::snprintf(buf, sizeof buf, "pixel (%zu, %zu) channel %zu: gl %.9g cpu %.9g |d| %.3g > bound %.3g",
                    p % static_cast<size_t>(gl.width), p / static_cast<size_t>(gl.width),
                    i % static_cast<size_t>(gl.channels), gl.data[i], cpu.data[i], d, bound);
      st.first_violation = buf;
    }
  }
  return st;
}

}  // namespace inkwell::test
