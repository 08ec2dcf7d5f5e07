// sanitize_mesh: makes a mesh safe to upload (mesh.h's invariants) and says what it found.
// Dropping is reserved for what cannot be drawn at all (a non-finite corner, an index
// past the vertex array); everything else is kept and counted, because the G-buffer must
// draw what the source renderer drew.
#include "detail.h"

#include <algorithm>
#include <cmath>

namespace inkwell::scene {
namespace {

struct Edge {
  std::uint64_t key;  // (min vertex << 32) | max vertex
  bool forward;       // the triangle runs min -> max
  bool operator<(const Edge& o) const { return key < o.key; }
};

// Edges with more than two triangles, and two-triangle edges both run the same way.
void edge_census(const TriangleMesh& m, MeshReport& r) {
  std::vector<Edge> edges;
  edges.reserve(m.indices.size());
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.indices[t * 3 + k], b = m.indices[t * 3 + (k + 1) % 3];
      if (a == b) continue;
      const std::uint64_t lo = std::min(a, b), hi = std::max(a, b);
      edges.push_back({(lo << 32) | hi, a < b});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i > 2) ++r.non_manifold_edges;
    if (j - i == 2 && edges[i].forward == edges[i + 1].forward) ++r.inconsistent_edges;
    i = j;
  }
}

Status check_ids(const std::vector<std::int32_t>& ids, size_t triangles, const char* name) {
  if (!ids.empty() && ids.size() != triangles) {
    return Status::usage_error(std::string(name) + " has " + std::to_string(ids.size()) + " entries for " +
                                  std::to_string(triangles) + " triangles");
  }
  for (size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] < 1) {
      return Status::usage_error(std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(ids[i]) +
                                    ": ids must be >= 1 (0 is the G-buffer's background)");
    }
  }
  return {};
}

void fill_names(std::vector<std::string>& names, const std::vector<std::int32_t>& ids, const char* what) {
  std::int32_t top = 0;
  for (std::int32_t id : ids) top = std::max(top, id);
  while (names.size() < static_cast<size_t>(top)) names.push_back(std::string(what) + " " + std::to_string(names.size() + 1));
}

void add_note(TriangleMesh& m, size_t n, const std::string& what) {
  if (n) m.notes.push_back(std::to_string(n) + " " + what);
}

}  // namespace

