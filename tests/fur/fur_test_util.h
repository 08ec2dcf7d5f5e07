// Helpers for the fur tests: hand-made strand sets and an independent, brute-force reference
// of the coverage rule in fur_textures.h (every texel against every strand, the nearest of the
// 9 periodic images, in double).
#pragma once

#include <inkwell/fur/fur_textures.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace inkwell::fur::test {

struct StrandSpec {
  float x, y, length, tint;
};

inline Strands hand_strands(int size, float thickness, std::initializer_list<StrandSpec> list) {
  Strands s;
  s.texture_size = size;
  s.thickness_texels = thickness;
  for (const StrandSpec& st : list) {
    s.x.push_back(st.x);
    s.y.push_back(st.y);
    s.length.push_back(st.length);
    s.tint.push_back(st.tint);
  }
  return s;
}

/// Toroidal distance from (px, py) to (qx, qy) on an n x n tile: the nearest of the 9 images.
inline double torus_distance(double px, double py, double qx, double qy, int n) {
  double best = 1e300;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) best = std::min(best, std::hypot(px - (qx + i * n), py - (qy + j * n)));
  return best;
}

/// The best coverage of a texel and the tint that goes with it, plus how close the runner-up came.
struct RefTexel {
  double alpha = 0, tint = 0, runner_up = 0;
};

inline void ref_take(RefTexel& t, double a, double tint) {
  if (a <= 0) return;
  if (a > t.alpha || (a == t.alpha && tint > t.tint)) {
    t.runner_up = t.alpha;
    t.alpha = a;
    t.tint = tint;
  } else {
    t.runner_up = std::max(t.runner_up, a);
  }
}

/// Reference shell texel (tx, ty) at relative height h (h > 0: no skin handling).
inline RefTexel ref_shell_texel(const Strands& s, double h, int tx, int ty) {
  RefTexel t;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!(h < s.length[i])) continue;
    const double r = s.thickness_texels * (1 - h / s.length[i]);
    const double d = torus_distance(tx + 0.5, ty + 0.5, s.x[i], s.y[i], s.texture_size);
    ref_take(t, std::clamp(r - d + 0.5, 0.0, 1.0), s.tint[i]);
  }
  return t;
}

inline bool same_bits(const PlaneF& a, const PlaneF& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         std::memcmp(a.data.data(), b.data.data(), a.bytes()) == 0;
}

}  // namespace inkwell::fur::test
