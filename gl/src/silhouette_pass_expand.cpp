// append_expanded_hull: the edge-expansion method's geometry (lecture class 2c). Every face is
// moved out along its own unit face normal by s = per_depth * (planar depth of the corner), so
// a face keeps its shape and its plane's orientation; moving faces apart opens a gap along
// every edge with two faces (a quad between the edge's two moved copies) and around every
// vertex (one triangle per edge end: the two moved copies of the vertex and the vertex moved
// along its mean normal; around a manifold vertex these fan-fill the gap polygon). All of it
// is built here, already moved, in double, then drawn as back faces behind the front faces.
// Orientation of the fill: outward = the sum of the two face normals; a fill triangle is wound
// so its own winding normal agrees with it, so the fragment shader's facing test holds for it
// as for the moved faces. Edges whose faces agree (flat: nothing opens) or fold onto each other
// (n0 + n1 ~ 0: no outward side) add nothing.
#include "silhouette_math.h"
#include "silhouette_pass_internal.h"

#include <algorithm>

namespace inkwell::gl::detail {

namespace {

using namespace sil;

constexpr double kFlat = 1 - 1e-12;   // n0.n1 above this: coplanar faces, no gap to fill
constexpr double kFolded = 1e-6;      // |n0 + n1| below this: faces folded back, no outward side

void emit(const Vec3& a, Vec3 b, Vec3 c, const Vec3& outward, std::vector<SilTriVertex>& out) {
  if (dot(cross(sub(b, a), sub(c, a)), outward) < 0) std::swap(b, c);
  for (const Vec3* p : {&a, static_cast<const Vec3*>(&b), static_cast<const Vec3*>(&c)}) {
    SilTriVertex v{};
    put(v.position, *p);
    out.push_back(v);
  }
}

double push_of(const Vec3& p, double per_depth) { return per_depth * std::max(-p[2], 0.0); }

}  // namespace

void append_expanded_hull(const scene::TriangleMesh& mesh, const std::vector<Vec3>& view,
                          const std::vector<char>& usable_vertex, const std::vector<Vec3>& face,
                          const toon::MeshEdges& me, const scene::Mat4& model_view, double per_depth,
                          SilGeometry& out) {
  // The moved faces.
  const size_t nt = mesh.triangle_count();
  for (size_t t = 0; t < nt; ++t) {
    const std::uint32_t* tri = &mesh.indices[t * 3];
    if (!usable_vertex[tri[0]] || !usable_vertex[tri[1]] || !usable_vertex[tri[2]]) continue;
    const Vec3 n = unit_or_zero(face[t]);
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = view[tri[k]];
      SilTriVertex v{};
      put(v.position, add(p, scale(n, push_of(p, per_depth))));
      out.hull.push_back(v);
    }
  }
  // Mean normal per welded vertex: each face at a vertex has two edges there, so summing the
  // (area-weighted) normals of every edge's faces counts each face twice: the same mean.
  const size_t nv = me.positions.size() / 3;
  std::vector<Vec3> mean(nv, Vec3{0, 0, 0});
  for (const toon::MeshEdge& e : me.edges) {
    for (std::int32_t f : {e.face0, e.face1}) {
      if (f < 0) continue;
      mean[e.v0] = add(mean[e.v0], face[static_cast<size_t>(f)]);
      mean[e.v1] = add(mean[e.v1], face[static_cast<size_t>(f)]);
    }
  }
  // The gaps.
  for (const toon::MeshEdge& e : me.edges) {
    if (e.face0 < 0 || e.face1 < 0) continue;  // a border opens no gap
    const Vec3 n0 = unit_or_zero(face[static_cast<size_t>(e.face0)]);
    const Vec3 n1 = unit_or_zero(face[static_cast<size_t>(e.face1)]);
    const Vec3 outward = add(n0, n1);
    if (dot(n0, n1) > kFlat || dot(outward, outward) < kFolded * kFolded) continue;
    const Vec3 p0 = transform_point(model_view, &me.positions[e.v0 * 3]);
    const Vec3 p1 = transform_point(model_view, &me.positions[e.v1 * 3]);
    if (!usable(p0) || !usable(p1)) continue;
    const double s0 = push_of(p0, per_depth), s1 = push_of(p1, per_depth);
    const Vec3 a0 = add(p0, scale(n0, s0)), b0 = add(p1, scale(n0, s1));
    const Vec3 a1 = add(p0, scale(n1, s0)), b1 = add(p1, scale(n1, s1));
    emit(a0, b0, b1, outward, out.hull);
    emit(a0, b1, a1, outward, out.hull);
    const Vec3 m0 = unit_or_zero(mean[e.v0]), m1 = unit_or_zero(mean[e.v1]);
    emit(a0, a1, add(p0, scale(m0, s0)), outward, out.hull);
    emit(b0, b1, add(p1, scale(m1, s1)), outward, out.hull);
  }
}

}  // namespace inkwell::gl::detail
