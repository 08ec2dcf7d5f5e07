// build_silhouette_geometry: scene -> view-space triangle corners (with the shell's welded push
// normals) and edge lines (with both face normals), from view_mesh.h's preparation.
// The edge-expansion hull is silhouette_pass_expand.cpp.
#include "silhouette_math.h"
#include "silhouette_pass_internal.h"
#include "view_mesh.h"

#include <inkwell/toon/intersections.h>
#include <inkwell/toon/mesh_edges.h>

#include <array>
#include <cmath>
#include <algorithm>

namespace inkwell::gl::detail {

namespace {

using namespace sil;

// One edge line: both ends carry the two faces' normals and the flags.
void push_edge(const Vec3& p0, const Vec3& p1, const Vec3& n0, const Vec3& n1, std::uint32_t flags, SilGeometry& out) {
  for (const Vec3* p : {&p0, &p1}) {
    SilEdgeVertex ev{};
    put(ev.position, *p);
    put(ev.n0, n0);
    put(ev.n1, n1);
    ev.flags = flags;
    out.edges.push_back(ev);
  }
}

Status flatten(const scene::MeshInstance& inst, size_t index, const gbuffer::Camera& cam,
               const SilGeometryRequest& req, SilGeometry& out) {
  const bool edges = req.edges, push = req.push, expand = req.expand_per_depth > 0;
  const scene::TriangleMesh& mesh = inst.mesh;
  ViewMesh vm;
  INKWELL_TRY(make_view_mesh(inst, index, cam, vm));
  const std::string& where = vm.where;
  const std::vector<Vec3>& view = vm.view;
  const std::vector<char>& ok = vm.usable;
  const std::vector<Vec3>& face = vm.face;
  const size_t nt = mesh.triangle_count();
  if ((edges || expand) && vm.non_uniform_scale)
    out.notes.push_back(where + ": non-uniform scale; crease angles are measured in object space");
  // Triangles, with the push normal: the welded mean normal at the corner's position.
  std::vector<size_t> slot;
  std::vector<Vec3> sum;
  if (push) welded_normals(mesh, vm, slot, sum);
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
  if (expand) append_expanded_hull(mesh, view, ok, face, me, vm.model_view, req.expand_per_depth, out);
  if (!edges) return {};
  for (const toon::MeshEdge& e : me.edges) {
    if (e.face0 < 0) continue;
    const Vec3 p0 = transform_point(vm.model_view, &me.positions[e.v0 * 3]);
    const Vec3 p1 = transform_point(vm.model_view, &me.positions[e.v1 * 3]);
    if (!usable(p0) || !usable(p1)) {
      ++out.dropped_edges;
      continue;
    }
    const Vec3 n0 = unit_or_zero(face[static_cast<size_t>(e.face0)]);
    const Vec3 n1 = e.face1 >= 0 ? unit_or_zero(face[static_cast<size_t>(e.face1)]) : Vec3{0, 0, 0};
    std::uint32_t flags = 0;
    if (e.flags & toon::kEdgeBorder) flags |= kSilBorder;
    if (e.flags & (toon::kEdgeCrease | toon::kEdgeNonManifold | toon::kEdgeFlipped)) flags |= kSilCrease;
    if (e.flags & toon::kEdgeMaterial) flags |= kSilMaterial;
    push_edge(p0, p1, n0, n1, flags, out);
  }
  return {};
}

// The scene's intersection curves as edge lines: ends and the two faces' normals in view space
// (the camera's view is rigid, so its rotation maps normals).
Status append_intersections(const scene::Scene& s, const gbuffer::Camera& cam, SilGeometry& out) {
  toon::Intersections x;
  INKWELL_TRY(toon::find_intersections(s, x));
  auto rotate = [&](const std::array<double, 3>& n) {
    Vec3 r{};
    for (int i = 0; i < 3; ++i) r[i] = cam.view[i][0] * n[0] + cam.view[i][1] * n[1] + cam.view[i][2] * n[2];
    return unit_or_zero(r);
  };
  auto to_view = [&](const std::array<double, 3>& p) {
    Vec3 r{};
    for (int i = 0; i < 3; ++i) r[i] = cam.view[i][0] * p[0] + cam.view[i][1] * p[1] + cam.view[i][2] * p[2] + cam.view[i][3];
    return r;
  };
  out.edges.reserve(out.edges.size() + x.segments.size() * 2);
  for (const toon::IntersectionSegment& seg : x.segments) {
    const Vec3 p0 = to_view(seg.a), p1 = to_view(seg.b);
    if (!usable(p0) || !usable(p1)) {
      ++out.dropped_edges;
      continue;
    }
    const Vec3 n0 = rotate(seg.n0), n1 = rotate(seg.n1);
    push_edge(p0, p1, n0, n1, kSilIntersection, out);
    ++out.intersection_segments;
  }
  out.notes.push_back("intersections: " + std::to_string(out.intersection_segments) + " segments (" +
                      std::to_string(x.pairs_tested) + " triangle pairs tested)");
  return {};
}

}  // namespace

Status build_silhouette_geometry(const scene::Scene& s, const gbuffer::Camera& cam, const SilGeometryRequest& r,
                                 SilGeometry& out) {
  out = SilGeometry{};
  INKWELL_TRY(scene::check_scene_size(s, "scene"));
  out.triangles.reserve(s.triangle_count() * 3);  // once: an exact reserve per instance copies it each time
  for (size_t i = 0; i < s.meshes.size(); ++i) INKWELL_TRY(flatten(s.meshes[i], i, cam, r, out));
  if (r.edges && r.intersections) INKWELL_TRY(append_intersections(s, cam, out));
  out.scene_corners = out.triangles.size();
  out.triangles.insert(out.triangles.end(), out.hull.begin(), out.hull.end());
  out.hull = {};
  return {};
}

}  // namespace inkwell::gl::detail
