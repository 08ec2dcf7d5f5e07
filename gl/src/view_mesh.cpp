// make_view_mesh / welded_normals (view_mesh.h). Face normals come from the view-space corners'
// winding, not from transforming object-space normals: a mirroring model matrix then needs no
// special case.
#include "view_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace inkwell::gl::detail {

namespace {

using namespace sil;

// Bit pattern of a position: the welding key (as classify_edges, equal bits = one vertex).
struct Key {
  std::uint32_t b[3];
  bool operator==(const Key& o) const { return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2]; }
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    return (size_t(k.b[0]) * 73856093u) ^ (size_t(k.b[1]) * 19349663u) ^ (size_t(k.b[2]) * 83492791u);
  }
};
Key key_of(const float* p) {
  Key k{};
  std::memcpy(k.b, p, sizeof(k.b));
  return k;
}

bool scales_unevenly(const scene::Mat4& m) {
  double len[3];
  for (int j = 0; j < 3; ++j) len[j] = std::sqrt(m[0][j] * m[0][j] + m[1][j] * m[1][j] + m[2][j] * m[2][j]);
  const double lo = std::min({len[0], len[1], len[2]}), hi = std::max({len[0], len[1], len[2]});
  return hi > lo * (1 + 1e-6);
}

}  // namespace

Status make_view_mesh(const scene::MeshInstance& inst, size_t index, const gbuffer::Camera& cam, ViewMesh& out) {
  const scene::TriangleMesh& mesh = inst.mesh;
  out = ViewMesh{};
  out.where = "mesh " + std::to_string(index) + (inst.name.empty() ? "" : " \"" + inst.name + "\"");
  const scene::Mat4& m = inst.model;
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) return Status::input_error(out.where + ": model matrix is not finite");
  if (m[3][0] != 0 || m[3][1] != 0 || m[3][2] != 0 || m[3][3] != 1)
    return Status::input_error(out.where + ": model matrix must be affine (bottom row 0 0 0 1)");
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0) {
    return Status::input_error(out.where + ": " + std::to_string(mesh.positions.size()) + " position values and " +
                               std::to_string(mesh.indices.size()) + " indices; both must be multiples of 3");
  }
  const size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= nv) {
      return Status::input_error(out.where + ": triangle " + std::to_string(i / 3) + " has vertex index " +
                                 std::to_string(mesh.indices[i]) + " >= vertex count " + std::to_string(nv));
    }
  }
  out.non_uniform_scale = scales_unevenly(m);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) out.model_view[i][j] += cam.view[i][k] * m[k][j];
  out.view.resize(nv);
  out.usable.resize(nv);
  for (size_t v = 0; v < nv; ++v) {
    out.view[v] = transform_point(out.model_view, &mesh.positions[v * 3]);
    out.usable[v] = usable(out.view[v]);
  }
  out.face.resize(nt);
  for (size_t t = 0; t < nt; ++t) {
    const Vec3& a = out.view[mesh.indices[t * 3]];
    out.face[t] = cross(sub(out.view[mesh.indices[t * 3 + 1]], a), sub(out.view[mesh.indices[t * 3 + 2]], a));
  }
  return {};
}

void welded_normals(const scene::TriangleMesh& mesh, const ViewMesh& vm, std::vector<size_t>& slot,
                    std::vector<Vec3>& normal) {
  const size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
  std::unordered_map<Key, size_t, KeyHash> weld;
  slot.assign(nv, 0);
  normal.clear();
  for (size_t v = 0; v < nv; ++v) {
    auto [it, fresh] = weld.emplace(key_of(&mesh.positions[v * 3]), normal.size());
    if (fresh) normal.push_back({0, 0, 0});
    slot[v] = it->second;
  }
  for (size_t t = 0; t < nt; ++t) {
    const Vec3& f = vm.face[t];
    if (!std::isfinite(f[0] + f[1] + f[2])) continue;
    for (int k = 0; k < 3; ++k) normal[slot[mesh.indices[t * 3 + k]]] = add(normal[slot[mesh.indices[t * 3 + k]]], f);
  }
  for (Vec3& n : normal) n = unit_or_zero(n);
}

}  // namespace inkwell::gl::detail
