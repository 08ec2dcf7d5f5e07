// find_intersections: the scene's triangles in world space, the pairs whose boxes overlap
// (intersection_pairs.h), and for each pair, in parallel (TBB) in chunks whose results are joined
// in order (the same segments in the same order on any core count), the exact plane-crossing test
// of intersections.h: the interval overlap of Moller's triangle-triangle test, written out here
// because none of the project's libraries has it (OpenMesh, GLM and OpenCV test rays and boxes
// only).
#include <inkwell/toon/intersections.h>
#include <inkwell/toon/mesh_edges.h>

#include "intersection_pairs.h"

#include <glm/glm.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>

namespace inkwell::toon {

namespace {

using Vec3 = glm::dvec3;

std::array<double, 3> to_array(const Vec3& v) { return {v.x, v.y, v.z}; }

struct Tri : detail::Box {
  std::array<Vec3, 3> p;
  Vec3 n;          // unit winding normal
  double scale;    // largest |coordinate| or edge
  std::uint32_t instance;
  std::uint32_t triangle;  // in its mesh
  std::int32_t object;
};

Vec3 to_world(const scene::Mat4& m, const float* v) {
  Vec3 out(0.0);
  for (int r = 0; r < 3; ++r) out[r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2] + m[r][3];
  return out;
}

// The triangle, or false when it is degenerate or not finite.
bool make_tri(const Vec3& a, const Vec3& b, const Vec3& c, double touch, Tri& t) {
  t.p = {a, b, c};
  double scale = 0, edge2 = 0;
  for (int k = 0; k < 3; ++k) {
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(t.p[k][d])) return false;
      scale = std::max(scale, std::abs(t.p[k][d]));
    }
    const Vec3 e = t.p[(k + 1) % 3] - t.p[k];
    edge2 = std::max(edge2, glm::dot(e, e));
  }
  const Vec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  if (!(len > 1e-12 * edge2) || !std::isfinite(len)) return false;
  t.n = n / len;
  t.scale = std::max(scale, std::sqrt(edge2));
  const double grow = touch * t.scale;
  for (int d = 0; d < 3; ++d) {
    t.lo[d] = std::min({a[d], b[d], c[d]}) - grow;
    t.hi[d] = std::max({a[d], b[d], c[d]}) + grow;
  }
  return true;
}

// Per mesh triangle and edge k (corner k -> k + 1), the corner of the one other face of that edge:
// the edge census's two faces per manifold edge, made for a mesh the first time a face of it
// lies with an edge on another's plane (rare: exact contacts), once, from any thread.
class Neighbours {
 public:
  explicit Neighbours(const scene::Scene& s) : m_scene(s), m_meshes(s.meshes.size()) {}

  // The corner across edge k of `triangle` of mesh `instance`, world space; false if none.
  bool across(std::uint32_t instance, std::uint32_t triangle, int k, Vec3& out) {
    PerMesh& pm = m_meshes[instance];
    std::call_once(pm.once, [&] { build(instance, pm); });
    if (!(pm.has[triangle] & (1u << k))) return false;
    out = pm.corner[triangle][k];
    return true;
  }

 private:
  struct PerMesh {
    std::once_flag once;
    std::vector<std::array<Vec3, 3>> corner;
    std::vector<std::uint8_t> has;  // bit k: corner[k] is set
  };

  void build(std::uint32_t instance, PerMesh& pm) const {
    const scene::MeshInstance& inst = m_scene.meshes[instance];
    const scene::TriangleMesh& mesh = inst.mesh;
    pm.corner.resize(mesh.triangle_count());
    pm.has.assign(mesh.triangle_count(), 0);
    MeshEdges me;
    if (!classify_edges(mesh, me).ok()) return;  // indices were checked: no neighbours, no curve along edges
    auto corner = [&](std::int32_t face, int k) { return &mesh.positions[mesh.indices[face * 3 + k] * 3]; };
    auto same = [](const float* a, const float* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; };
    for (const MeshEdge& e : me.edges) {
      if (e.face0 < 0 || e.face1 < 0 || (e.flags & kEdgeNonManifold)) continue;
      const float* v0 = &me.positions[e.v0 * 3];
      const float* v1 = &me.positions[e.v1 * 3];
      const std::int32_t faces[2] = {e.face0, e.face1};
      for (int side = 0; side < 2; ++side) {
        const std::int32_t f = faces[side], g = faces[1 - side];
        int third = -1;
        for (int k = 0; k < 3; ++k)
          if (!same(corner(g, k), v0) && !same(corner(g, k), v1)) third = k;
        for (int k = 0; k < 3 && third >= 0; ++k) {
          const float* a = corner(f, k);
          const float* b = corner(f, (k + 1) % 3);
          if ((same(a, v0) && same(b, v1)) || (same(a, v1) && same(b, v0))) {
            pm.corner[static_cast<size_t>(f)][k] = to_world(inst.model, corner(g, third));
            pm.has[static_cast<size_t>(f)] |= static_cast<std::uint8_t>(1u << k);
          }
        }
      }
    }
  }

  const scene::Scene& m_scene;
  std::vector<PerMesh> m_meshes;
};

// Signed distances of t's corners to the plane of `of`, those within eps snapped to 0; true when
// t crosses the plane: corners strictly on both sides, or an edge on the plane with the third
// corner above it and the face across that edge below (a surface through the plane along a mesh
// edge; only the face above reports it, so the curve is found once). An edge on the plane whose
// other face lies on the plane too, or on the same side, is a touch (a box on the ground).
bool crosses(const Tri& of, const Tri& t, double eps, double d[3], Neighbours& nb) {
  int pos = 0, neg = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = glm::dot(of.n, t.p[k] - of.p[0]);
    if (std::abs(d[k]) <= eps) d[k] = 0;
    pos += d[k] > 0;
    neg += d[k] < 0;
  }
  if (pos && neg) return true;
  if (pos != 1 || neg != 0) return false;
  for (int k = 0; k < 3; ++k) {
    if (d[k] != 0 || d[(k + 1) % 3] != 0) continue;
    Vec3 beyond;
    return nb.across(t.instance, t.triangle, k, beyond) && glm::dot(of.n, beyond - of.p[0]) < -eps;
  }
  return false;
}

