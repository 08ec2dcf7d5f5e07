// Helpers of the render tests: hand-built meshes and cameras, and an independent reference —
// a double-precision ray caster (Moller-Trumbore) that gives, for one pixel centre, the planar
// depth, shading normal and ids the G-buffer pass must produce. It shares no code with the
// pass (different algorithm: ray casting vs rasterisation).
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/scene/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace inkwell::test {

using Vec3d = std::array<double, 3>;

/// A pinhole looking down -Z from the origin (view = identity), principal point at the centre.
inline gbuffer::Camera simple_camera(int w = 64, int h = 48, double f = 50, double near_clip = 0.1,
                                         double far_clip = 100) {
  gbuffer::Camera c;
  c.width = w;
  c.height = h;
  c.fx = c.fy = f;
  c.cx = w / 2.0;
  c.cy = h / 2.0;
  c.near_clip = near_clip;
  c.far_clip = far_clip;
  c.view = scene::identity();
  c.source = "test camera";
  return c;
}

/// Axis-aligned quad at z (camera space with view = identity), counter-clockwise seen from +Z
/// (the camera), two triangles.
inline scene::TriangleMesh quad(double x0, double x1, double y0, double y1, double z, int object = 1,
                                int material = 1) {
  scene::TriangleMesh m;
  m.positions = {float(x0), float(y0), float(z), float(x1), float(y0), float(z),
                 float(x1), float(y1), float(z), float(x0), float(y1), float(z)};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.object_id = {object, object};
  m.material_id = {material, material};
  return m;
}

/// UV sphere of radius r around c; smooth: corner normals = radial directions (else flat).
/// The pole rows hold zero-area triangles (two corners coincide): they must draw nothing.
inline scene::TriangleMesh uv_sphere(const Vec3d& c, double r, int nu, int nv, bool smooth, int object = 1,
                                     int material = 1) {
  scene::TriangleMesh m;
  const double pi = 3.14159265358979323846;
  std::vector<Vec3d> dirs;
  for (int j = 0; j <= nv; ++j) {
    const double th = pi * j / nv;
    for (int i = 0; i <= nu; ++i) {
      const double ph = 2 * pi * i / nu;
      const Vec3d d{std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)};
      dirs.push_back(d);
      for (int k = 0; k < 3; ++k) m.positions.push_back(float(c[k] + r * d[k]));
    }
  }
  auto id = [&](int i, int j) { return std::uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), cc = id(i + 1, j + 1), d = id(i, j + 1);
      for (const auto& tri : {std::array<std::uint32_t, 3>{a, b, cc}, std::array<std::uint32_t, 3>{a, cc, d}}) {
        for (std::uint32_t v : tri) {
          m.indices.push_back(v);
          if (smooth)
            for (int k = 0; k < 3; ++k) m.corner_normals.push_back(float(dirs[v][k]));
        }
        m.object_id.push_back(object);
        m.material_id.push_back(material);
      }
    }
  }
  return m;
}

/// quad(-1, 1, -1, 1, -5) plus a zero-area sliver (collinear corners) and a triangle whose corners
/// coincide: a pass must stay finite on them and draw the quad.
inline scene::TriangleMesh quad_with_degenerates() {
  scene::TriangleMesh m = quad(-1, 1, -1, 1, -5);
  const float extra[] = {0, 0, -5, 0.5f, 0, -5, 1, 0, -5, 0.3f, 0.3f, -5};
  for (float v : extra) m.positions.push_back(v);
  for (std::uint32_t i : {4u, 5u, 6u, 7u, 7u, 7u}) m.indices.push_back(i);
  for (int k = 0; k < 2; ++k) m.object_id.push_back(1), m.material_id.push_back(1);
  return m;
}

inline scene::Scene scene_of(std::vector<scene::TriangleMesh> meshes) {
  scene::Scene s;
  for (size_t i = 0; i < meshes.size(); ++i) {
    scene::MeshInstance inst;
    inst.name = "mesh" + std::to_string(i);
    inst.mesh = std::move(meshes[i]);
    s.meshes.push_back(std::move(inst));
  }
  return s;
}

inline Vec3d mul_point(const scene::Mat4& m, const Vec3d& p) {
  Vec3d r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}

