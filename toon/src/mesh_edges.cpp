// classify_edges: weld, face normals, then one sort of the directed edges; each run of
// equal undirected edges is one MeshEdge.
#include <inkwell/toon/mesh_edges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <new>
#include <sstream>
#include <tuple>

namespace inkwell::toon {

namespace {

struct Directed {
  std::uint32_t lo, hi;  // undirected key
  std::uint32_t face;
  bool forward;          // traversed lo -> hi by this face
};

// Welded index per input vertex: vertices with bit-identical xyz share one index.
std::vector<std::uint32_t> weld(const std::vector<float>& pos, bool enabled, std::vector<float>& out) {
  const size_t n = pos.size() / 3;
  std::vector<std::uint32_t> map(n);
  if (!enabled) {
    for (size_t i = 0; i < n; ++i) map[i] = static_cast<std::uint32_t>(i);
    out = pos;
    return map;
  }
  std::map<std::array<std::uint32_t, 3>, std::uint32_t> seen;
  out.clear();
  for (size_t i = 0; i < n; ++i) {
    std::array<std::uint32_t, 3> key;
    for (int c = 0; c < 3; ++c) {
      float v = pos[i * 3 + c];
      if (v == 0) v = 0;  // -0 and +0 are one position
      std::memcpy(&key[c], &v, sizeof v);
    }
    auto [it, inserted] = seen.emplace(key, static_cast<std::uint32_t>(out.size() / 3));
    if (inserted) out.insert(out.end(), pos.begin() + static_cast<long>(i * 3), pos.begin() + static_cast<long>(i * 3 + 3));
    map[i] = it->second;
  }
  return map;
}

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

size_t MeshEdges::count(EdgeFlag f) const {
  return static_cast<size_t>(std::count_if(edges.begin(), edges.end(), [f](const MeshEdge& e) { return e.flags & f; }));
}

Status validate(const EdgeParams& p) {
  if (!(p.crease_deg > 0 && p.crease_deg < 180))
    return Status::usage_error("edges: crease_deg = " + text(p.crease_deg) + " is outside (0, 180)");
  if (!(p.min_area >= 0 && std::isfinite(p.min_area)))
    return Status::usage_error("edges: min_area = " + text(p.min_area) + " must be finite and >= 0");
  return {};
}

Status classify_edges(const scene::TriangleMesh& mesh, MeshEdges& out, const EdgeParams& p) {
  INKWELL_TRY(validate(p));
  const size_t tris = mesh.triangle_count(), verts = mesh.vertex_count();
  for (size_t i = 0; i < tris * 3; ++i)
    if (mesh.indices[i] >= verts)
      return Status::input_error("edges: triangle " + std::to_string(i / 3) + " uses vertex " +
                                 std::to_string(mesh.indices[i]) + " of " + std::to_string(verts));
  try {
    MeshEdges m;
    const std::vector<std::uint32_t> welded = weld(mesh.positions, p.weld, m.positions);
    m.face_normals.assign(tris * 3, 0.f);
    m.usable.assign(tris, 0);
    std::vector<Directed> directed;
    directed.reserve(tris * 3);
    for (size_t t = 0; t < tris; ++t) {
      const std::uint32_t v[3] = {welded[mesh.indices[t * 3]], welded[mesh.indices[t * 3 + 1]],
                                  welded[mesh.indices[t * 3 + 2]]};
      double a[3], b[3], n[3];
      for (int c = 0; c < 3; ++c) {
        a[c] = double(m.positions[v[1] * 3 + c]) - m.positions[v[0] * 3 + c];
        b[c] = double(m.positions[v[2] * 3 + c]) - m.positions[v[0] * 3 + c];
      }
      n[0] = a[1] * b[2] - a[2] * b[1];
      n[1] = a[2] * b[0] - a[0] * b[2];
      n[2] = a[0] * b[1] - a[1] * b[0];
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      // Area = len / 2; a welded corner pair (v0 == v1) is degenerate too.
      if (!(len * 0.5 > p.min_area) || !std::isfinite(len) || v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
        ++m.degenerate_faces;
        continue;
      }
      m.usable[t] = 1;
      for (int c = 0; c < 3; ++c) m.face_normals[t * 3 + c] = static_cast<float>(n[c] / len);
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t from = v[e], to = v[(e + 1) % 3];
        directed.push_back({std::min(from, to), std::max(from, to), static_cast<std::uint32_t>(t), from < to});
      }
    }
    std::sort(directed.begin(), directed.end(), [](const Directed& x, const Directed& y) {
      return std::tie(x.lo, x.hi, x.face) < std::tie(y.lo, y.hi, y.face);
    });
    const double cos_t = std::cos(static_cast<double>(p.crease_deg) * 3.14159265358979323846 / 180.0);
    for (size_t i = 0; i < directed.size();) {
      size_t j = i;
      while (j < directed.size() && directed[j].lo == directed[i].lo && directed[j].hi == directed[i].hi) ++j;
      MeshEdge e;
      e.v0 = directed[i].lo;
      e.v1 = directed[i].hi;
      e.face0 = static_cast<std::int32_t>(directed[i].face);
      const size_t faces = j - i;
      if (faces == 1) {
        e.flags |= kEdgeBorder;
      } else {
        e.face1 = static_cast<std::int32_t>(directed[i + 1].face);
        if (faces >= 3) e.flags |= kEdgeNonManifold | kEdgeCrease;
        if (faces == 2 && directed[i].forward == directed[i + 1].forward) e.flags |= kEdgeFlipped | kEdgeCrease;
        const float* n0 = &m.face_normals[static_cast<size_t>(e.face0) * 3];
        const float* n1 = &m.face_normals[static_cast<size_t>(e.face1) * 3];
        const double d = double(n0[0]) * n1[0] + double(n0[1]) * n1[1] + double(n0[2]) * n1[2];
        e.cos_dihedral = static_cast<float>(d);
        if (faces == 2 && d < cos_t) e.flags |= kEdgeCrease;
      }
      if (!mesh.material_id.empty()) {
        const std::int32_t first = mesh.material_id[directed[i].face];
        const auto begin = directed.begin() + static_cast<std::ptrdiff_t>(i);
        const auto end = directed.begin() + static_cast<std::ptrdiff_t>(j);
        if (std::any_of(begin, end, [&](const Directed& d) { return mesh.material_id[d.face] != first; }))
          e.flags |= kEdgeMaterial;
      }
      m.edges.push_back(e);
      i = j;
    }
    out = std::move(m);
  } catch (const std::bad_alloc&) {
    return Status::input_error("edges: out of memory for a mesh of " + std::to_string(tris) + " triangles");
  }
  return {};
}

}  // namespace inkwell::toon