// The two points where a crossing triangle meets the plane (a corner on it, or an edge
// crossing it).
void cut(const Tri& t, const double d[3], Vec3 out[2]) {
  int n = 0;
  for (int k = 0; k < 3 && n < 2; ++k) {
    const int j = (k + 1) % 3;
    if (d[k] == 0) out[n++] = t.p[k];
    if (n < 2 && d[k] * d[j] < 0) out[n++] = glm::mix(t.p[k], t.p[j], d[k] / (d[k] - d[j]));
  }
}

bool shares_corner(const Tri& a, const Tri& b) {
  for (const Vec3& p : a.p)
    for (const Vec3& q : b.p)
      if (p == q) return true;
  return false;
}

bool intersect(const Tri& a, const Tri& b, double touch, Neighbours& nb, IntersectionSegment& s) {
  const double eps = touch * std::max(a.scale, b.scale);
  double da[3], db[3];
  if (!crosses(a, b, eps, db, nb) || !crosses(b, a, eps, da, nb)) return false;
  Vec3 line = glm::cross(a.n, b.n);
  const double len = glm::length(line);
  if (!(len > 1e-12)) return false;  // planes parallel to rounding: a coplanar touch
  line /= len;
  Vec3 pa[2], pb[2];
  cut(a, da, pa);
  cut(b, db, pb);
  double ta[2] = {glm::dot(line, pa[0]), glm::dot(line, pa[1])}, tb[2] = {glm::dot(line, pb[0]), glm::dot(line, pb[1])};
  if (ta[0] > ta[1]) std::swap(pa[0], pa[1]), std::swap(ta[0], ta[1]);
  if (tb[0] > tb[1]) std::swap(pb[0], pb[1]), std::swap(tb[0], tb[1]);
  const bool lo_a = ta[0] >= tb[0], hi_a = ta[1] <= tb[1];
  const double lo = lo_a ? ta[0] : tb[0], hi = hi_a ? ta[1] : tb[1];
  if (hi - lo <= eps) return false;
  s.a = to_array(lo_a ? pa[0] : pb[0]);
  s.b = to_array(hi_a ? pa[1] : pb[1]);
  s.n0 = to_array(a.n);
  s.n1 = to_array(b.n);
  s.instance0 = a.instance;
  s.instance1 = b.instance;
  s.object0 = a.object;
  s.object1 = b.object;
  return true;
}

}  // namespace

Status validate(const IntersectionParams& p) {
  if (!(p.touch >= 0 && p.touch < 0.01))
    return Status::usage_error("intersections: touch = " + std::to_string(p.touch) + " is outside [0, 0.01)");
  return {};
}

Status find_intersections(const scene::Scene& scene, Intersections& out, const IntersectionParams& p) {
  INKWELL_TRY(validate(p));
  std::vector<Tri> tris;
  tris.reserve(scene.triangle_count());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const scene::MeshInstance& inst = scene.meshes[m];
    const scene::TriangleMesh& mesh = inst.mesh;
    const size_t nv = mesh.vertex_count();
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const std::uint32_t* idx = &mesh.indices[t * 3];
      if (idx[0] >= nv || idx[1] >= nv || idx[2] >= nv) {
        return Status::input_error("intersections: mesh '" + inst.name + "' triangle " + std::to_string(t) +
                                   " has a vertex index beyond its " + std::to_string(nv) + " vertices");
      }
      Tri tri;
      if (!make_tri(to_world(inst.model, &mesh.positions[idx[0] * 3]), to_world(inst.model, &mesh.positions[idx[1] * 3]),
                    to_world(inst.model, &mesh.positions[idx[2] * 3]), p.touch, tri))
        continue;
      tri.instance = static_cast<std::uint32_t>(m);
      tri.triangle = static_cast<std::uint32_t>(t);
      tri.object = t < mesh.object_id.size() ? mesh.object_id[t] : 1;
      tris.push_back(tri);
    }
  }
  const std::vector<detail::BoxPair> pairs = detail::overlapping_boxes(std::vector<detail::Box>(tris.begin(), tris.end()));
  Neighbours nb(scene);
  constexpr size_t kChunk = 4096;  // pairs per task
  const size_t chunks = (pairs.size() + kChunk - 1) / kChunk;
  std::vector<Intersections> part(chunks);
  tbb::parallel_for(size_t{0}, chunks, [&](size_t c) {
    Intersections& res = part[c];
    for (size_t k = c * kChunk; k < std::min(pairs.size(), (c + 1) * kChunk); ++k) {
      const Tri& a = tris[pairs[k].a];
      const Tri& b = tris[pairs[k].b];
      const bool same_object = a.instance == b.instance && a.object == b.object;
      if (same_object && (!p.within_objects || shares_corner(a, b))) continue;
      ++res.pairs_tested;
      IntersectionSegment seg;
      if (intersect(a, b, p.touch, nb, seg)) res.segments.push_back(seg);
    }
  });
  Intersections res;
  for (const Intersections& x : part) {
    res.segments.insert(res.segments.end(), x.segments.begin(), x.segments.end());
    res.pairs_tested += x.pairs_tested;
  }
  out = std::move(res);
  return {};
}

}  // namespace inkwell::toon
