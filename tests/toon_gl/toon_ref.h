// Reference of the toon pass for the tests: a double-precision ray cast (Moller-Trumbore, no
// code shared with the rasteriser) giving, per pixel centre, the barycentrics of the hit, the
// interpolated per-vertex N.L (what the GPU's varying holds), the facing sign, N.H, V.N.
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
  double n_dot_l = 0;     ///< interpolated corner N.L, times the facing sign
  double n_dot_h = 0;     ///< unit interpolated normal (turned) . H, H = unit(L + V)
  double v_dot_n = 0;     ///< V . unit interpolated normal (turned), >= 0
  double facing_dot = 0;  ///< dot(view normal, view ray) before the flip (|.| small: ambiguous)
  int material = 0;
};

/// `light` = unit direction toward the light, world space. Corner normals are unit in world
/// space (tests use rigid or identity model matrices, as the upload normalises them).
inline ToonRef toon_ray_cast(const scene::Scene& s, const gbuffer::Camera& cam, int col, int row,
                             const Vec3d& light) {
  const Vec3d dir{(col + 0.5 - cam.cx) / cam.fx, -(row + 0.5 - cam.cy) / cam.fy, -1.0};
  ToonRef best;
  double best_t = std::numeric_limits<double>::infinity();
  for (const scene::MeshInstance& inst : s.meshes) {
    const scene::TriangleMesh& m = inst.mesh;
    scene::Mat4 mv{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) mv[i][j] += cam.view[i][k] * inst.model[k][j];
    for (size_t t = 0; t < m.triangle_count(); ++t) {
      Vec3d pv[3], pw[3];
      for (int k = 0; k < 3; ++k) {
        const float* p = &m.positions[m.indices[t * 3 + k] * 3];
        pv[k] = mul_point(mv, {p[0], p[1], p[2]});
        pw[k] = mul_point(inst.model, {p[0], p[1], p[2]});
      }
      const Vec3d e1 = sub(pv[1], pv[0]), e2 = sub(pv[2], pv[0]);
      const Vec3d h = cross(dir, e2);
      const double det = dot(e1, h);
      if (std::abs(det) < 1e-300) continue;
      const Vec3d sv = sub({0, 0, 0}, pv[0]);
      const double b1 = dot(sv, h) / det;
      const Vec3d q = cross(sv, e1);
      const double b2 = dot(dir, q) / det;
      const double tt = dot(e2, q) / det;
      const double b0 = 1 - b1 - b2;
      if (b0 < 0 || b1 < 0 || b2 < 0 || tt < cam.near_clip || tt > cam.far_clip || tt >= best_t) continue;
      best_t = tt;
      const double b[3] = {b0, b1, b2};
      Vec3d cn[3];
      for (int k = 0; k < 3; ++k) {
        if (m.corner_normals.empty()) {
          cn[k] = unit(cross(sub(pw[1], pw[0]), sub(pw[2], pw[0])));
        } else {
          const float* c = &m.corner_normals[t * 9 + k * 3];
          Vec3d w{0, 0, 0};
          for (int i = 0; i < 3; ++i) w[i] = inst.model[i][0] * c[0] + inst.model[i][1] * c[1] + inst.model[i][2] * c[2];
          cn[k] = unit(w);
        }
      }
      double ndl = 0;
      Vec3d n{0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        ndl += b[k] * dot(cn[k], light);
        for (int i = 0; i < 3; ++i) n[i] += b[k] * cn[k][i];
      }
      n = unit(n);
      Vec3d nv{0, 0, 0};
      for (int i = 0; i < 3; ++i) nv[i] = cam.view[i][0] * n[0] + cam.view[i][1] * n[1] + cam.view[i][2] * n[2];
      const Vec3d hit{dir[0] * tt, dir[1] * tt, dir[2] * tt};
      best.facing_dot = dot(nv, unit(hit));
      const double sign = best.facing_dot > 0 ? -1 : 1;
      for (double& c : nv) c *= sign;
      Vec3d lv{0, 0, 0};
      for (int i = 0; i < 3; ++i)
        lv[i] = cam.view[i][0] * light[0] + cam.view[i][1] * light[1] + cam.view[i][2] * light[2];
      const Vec3d v = unit({-hit[0], -hit[1], -hit[2]});
      const Vec3d hv = unit({lv[0] + v[0], lv[1] + v[1], lv[2] + v[2]});
      best.hit = true;
      best.margin = std::min({b0, b1, b2});
      best.n_dot_l = sign * ndl;
      best.n_dot_h = dot(nv, hv);
      best.v_dot_n = dot(v, nv);
      best.material = m.material_id.empty() ? 1 : m.material_id[t];
    }
  }
  return best;
}

}  // namespace inkwell::test
