// Shapes and checks of the silhouette tests: a closed cube with outward winding, pixel counts,
// and the analytic outline of a sphere seen by a pinhole.
#pragma once

#include <inkwell/gl/silhouette_pass.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

namespace inkwell::test {

/// Axis-aligned cube of half size h around c, 12 triangles, counter-clockwise seen from outside,
/// 8 shared vertices (every edge manifold).
inline scene::TriangleMesh cube(const Vec3d& c, double h) {
  scene::TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back(float(c[0] + ((i & 1) ? h : -h)));
    m.positions.push_back(float(c[1] + ((i & 2) ? h : -h)));
    m.positions.push_back(float(c[2] + ((i & 4) ? h : -h)));
  }
  // Quads (outward CCW) split into two triangles each.
  const std::uint32_t q[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : q) {
    for (std::uint32_t v : {f[0], f[1], f[2], f[0], f[2], f[3]}) m.indices.push_back(v);
    for (int k = 0; k < 2; ++k) m.object_id.push_back(1), m.material_id.push_back(1);
  }
  return m;
}

inline size_t inked(const PlaneF& p) {
  size_t n = 0;
  for (float v : p.data) n += v > 0.5f ? 1 : 0;
  return n;
}

inline size_t non_finite(const PlaneF& p) {
  size_t n = 0;
  for (float v : p.data) n += std::isfinite(v) ? 0 : 1;
  return n;
}

/// Any ink within `r` pixels (square) of pixel (x, y).
inline bool ink_near(const PlaneF& p, int x, int y, int r) {
  for (int yy = y - r; yy <= y + r; ++yy)
    for (int xx = x - r; xx <= x + r; ++xx)
      if (xx >= 0 && yy >= 0 && xx < p.width && yy < p.height && p.at(xx, yy) > 0.5f) return true;
  return false;
}

/// Every line the result holds (lines, creases, materials): what Freestyle's line set draws.
inline PlaneF all_ink(const gl::SilhouetteResult& r) {
  PlaneF ink = r.lines;
  for (size_t i = 0; i < ink.data.size(); ++i)
    ink.data[i] = std::max({ink.data[i], r.creases.data[i], r.materials.data[i]});
  return ink;
}

inline gl::SilhouetteResult render(const scene::Scene& s, const gbuffer::Camera& cam,
                                   const gl::SilhouetteParams& p) {
  gl::SilhouetteResult r;
  gl::Context* ctx = test_context();
  if (!ctx) return r;
  const Status st = gl::render_silhouettes(*ctx, s, cam, p, r);
  EXPECT_TRUE(st.ok()) << st.message();
  return r;
}

inline gl::SilhouetteParams method(gl::SilhouetteMethod m, float width = 2) {
  gl::SilhouetteParams p;
  p.method = m;
  p.width_px = width;
  return p;
}

}  // namespace inkwell::test
