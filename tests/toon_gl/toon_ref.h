// Reference of the toon pass for the tests: the double-precision ray cast of render_test_util.h
// (for_each_hit) giving, per pixel centre, the barycentrics of the hit, the interpolated
// per-vertex N.L (what the GPU's varying holds), the facing sign, N.H, V.N.
#pragma once

#include <inkwell/gl/toon_pass.h>
#include <inkwell/scene/scene.h>

#include <array>
#include <cmath>
#include <limits>

#include <inkwell/test/render_test_util.h>

namespace inkwell::test {

struct ToonRef {
  bool hit = false;
  double margin = 1;      ///< smallest barycentric (distance to an edge, relative)
  double n_dot_l = 0;     ///< interpolated corner N.L, times the facing sign (per_vertex_light)
  double n_dot_l_fragment = 0;  ///< unit interpolated normal, turned toward the viewer, . L (the default)
  double n_dot_h = 0;     ///< unit interpolated normal (turned) . H, H = unit(L + V)
  double v_dot_n = 0;     ///< V . unit interpolated normal (turned), >= 0
  double facing_dot = 0;  ///< dot(view normal, view ray) before the flip (|.| small: ambiguous)
  int material = 0;
};

/// `light` = unit direction toward the light, world space. Corner normals are unit in world
/// space (tests use rigid or identity model matrices, as the upload normalises them).
inline ToonRef toon_ray_cast(const scene::Scene& s, const gbuffer::Camera& cam, int col, int row,
                             const Vec3d& light) {
  const Vec3d dir = pixel_ray(cam, col, row);
  ToonRef best;
  double best_t = std::numeric_limits<double>::infinity();
  for_each_hit(s, cam, dir, [&](const TriangleHit& hit) {
    if (hit.depth >= best_t) return;
    const scene::TriangleMesh& m = hit.inst.mesh;
    const scene::Mat4& model = hit.inst.model;
    const size_t t = hit.triangle;
    const double tt = hit.depth;
    best_t = tt;
    const Vec3d* pw = hit.world;
    Vec3d cn[3];
    for (int k = 0; k < 3; ++k) {
      if (m.corner_normals.empty()) {
        cn[k] = unit(cross(sub(pw[1], pw[0]), sub(pw[2], pw[0])));
      } else {
        const float* c = &m.corner_normals[t * 9 + k * 3];
        Vec3d w{0, 0, 0};
        for (int i = 0; i < 3; ++i) w[i] = model[i][0] * c[0] + model[i][1] * c[1] + model[i][2] * c[2];
        cn[k] = unit(w);
      }
    }
    double ndl = 0;
    Vec3d n{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      ndl += hit.b[k] * dot(cn[k], light);
      for (int i = 0; i < 3; ++i) n[i] += hit.b[k] * cn[k][i];
    }
    n = unit(n);
    Vec3d nv{0, 0, 0};
    for (int i = 0; i < 3; ++i) nv[i] = cam.view[i][0] * n[0] + cam.view[i][1] * n[1] + cam.view[i][2] * n[2];
    const Vec3d at{dir[0] * tt, dir[1] * tt, dir[2] * tt};
    best.facing_dot = dot(nv, unit(at));
    const double sign = best.facing_dot > 0 ? -1 : 1;
    for (double& c : nv) c *= sign;
    Vec3d lv{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      lv[i] = cam.view[i][0] * light[0] + cam.view[i][1] * light[1] + cam.view[i][2] * light[2];
    const Vec3d v = unit({-at[0], -at[1], -at[2]});
    const Vec3d hv = unit({lv[0] + v[0], lv[1] + v[1], lv[2] + v[2]});
    best.hit = true;
    best.margin = std::min({hit.b[0], hit.b[1], hit.b[2]});
    best.n_dot_l = sign * ndl;
    best.n_dot_l_fragment = sign * dot(n, light);
    best.n_dot_h = dot(nv, hv);
    best.v_dot_n = dot(v, nv);
    best.material = m.material_id.empty() ? 1 : m.material_id[t];
  });
  return best;
}

}  // namespace inkwell::test