inline Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3d unit(Vec3d v) {
  const double l = std::sqrt(dot(v, v));
  if (!(l > 0) || !std::isfinite(l)) return {0, 0, 0};
  return {v[0] / l, v[1] / l, v[2] / l};
}

/// a * b, 4x4, in double.
inline scene::Mat4 multiply(const scene::Mat4& a, const scene::Mat4& b) {
  scene::Mat4 m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

/// Inverse of a rigid 4x4 (rotation + translation), in double.
inline scene::Mat4 rigid_inverse(const scene::Mat4& m) {
  scene::Mat4 r = scene::identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = m[j][i];
  for (int i = 0; i < 3; ++i) r[i][3] = -(r[i][0] * m[0][3] + r[i][1] * m[1][3] + r[i][2] * m[2][3]);
  return r;
}

/// Rotation by `deg` about a unit axis, then a translation.
inline scene::Mat4 rigid(const Vec3d& axis, double deg, const Vec3d& t) {
  const double a = deg * 3.14159265358979323846 / 180, c = std::cos(a), s = std::sin(a), k = 1 - c;
  const Vec3d u = unit(axis);
  scene::Mat4 m = scene::identity();
  m[0] = {c + u[0] * u[0] * k, u[0] * u[1] * k - u[2] * s, u[0] * u[2] * k + u[1] * s, t[0]};
  m[1] = {u[1] * u[0] * k + u[2] * s, c + u[1] * u[1] * k, u[1] * u[2] * k - u[0] * s, t[1]};
  m[2] = {u[2] * u[0] * k - u[1] * s, u[2] * u[1] * k + u[0] * s, c + u[2] * u[2] * k, t[2]};
  return m;
}

/// A smooth sphere (object 1, material 1) in front of a tilted flat quad (object 2, material 2)
/// under a rigid model matrix, with both materials listed: the toon and texture tests' scene.
inline scene::Scene sphere_before_tilted_quad(int nu = 24, int nv = 16) {
  scene::Scene s = scene_of({uv_sphere({0.3, 0.1, -5}, 1.4, nu, nv, true, 1, 1), quad(-3, 3, -2.5, 2.5, 0, 2, 2)});
  s.meshes[1].model = rigid({1, 0.4, 0}, 35, {0, 0, -8});
  s.materials = {{"sphere", 1, {0.8f, 0.3f, 0.2f, 1.f}}, {"quad", 2, {0.2f, 0.5f, 0.9f, 1.f}}};
  return s;
}

struct RefHit {
  bool hit = false;
  double depth = 0;     ///< planar depth
  Vec3d normal{0, 0, 0};  ///< output space, turned toward the viewer
  int object = 0, material = 0;
  double margin = 1;    ///< smallest barycentric of the hit (distance to an edge, relative)
  double gap = 1e300;   ///< depth gap to the next surface along the ray (relative)
};

/// The view-space ray through the centre of pixel (col, row); its z is -1, so its parameter is
/// the planar depth.
inline Vec3d pixel_ray(const gbuffer::Camera& cam, int col, int row) {
  return {(col + 0.5 - cam.cx) / cam.fx, -(row + 0.5 - cam.cy) / cam.fy, -1.0};
}

/// A triangle a reference ray hits: its instance, its corners in view and world space, the
/// barycentrics of the hit and its planar depth.
struct TriangleHit {
  const scene::MeshInstance& inst;
  size_t triangle;
  const scene::Mat4& model_view;
  Vec3d view[3], world[3];
  double b[3];
  double depth;
};

/// f(hit) for every triangle that `dir` (pixel_ray) hits within [near_clip, far_clip], in scene
/// order: Moller-Trumbore in double, no code shared with the rasteriser. Triangles with a
/// non-finite corner are skipped.
template <class F>
void for_each_hit(const scene::Scene& s, const gbuffer::Camera& cam, const Vec3d& dir, const F& f) {
  for (const scene::MeshInstance& inst : s.meshes) {
    const scene::TriangleMesh& m = inst.mesh;
    scene::Mat4 mv{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) mv[i][j] += cam.view[i][k] * inst.model[k][j];
    for (size_t t = 0; t < m.triangle_count(); ++t) {
      TriangleHit hit{inst, t, mv, {}, {}, {}, 0};
      bool finite = true;
      for (int k = 0; k < 3; ++k) {
        const float* p = &m.positions[m.indices[t * 3 + k] * 3];
        const Vec3d po{p[0], p[1], p[2]};
        hit.view[k] = mul_point(mv, po);
        hit.world[k] = mul_point(inst.model, po);
        for (double c : hit.view[k]) finite = finite && std::isfinite(c);
      }
      if (!finite) continue;
      const Vec3d* pv = hit.view;
      const Vec3d e1 = sub(pv[1], pv[0]), e2 = sub(pv[2], pv[0]);
      const Vec3d h = cross(dir, e2);
      const double det = dot(e1, h);
      if (std::abs(det) < 1e-300) continue;
      const Vec3d sv = sub({0, 0, 0}, pv[0]);
      const double b1 = dot(sv, h) / det;
      const Vec3d q = cross(sv, e1);
      const double b2 = dot(dir, q) / det;
      const double tt = dot(e2, q) / det;  // dir.z = -1: the ray parameter is the planar depth
      const double b0 = 1 - b1 - b2;
      if (b0 < 0 || b1 < 0 || b2 < 0 || tt < cam.near_clip || tt > cam.far_clip) continue;
      hit.b[0] = b0, hit.b[1] = b1, hit.b[2] = b2;
      hit.depth = tt;
      f(hit);
    }
  }
}

/// The reference sample at pixel (col, row): nearest triangle in [near, far] along the ray
/// through the pixel centre; normal in world space unless `view_normals`.
inline RefHit ray_cast(const scene::Scene& s, const gbuffer::Camera& cam, int col, int row,
                       bool view_normals = false) {
  const Vec3d dir = pixel_ray(cam, col, row);
  RefHit best;
  double second = std::numeric_limits<double>::infinity();
  for_each_hit(s, cam, dir, [&](const TriangleHit& hit) {
    const scene::TriangleMesh& m = hit.inst.mesh;
    const size_t t = hit.triangle;
    if (hit.depth >= best.depth && best.hit) {
      second = std::min(second, hit.depth);
      return;
    }
    if (best.hit) second = std::min(second, best.depth);
    best.hit = true;
    best.depth = hit.depth;
    best.margin = std::min({hit.b[0], hit.b[1], hit.b[2]});
    best.object = m.object_id.empty() ? 1 : m.object_id[t];
    best.material = m.material_id.empty() ? 1 : m.material_id[t];
    Vec3d n{0, 0, 0};
    if (m.corner_normals.empty()) {
      const Vec3d* ps = view_normals ? hit.view : hit.world;
      n = unit(cross(sub(ps[1], ps[0]), sub(ps[2], ps[0])));
    } else {
      const scene::Mat4& to = view_normals ? hit.model_view : hit.inst.model;  // rigid in these tests
      for (int k = 0; k < 3; ++k) {
        const float* cn = &m.corner_normals[t * 9 + k * 3];
        Vec3d c{0, 0, 0};
        for (int i = 0; i < 3; ++i) c[i] = to[i][0] * cn[0] + to[i][1] * cn[1] + to[i][2] * cn[2];
        c = unit(c);
        for (int i = 0; i < 3; ++i) n[i] += hit.b[k] * c[i];
      }
      n = unit(n);
    }
    Vec3d nv = n;
    if (!view_normals) {
      for (int i = 0; i < 3; ++i) nv[i] = cam.view[i][0] * n[0] + cam.view[i][1] * n[1] + cam.view[i][2] * n[2];
    }
    if (dot(nv, dir) > 0) n = {-n[0], -n[1], -n[2]};
    best.normal = n;
  });
  if (best.hit && std::isfinite(second)) best.gap = (second - best.depth) / best.depth;
  return best;
}

/// Number of NaN/Inf values in every plane of gb.
inline size_t non_finite_values(const gbuffer::GBuffer& gb) {
  size_t n = 0;
  for (const auto& [name, plane] : gb.planes)
    for (float v : plane.data) n += std::isfinite(v) ? 0 : 1;
  return n;
}

/// Number of valid (surface) pixels of gb.
inline size_t valid_count(const gbuffer::GBuffer& gb) {
  size_t n = 0;
  for (auto v : gb.valid.data) n += v != 0;
  return n;
}

inline bool has_note(const gbuffer::GBuffer& gb, const std::string& what) {
  for (const std::string& s : gb.notes)
    if (s.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace inkwell::test