Status sanitize_mesh(TriangleMesh& m, MeshReport* report) {
  // Shape checks first: a caller's broken arrays are refused before anything changes.
  const size_t T = m.indices.size() / 3;
  if (m.positions.size() % 3 || m.indices.size() % 3) {
    return Status::usage_error("mesh: positions (" + std::to_string(m.positions.size()) + ") and indices (" +
                                  std::to_string(m.indices.size()) + ") must be multiples of 3");
  }
  if (!m.corner_normals.empty() && m.corner_normals.size() != T * 9) {
    return Status::usage_error("mesh: corner_normals has " + std::to_string(m.corner_normals.size()) +
                                  " floats for " + std::to_string(T) + " triangles (needs 9 each, or none)");
  }
  if (!m.corner_uvs.empty() && m.corner_uvs.size() != T * 6) {
    return Status::usage_error("mesh: corner_uvs has " + std::to_string(m.corner_uvs.size()) + " floats for " +
                                  std::to_string(T) + " triangles (needs 6 each, or none)");
  }
  INKWELL_TRY(check_ids(m.object_id, T, "object_id"));
  INKWELL_TRY(check_ids(m.material_id, T, "material_id"));
  if (m.object_id.empty()) m.object_id.assign(T, 1);
  if (m.material_id.empty()) m.material_id.assign(T, 1);

  MeshReport r;
  // Non-finite vertices become (0,0,0) once no triangle uses them: the numbering of the
  // file's vertices stays as it was and no NaN reaches the upload.
  const size_t V = m.vertex_count();
  std::vector<char> bad(V, 0);
  for (size_t v = 0; v < V; ++v) {
    const float* p = &m.positions[v * 3];
    bad[v] = !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
    r.non_finite_vertices += bad[v];
  }
  size_t out_of_range = 0, with_bad_vertex = 0, kept = 0;
  const bool normals = !m.corner_normals.empty(), uvs = !m.corner_uvs.empty();
  for (size_t t = 0; t < T; ++t) {
    const std::uint32_t* c = &m.indices[t * 3];
    if (c[0] >= V || c[1] >= V || c[2] >= V) {
      ++out_of_range;
      continue;
    }
    if (bad[c[0]] || bad[c[1]] || bad[c[2]]) {
      ++with_bad_vertex;
      continue;
    }
    if (kept != t) {  // compact in place
      std::copy_n(&m.indices[t * 3], 3, &m.indices[kept * 3]);
      if (normals) std::copy_n(&m.corner_normals[t * 9], 9, &m.corner_normals[kept * 9]);
      if (uvs) std::copy_n(&m.corner_uvs[t * 6], 6, &m.corner_uvs[kept * 6]);
      m.object_id[kept] = m.object_id[t];
      m.material_id[kept] = m.material_id[t];
    }
    ++kept;
  }
  r.dropped_triangles = out_of_range + with_bad_vertex;
  m.indices.resize(kept * 3);
  if (normals) m.corner_normals.resize(kept * 9);
  if (uvs) m.corner_uvs.resize(kept * 6);
  // A texture coordinate that is not finite maps nothing: the whole mesh falls back to the
  // planar mapping rather than mixing the two.
  size_t bad_uvs = 0;
  for (float u : m.corner_uvs) bad_uvs += std::isfinite(u) ? 0 : 1;
  if (bad_uvs) m.corner_uvs.clear();
  m.object_id.resize(kept);
  m.material_id.resize(kept);
  for (size_t v = 0; v < V; ++v) {
    if (bad[v]) std::fill_n(&m.positions[v * 3], 3, 0.f);
  }

  // Face normals in double: zero area counts as degenerate (kept: it rasterizes to nothing).
  for (size_t t = 0; t < kept; ++t) {
    double p[3][3];
    for (int k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a) p[k][a] = m.positions[m.indices[t * 3 + k] * 3 + a];
    }
    double e1[3], e2[3], e3[3];
    for (int a = 0; a < 3; ++a) e1[a] = p[1][a] - p[0][a], e2[a] = p[2][a] - p[0][a], e3[a] = p[2][a] - p[1][a];
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    auto sq = [](const double* e) { return e[0] * e[0] + e[1] * e[1] + e[2] * e[2]; };
    const double longest = std::max({sq(e1), sq(e2), sq(e3)});
    // |cross| = |e1||e2| sin(angle): below 1e-10 of the longest edge squared, the triangle is a sliver of no area.
    const bool degenerate = !(len > 1e-10 * longest);
    r.degenerate_triangles += degenerate;
    if (!normals) continue;
    const float face[3] = {degenerate ? 0.f : float(n[0] / len), degenerate ? 0.f : float(n[1] / len),
                           degenerate ? 1.f : float(n[2] / len)};
    for (int k = 0; k < 3; ++k) {
      float* cn = &m.corner_normals[t * 9 + k * 3];
      const double l = std::sqrt(double(cn[0]) * cn[0] + double(cn[1]) * cn[1] + double(cn[2]) * cn[2]);
      if (!std::isfinite(l) || l < 1e-12) {
        std::copy_n(face, 3, cn);
        ++r.repaired_normals;
      } else if (std::abs(l - 1) > 1e-3) {
        for (int a = 0; a < 3; ++a) cn[a] = float(cn[a] / l);
        ++r.rescaled_normals;
      }
    }
  }

  edge_census(m, r);
  fill_names(m.object_names, m.object_id, "object");
  fill_names(m.material_names, m.material_id, "material");

  add_note(m, r.non_finite_vertices, "vertices with a NaN/Inf position (set to 0, unused)");
  add_note(m, with_bad_vertex, "triangles dropped: a corner is not finite");
  add_note(m, out_of_range, "triangles dropped: a vertex index is past the " + std::to_string(V) + " vertices");
  add_note(m, r.degenerate_triangles, "zero-area triangles kept (they draw nothing)");
  add_note(m, bad_uvs, "texture coordinates NaN/Inf: the mesh's texture coordinates are not used");
  add_note(m, r.repaired_normals, "corner normals NaN/Inf or zero: replaced by the face normal");
  add_note(m, r.rescaled_normals, "corner normals not unit length: rescaled");
  add_note(m, r.non_manifold_edges, "non-manifold edges (more than two triangles), drawn as they are");
  add_note(m, r.inconsistent_edges, "edges with inconsistent winding (two triangles run them the same way)");
  if (report) *report = r;
  return {};
}

}  // namespace inkwell::scene
