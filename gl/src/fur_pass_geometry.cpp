// build_fur_geometry (fur_pass_internal.h). Normals are the welded area-weighted means of the
// view-space face normals (view_mesh.h), for the shells and the fins alike, so a fin leaves
// the skin exactly where the shells do. Texture coordinates: the mesh's own (OBJ vt) when it
// has them, else the object-space position projected along the face's dominant object axis; so
// they move with the object either way.
#include "fur_pass_internal.h"
#include "view_mesh.h"

#include <inkwell/toon/mesh_edges.h>

#include <algorithm>
#include <cmath>

namespace inkwell::gl::detail {

namespace {

using namespace sil;

// The two axes a face with world normal n is projected onto (the other two than its largest).
void planar_axes(const Vec3& n, int& a, int& b) {
  const double x = std::abs(n[0]), y = std::abs(n[1]), z = std::abs(n[2]);
  if (x >= y && x >= z) a = 1, b = 2;
  else if (y >= z) a = 0, b = 2;
  else a = 0, b = 1;
}

std::uint32_t id_of(const std::vector<std::int32_t>& ids, size_t t) {
  return t < ids.size() && ids[t] >= 1 ? static_cast<std::uint32_t>(ids[t]) : 1u;
}

FurVertex vertex(const Vec3& p, const Vec3& n, double u, double v, std::uint32_t object, std::uint32_t material) {
  FurVertex fv{};
  put(fv.position, p);
  put(fv.normal, n);
  fv.uv[0] = static_cast<float>(u);
  fv.uv[1] = static_cast<float>(v);
  fv.ids[0] = object;
  fv.ids[1] = material;
  return fv;
}

// FinCull: the fin from p0, p1 along n0, n1 (view space) is seen face-on at every corner.
bool face_on(const Vec3& p0, const Vec3& p1, const Vec3& n0, const Vec3& n1, double length) {
  constexpr double kFaceOnCos = 0.9;  // 25.8 deg; the fade starts at cos 30 deg = 0.866
  if (dot(n0, n0) == 0 || dot(n1, n1) == 0) return false;
  const Vec3 corners[4][2] = {{p0, n0}, {p1, n1}, {add(p0, scale(n0, length)), n0}, {add(p1, scale(n1, length)), n1}};
  int sign = 0;
  for (const auto& c : corners) {
    const Vec3 v = unit_or_zero(scale(c[0], -1.0));  // toward the eye
    const double cosine = dot(v, c[1]);
    if (std::abs(cosine) < kFaceOnCos) return false;
    const int s = cosine > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

// The model's size factor: the cube root of its 3x3 determinant (the scale of a similarity), 1
// when it is degenerate. Object coordinates times it are in scene units at the object's size, so
// texture_scale keeps meaning tiles per scene unit while the coordinates move with the object.
double size_factor(const scene::Mat4& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const double s = std::cbrt(std::abs(det));
  return std::isfinite(s) && s > 0 ? s : 1.0;
}

// Tiles per UV unit that give the mesh's own texture coordinates the planar mapping's density on
// average: `scale` tiles per object unit times sqrt(object area / UV area). 0 when the UVs cover
// no area (then the planar mapping is used).
double uv_tiles(const scene::TriangleMesh& mesh, double scale) {
  double area_obj = 0, area_uv = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      const float* q = &mesh.positions[mesh.indices[t * 3 + static_cast<size_t>(k)] * 3];
      p[k] = {q[0], q[1], q[2]};
    }
    const Vec3 c = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    area_obj += 0.5 * std::sqrt(dot(c, c));
    const float* uv = &mesh.corner_uvs[t * 6];
    area_uv += 0.5 * std::abs((double(uv[2]) - uv[0]) * (double(uv[5]) - uv[1]) - (double(uv[4]) - uv[0]) * (double(uv[3]) - uv[1]));
  }
  const double tiles = area_uv > 0 ? scale * std::sqrt(area_obj / area_uv) : 0;
  return std::isfinite(tiles) ? tiles : 0;
}

Status flatten(const scene::MeshInstance& inst, size_t index, const gbuffer::Camera& cam, const FinCull& fins,
               double texture_scale, FurGeometry& out) {
  const double scale = texture_scale * size_factor(inst.model);  // tiles per object unit
  const scene::TriangleMesh& mesh = inst.mesh;
  const bool own_uvs = mesh.corner_uvs.size() == mesh.triangle_count() * 6 && mesh.triangle_count() > 0;
  const double tiles_per_uv = own_uvs ? uv_tiles(mesh, scale) : 0;
  ViewMesh vm;
  INKWELL_TRY(make_view_mesh(inst, index, cam, vm));
  std::vector<size_t> slot;
  std::vector<Vec3> normal;
  welded_normals(mesh, vm, slot, normal);
  const size_t nt = mesh.triangle_count();
  for (size_t t = 0; t < nt; ++t) {
    const std::uint32_t* tri = &mesh.indices[t * 3];
    if (!vm.usable[tri[0]] || !vm.usable[tri[1]] || !vm.usable[tri[2]]) {
      ++out.dropped_triangles;
      continue;
    }
    // Object space, so that the fur moves with the object (fixed to its surface).
    Vec3 object[3];
    for (int k = 0; k < 3; ++k) {
      const float* q = &mesh.positions[tri[k] * 3];
      object[k] = {q[0], q[1], q[2]};
    }
    int a = 0, b = 1;
    planar_axes(cross(sub(object[1], object[0]), sub(object[2], object[0])), a, b);
    for (int k = 0; k < 3; ++k) {
      const double u = tiles_per_uv > 0 ? mesh.corner_uvs[t * 6 + static_cast<size_t>(k) * 2] * tiles_per_uv
                                        : object[k][a] * scale;
      const double v = tiles_per_uv > 0 ? mesh.corner_uvs[t * 6 + static_cast<size_t>(k) * 2 + 1] * tiles_per_uv
                                        : object[k][b] * scale;
      out.base.push_back(vertex(vm.view[tri[k]], normal[slot[tri[k]]], u, v, id_of(mesh.object_id, t),
                                id_of(mesh.material_id, t)));
      out.min_depth = std::min(out.min_depth, -vm.view[tri[k]][2]);
    }
  }
  if (own_uvs) {
    out.notes.push_back(vm.where + (tiles_per_uv > 0
                                        ? ": texture coordinates from the mesh's own (" + std::to_string(tiles_per_uv) +
                                              " tiles per UV unit: the planar mapping's density)"
                                        : ": its texture coordinates cover no area: planar mapping"));
  }
  if (!fins.fins || nt == 0) return {};
  toon::MeshEdges me;
  INKWELL_TRY(toon::classify_edges(mesh, me).with_context(vm.where));
  // Mean normal per welded vertex of the census: every face at a vertex has two edges there,
  // so summing each edge's faces counts each face twice: the same mean as welded_normals.
  std::vector<Vec3> mean(me.positions.size() / 3, Vec3{0, 0, 0});
  for (const toon::MeshEdge& e : me.edges) {
    for (std::int32_t f : {e.face0, e.face1}) {
      if (f < 0) continue;
      mean[e.v0] = add(mean[e.v0], vm.face[static_cast<size_t>(f)]);
      mean[e.v1] = add(mean[e.v1], vm.face[static_cast<size_t>(f)]);
    }
  }
  for (const toon::MeshEdge& e : me.edges) {
    if (e.face0 < 0) continue;
    const Vec3 p0 = transform_point(vm.model_view, &me.positions[e.v0 * 3]);
    const Vec3 p1 = transform_point(vm.model_view, &me.positions[e.v1 * 3]);
    if (!usable(p0) || !usable(p1)) continue;
    const Vec3 n0 = unit_or_zero(mean[e.v0]), n1 = unit_or_zero(mean[e.v1]);
    if (fins.cull && face_on(p0, p1, n0, n1, fins.length)) {
      ++out.culled_fins;
      continue;
    }
    const float *q0 = &me.positions[e.v0 * 3], *q1 = &me.positions[e.v1 * 3];
    const Vec3 o0{q0[0], q0[1], q0[2]}, o1{q1[0], q1[1], q1[2]};
    const double u1 = std::sqrt(dot(sub(o1, o0), sub(o1, o0))) * scale;  // object units, as the shells
    const size_t f = static_cast<size_t>(e.face0);
    const std::uint32_t obj = id_of(mesh.object_id, f), mat = id_of(mesh.material_id, f);
    const FurVertex a = vertex(p0, n0, 0, 0, obj, mat), b = vertex(p1, n1, u1, 0, obj, mat);
    const FurVertex c = vertex(p0, n0, 0, 1, obj, mat), d = vertex(p1, n1, u1, 1, obj, mat);
    for (const FurVertex* v : {&a, &c, &d, &d, &b, &a}) out.fins.push_back(*v);  // w = (0, 1, 1), (1, 0, 0)
    ++out.fin_edges;
  }
  return {};
}

}  // namespace

Status build_fur_geometry(const scene::Scene& s, const gbuffer::Camera& cam, const FinCull& fins, double texture_scale,
                          FurGeometry& out) {
  out = FurGeometry{};
  INKWELL_TRY(scene::check_scene_size(s, "scene"));
  out.base.reserve(s.triangle_count() * 3);
  for (size_t i = 0; i < s.meshes.size(); ++i) INKWELL_TRY(flatten(s.meshes[i], i, cam, fins, texture_scale, out));
  if (out.dropped_triangles)
    out.notes.push_back(std::to_string(out.dropped_triangles) + " triangles dropped: a corner not finite or beyond 1e18");
  return {};
}

}  // namespace inkwell::gl::detail
