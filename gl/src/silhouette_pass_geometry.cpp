// build_silhouette_geometry: scene -> view-space triangle corners (with the shell's welded push
// normals) and edge lines (with both face normals). Face normals come from the view-space
// corners' winding, not from transforming object-space normals: a mirroring model matrix then
// needs no special case, and the facing test only needs the two signs to be comparable.
// The edge-expansion hull is silhouette_pass_expand.cpp.
#include "silhouette_math.h"
#include "silhouette_pass_internal.h"

#include <inkwell/toon/mesh_edges.h>

#include <array>
#include <cmath>
#include <cstring>
#include <algorithm>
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

bool non_uniform_scale(const scene::Mat4& m) {
  double len[3];
  for (int j = 0; j < 3; ++j) len[j] = std::sqrt(m[0][j] * m[0][j] + m[1][j] * m[1][j] + m[2][j] * m[2][j]);
  const double lo = std::min({len[0], len[1], len[2]}), hi = std::max({len[0], len[1], len[2]});
  return hi > lo * (1 + 1e-6);
}

Status flatten(const scene::MeshInstance& inst, size_t index, const scene::RenderCamera& cam,
               const SilGeometryRequest& req, SilGeometry& out) {
  const bool edges = req.edges, push = req.push, expand = req.expand_per_depth > 0;
  const scene::TriangleMesh& mesh = inst.mesh;
  const std::string where = "mesh " + std::to_string(index) + (inst.name.empty() ? "" : " \"" + inst.name + "\"");
  const scene::Mat4& m = inst.model;
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) return Status::input_error(where + ": model matrix is not finite");
  if (m[3][0] != 0 || m[3][1] != 0 || m[3][2] != 0 || m[3][3] != 1)
    return Status::input_error(where + ": model matrix must be affine (bottom row 0 0 0 1)");
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0) {
    return Status::input_error(where + ": " + std::to_string(mesh.positions.size()) + " position values and " +
                               std::to_string(mesh.indices.size()) + " indices; both must be multiples of 3");
  }
  const size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= nv) {
      return Status::input_error(where + ": triangle " + std::to_string(i / 3) + " has vertex index " +
                                 std::to_string(mesh.indices[i]) + " >= vertex count " + std::to_string(nv));
    }
  }
  if ((edges || expand) && non_uniform_scale(m))
    out.notes.push_back(where + ": non-uniform scale; crease angles are measured in object space");
  scene::Mat4 mv{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) mv[i][j] += cam.view[i][k] * m[k][j];

  std::vector<Vec3> view(nv);
  std::vector<char> ok(nv);
  for (size_t v = 0; v < nv; ++v) {
    view[v] = transform_point(mv, &mesh.positions[v * 3]);
    ok[v] = usable(view[v]);
  }
  // Winding normal per triangle, view space, unnormalised (|n| = 2 * area: area weights).
  std::vector<Vec3> face(nt);
  for (size_t t = 0; t < nt; ++t) {
    const Vec3 &a = view[mesh.indices[t * 3]], &b = view[mesh.indices[t * 3 + 1]], &c = view[mesh.indices[t * 3 + 2]];
    face[t] = cross({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, {c[0] - a[0], c[1] - a[1], c[2] - a[2]});
  }

  // Triangles, with the push normal summed over every face at a welded position.
  std::unordered_map<Key, size_t, KeyHash> weld;
  std::vector<Vec3> sum;
  std::vector<size_t> slot;
  if (push) {
    slot.resize(nv);
    for (size_t v = 0; v < nv; ++v) {
      auto [it, fresh] = weld.emplace(key_of(&mesh.positions[v * 3]), sum.size());
      if (fresh) sum.push_back({0, 0, 0});
      slot[v] = it->second;
    }
    for (size_t t = 0; t < nt; ++t) {
      if (!std::isfinite(face[t][0] + face[t][1] + face[t][2])) continue;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) sum[slot[mesh.indices[t * 3 + k]]][i] += face[t][i];
    }
    for (Vec3& s : sum) s = unit_or_zero(s);
  }
  out.triangles.reserve(out.triangles.size() + nt * 3);
  for (size_t t = 0; t < nt; ++t) {
    const std::uint32_t* tri = &mesh.indices[t * 3];
    if (!ok[tri[0]] || !ok[tri[1]] || !ok[tri[2]]) {
      ++out.dropped_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      SilTriVertex tv{};
      put(tv.position, view[tri[k]]);
      if (push) put(tv.push, sum[slot[tri[k]]]);
      out.triangles.push_back(tv);
      out.min_depth = std::min(out.min_depth, -view[tri[k]][2]);
    }
  }
  if (!edges && !expand) return {};

  // Edges: the census on the object-space mesh, ends transformed like the corners.
  toon::EdgeParams ep;
  ep.crease_deg = req.crease_deg;
  toon::MeshEdges me;
  INKWELL_TRY(toon::classify_edges(mesh, me, ep).with_context(where));
  if (expand) append_expanded_hull(mesh, view, ok, face, me, mv, req.expand_per_depth, out);
  if (!edges) return {};
  out.edges.reserve(out.edges.size() + me.edges.size() * 2);
  for (const toon::MeshEdge& e : me.edges) {
    if (e.face0 < 0) continue;
    const Vec3 p0 = transform_point(mv, &me.positions[e.v0 * 3]), p1 = transform_point(mv, &me.positions[e.v1 * 3]);
    if (!usable(p0) || !usable(p1)) {
      ++out.dropped_edges;
      continue;
    }
    const Vec3 n0 = unit_or_zero(face[static_cast<size_t>(e.face0)]);
    const Vec3 n1 = e.face1 >= 0 ? unit_or_zero(face[static_cast<size_t>(e.face1)]) : Vec3{0, 0, 0};
    std::uint32_t flags = 0;
    if (e.flags & toon::kEdgeBorder) flags |= kSilBorder;
    if (e.flags & (toon::kEdgeCrease | toon::kEdgeNonManifold | toon::kEdgeFlipped)) flags |= kSilCrease;
    for (const Vec3* p : {&p0, &p1}) {
      SilEdgeVertex ev{};
      put(ev.position, *p);
      put(ev.n0, n0);
      put(ev.n1, n1);
      ev.flags = flags;
      out.edges.push_back(ev);
    }
  }
  return {};
}

}  // namespace

Status build_silhouette_geometry(const scene::Scene& s, const scene::RenderCamera& cam, const SilGeometryRequest& r,
                                 SilGeometry& out) {
  out = SilGeometry{};
  for (size_t i = 0; i < s.meshes.size(); ++i) INKWELL_TRY(flatten(s.meshes[i], i, cam, r, out));
  out.scene_corners = out.triangles.size();
  out.triangles.insert(out.triangles.end(), out.hull.begin(), out.hull.end());
  out.hull = {};
  return {};
}

}  // namespace inkwell::gl::detail
