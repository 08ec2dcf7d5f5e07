// Edge census on hand-built meshes whose answers follow from the geometry.
#include <inkwell/toon/mesh_edges.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace inkwell::toon {
namespace {

using scene::TriangleMesh;

TriangleMesh mesh(std::vector<float> pos, std::vector<std::uint32_t> idx, std::vector<std::int32_t> mat = {}) {
  TriangleMesh m;
  m.positions = std::move(pos);
  m.indices = std::move(idx);
  const size_t t = m.indices.size() / 3;
  m.object_id.assign(t, 1);
  m.material_id = mat.empty() ? std::vector<std::int32_t>(t, 1) : std::move(mat);
  return m;
}

// Two triangles hinged on the edge (0,0,0)-(1,0,0): one flat in z = 0 (y > 0), the other
// rotated about the x axis so that the angle between their normals is `deg`.
TriangleMesh hinge(double deg) {
  const double a = deg * 3.14159265358979323846 / 180.0;
  // Face A: (0,0,0), (1,0,0), (0.5,1,0): normal +z. Face B shares the edge (wound the other
  // way along it) and lies in direction (0, -cos a, sin a): its normal is +z turned by a.
  return mesh({0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, float(-std::cos(a)), float(std::sin(a))}, {0, 1, 2, 1, 0, 3});
}

const MeshEdge* find(const MeshEdges& e, std::uint32_t a, std::uint32_t b) {
  for (const MeshEdge& x : e.edges)
    if (x.v0 == std::min(a, b) && x.v1 == std::max(a, b)) return &x;
  return nullptr;
}

TEST(MeshEdges, DihedralPairsAroundTheThreshold) {
  for (double deg : {59.0, 61.0}) {
    MeshEdges e;
    ASSERT_TRUE(classify_edges(hinge(deg), e).ok());
    const MeshEdge* shared = find(e, 0, 1);
    ASSERT_NE(shared, nullptr);
    EXPECT_EQ(bool(shared->flags & kEdgeCrease), deg > 60) << deg << " degrees";
    EXPECT_NEAR(shared->cos_dihedral, std::cos(deg * 3.14159265358979323846 / 180.0), 1e-6);
    EXPECT_EQ(e.count(kEdgeBorder), 4u);  // the four outer edges
  }
}

TEST(MeshEdges, FlatStripHasNoCreaseAndATetrahedronIsAllCreases) {
  MeshEdges e;
  ASSERT_TRUE(classify_edges(hinge(0.0001), e).ok());
  EXPECT_EQ(e.count(kEdgeCrease), 0u);
  // Regular-ish tetrahedron, outward winding: normals of adjacent faces meet at ~109.5 deg.
  TriangleMesh t = mesh({1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1}, {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2});
  ASSERT_TRUE(classify_edges(t, e).ok());
  EXPECT_EQ(e.edges.size(), 6u);
  EXPECT_EQ(e.count(kEdgeCrease), 6u);
  EXPECT_EQ(e.count(kEdgeBorder), 0u);
  EXPECT_EQ(e.count(kEdgeFlipped), 0u);
  for (const MeshEdge& x : e.edges) EXPECT_NEAR(x.cos_dihedral, -1.0 / 3.0, 1e-6);
}

TEST(MeshEdges, NonManifoldTEdgeIsSharp) {
  // Three triangles on the edge 0-1.
  TriangleMesh m = mesh({0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, -1, 0, 0.5f, 0, 1}, {0, 1, 2, 1, 0, 3, 0, 1, 4});
  MeshEdges e;
  ASSERT_TRUE(classify_edges(m, e).ok());
  const MeshEdge* shared = find(e, 0, 1);
  ASSERT_NE(shared, nullptr);
  EXPECT_TRUE(shared->flags & kEdgeNonManifold);
  EXPECT_TRUE(shared->flags & kEdgeCrease);
}

TEST(MeshEdges, FlippedWindingIsSharpEvenWhenCoplanar) {
  // The coplanar strip of hinge(0), second face wound the same way along the shared edge.
  TriangleMesh m = mesh({0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, -1, 0}, {0, 1, 2, 0, 1, 3});
  MeshEdges e;
  ASSERT_TRUE(classify_edges(m, e).ok());
  const MeshEdge* shared = find(e, 0, 1);
  ASSERT_NE(shared, nullptr);
  EXPECT_TRUE(shared->flags & kEdgeFlipped);
  EXPECT_TRUE(shared->flags & kEdgeCrease);
}

TEST(MeshEdges, DegenerateAndNonFiniteFacesAreLeftOut) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Face 0 is fine, face 1 is zero-area (collinear), face 2 has a NaN corner.
  TriangleMesh m = mesh({0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, nan, 0, 0}, {0, 1, 2, 0, 1, 3, 0, 2, 4});
  MeshEdges e;
  ASSERT_TRUE(classify_edges(m, e).ok());
  EXPECT_EQ(e.degenerate_faces, 2u);
  EXPECT_EQ(e.edges.size(), 3u);  // only face 0's edges, all borders
  EXPECT_EQ(e.count(kEdgeBorder), 3u);
  for (float v : e.face_normals) EXPECT_TRUE(std::isfinite(v));
}

TEST(MeshEdges, MaterialBoundaryOnACoplanarEdge) {
  TriangleMesh m = hinge(0.0001);
  m.material_id = {1, 2};
  MeshEdges e;
  ASSERT_TRUE(classify_edges(m, e).ok());
  const MeshEdge* shared = find(e, 0, 1);
  ASSERT_NE(shared, nullptr);
  EXPECT_EQ(shared->flags, kEdgeMaterial);
}

TEST(MeshEdges, WeldingJoinsDuplicatedCorners) {
  // The hinge with the shared edge's vertices duplicated (as STL stores it).
  TriangleMesh m = mesh({0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 1, 0, 0, 0, 0, 0, 0.5f, -1, 0}, {0, 1, 2, 3, 4, 5});
  MeshEdges e;
  ASSERT_TRUE(classify_edges(m, e).ok());
  EXPECT_EQ(e.edges.size(), 5u);
  EXPECT_EQ(e.count(kEdgeBorder), 4u);
  EdgeParams p;
  p.weld = false;
  ASSERT_TRUE(classify_edges(m, e, p).ok());
  EXPECT_EQ(e.count(kEdgeBorder), 6u);
}

TEST(MeshEdges, ErrorsNameTheProblem) {
  MeshEdges e;
  EdgeParams p;
  p.crease_deg = 180;
  EXPECT_NE(classify_edges(hinge(10), e, p).message().find("crease_deg = 180"), std::string::npos);
  TriangleMesh bad = mesh({0, 0, 0}, {0, 0, 7});
  EXPECT_NE(classify_edges(bad, e).message().find("uses vertex 7 of 1"), std::string::npos);
  TriangleMesh empty;
  ASSERT_TRUE(classify_edges(empty, e).ok());
  EXPECT_TRUE(e.edges.empty());
}

}  // namespace
}  // namespace inkwell::toon
