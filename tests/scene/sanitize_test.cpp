// sanitize_mesh and the hard cases through load_mesh: zero-area triangles, NaN positions,
// bad indices and normals, empty meshes, non-manifold edges, inconsistent winding.
#include <inkwell/scene/mesh.h>

#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/text.h>

#include <cmath>
#include <limits>

namespace {

using inkwell::scene::load_mesh;
using inkwell::scene::MeshReport;
using inkwell::scene::sanitize_mesh;
using inkwell::scene::TriangleMesh;
using inkwell::test::contains;
using inkwell::test::ScratchDir;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool all_finite(const std::vector<float>& v) {
  for (float x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

bool has_note(const TriangleMesh& m, const std::string& text) {
  for (const auto& n : m.notes) {
    if (contains(n, text)) return true;
  }
  return false;
}

TEST(Sanitize, EmptyHandBuiltMeshIsValid) {
  TriangleMesh m;
  MeshReport r;
  ASSERT_TRUE(sanitize_mesh(m, &r).ok());
  EXPECT_EQ(m.triangle_count(), 0u);
  EXPECT_TRUE(m.notes.empty());
}

TEST(Sanitize, ZeroAreaTrianglesAreKeptAndCounted) {
  TriangleMesh m;
  // Triangle 0 is fine; 1 has three collinear corners; 2 repeats a vertex.
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
  m.indices = {0, 1, 2, 0, 1, 3, 0, 0, 2};
  MeshReport r;
  ASSERT_TRUE(sanitize_mesh(m, &r).ok());
  EXPECT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(r.degenerate_triangles, 2u);
  EXPECT_EQ(r.dropped_triangles, 0u);
  EXPECT_TRUE(has_note(m, "2 zero-area triangles kept"));
  // Empty id arrays became all 1, with names to match.
  EXPECT_EQ(m.object_id, std::vector<std::int32_t>(3, 1));
  EXPECT_EQ(m.object_names.size(), 1u);
}

TEST(Sanitize, NonFiniteVerticesDropTheirTrianglesAndLeaveNoNaN) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, kNaN, 0, 0, 0, kInf, 0};
  m.indices = {0, 1, 2, 0, 3, 2, 4, 1, 2, 0, 2, 1};
  m.object_id = {1, 2, 3, 4};
  m.material_id = {5, 6, 7, 8};
  m.corner_normals.assign(36, 0.f);
  for (size_t c = 0; c < 12; ++c) m.corner_normals[c * 3 + 2] = 1;
  MeshReport r;
  ASSERT_TRUE(sanitize_mesh(m, &r).ok());
  EXPECT_EQ(r.non_finite_vertices, 2u);
  EXPECT_EQ(r.dropped_triangles, 2u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 1}));
  EXPECT_EQ(m.object_id, (std::vector<std::int32_t>{1, 4}));
  EXPECT_EQ(m.material_id, (std::vector<std::int32_t>{5, 8}));
  EXPECT_EQ(m.corner_normals.size(), 18u);
  EXPECT_TRUE(all_finite(m.positions));
  EXPECT_EQ(m.vertex_count(), 5u);  // numbering kept; the bad ones are unused zeros
  EXPECT_TRUE(has_note(m, "2 triangles dropped: a corner is not finite"));
  // Names padded so that names[id - 1] exists for every id.
  EXPECT_EQ(m.material_names.size(), 8u);
}

TEST(Sanitize, IndicesPastTheVerticesAreDropped) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.indices = {0, 1, 2, 0, 1, 3};
  MeshReport r;
  ASSERT_TRUE(sanitize_mesh(m, &r).ok());
  EXPECT_EQ(m.triangle_count(), 1u);
  EXPECT_EQ(r.dropped_triangles, 1u);
  EXPECT_TRUE(has_note(m, "past the 3 vertices"));
}

TEST(Sanitize, BadCornerNormalsBecomeTheFaceNormal) {
  TriangleMesh m;
  // Triangle 0 lies in z = 0, counter-clockwise from +z: face normal (0,0,1) by hand.
  // Triangle 1 lies in x = 0 with corners (0,0,0), (0,1,0), (0,0,1): e1 x e2 = (1,0,0).
  // Triangle 2 is degenerate: a zero normal there becomes (0,0,1).
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0, 0};
  m.indices = {0, 1, 2, 0, 2, 3, 0, 1, 4};
  m.corner_normals = {kNaN, 0, 0, 0, 0, 0, 0, 0, 2,    // NaN, zero, length 2
                      0, kInf, 0, 1, 0, 0, 0.6f, 0.8f, 0,  // Inf, fine, fine
                      0, 0, 0, 0, 0, 0, 0, 1, 0};          // zero, zero, fine
  MeshReport r;
  ASSERT_TRUE(sanitize_mesh(m, &r).ok());
  const std::vector<float> expected = {0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0.6f, 0.8f, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0};
  EXPECT_EQ(m.corner_normals, expected);
  EXPECT_EQ(r.repaired_normals, 5u);
  EXPECT_EQ(r.rescaled_normals, 1u);
  EXPECT_EQ(r.degenerate_triangles, 1u);
}

TEST(Sanitize, BrokenArraysAreRefusedUnchanged) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.indices = {0, 1, 2};
  m.object_id = {1, 1};
  inkwell::Status s = sanitize_mesh(m);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(contains(s.message(), "object_id has 2 entries for 1 triangles")) << s.message();
  m.object_id = {0};
  s = sanitize_mesh(m);
  EXPECT_TRUE(contains(s.message(), "object_id[0] = 0")) << s.message();
  m.object_id = {1};
  m.corner_normals = {0, 0, 1};
  s = sanitize_mesh(m);
  EXPECT_TRUE(contains(s.message(), "corner_normals has 3 floats for 1 triangles")) << s.message();
}

// Three triangles on the edge 0-1 (a fin): all kept, one non-manifold edge. In OBJ (our
// reader) and PLY (OpenMesh, which adds the third face with copied vertices that we fold
// back), so the indices are the file's in both.
TEST(Sanitize, NonManifoldEdgeKeepsAllThreeTriangles) {
  ScratchDir dir;
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 3\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"fin.obj", obj}, {"fin.ply", ply}}) {
    MeshReport r;
    auto m = load_mesh(dir.write(name, text), {}, &r);
    ASSERT_TRUE(m.ok()) << name << ": " << m.status().message();
    EXPECT_EQ(m->triangle_count(), 3u) << name;
    EXPECT_EQ(m->vertex_count(), 5u) << name;
    EXPECT_EQ(m->indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 3, 0, 1, 4})) << name;
    EXPECT_EQ(r.non_manifold_edges, 1u) << name;
    EXPECT_EQ(r.unread_faces, 0u) << name;
    EXPECT_TRUE(has_note(*m, "1 non-manifold edges")) << name;
  }
}

// Two triangles that both run 0 -> 1: one inconsistent edge, both kept (OpenMesh would
// not attach the second one to the first).
TEST(Sanitize, InconsistentWindingIsCountedNotChanged) {
  ScratchDir dir;
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nf 1 2 3\nf 1 2 4\n";
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n3 0 1 2\n3 0 1 3\n";
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"flip.obj", obj}, {"flip.off", off}}) {
    MeshReport r;
    auto m = load_mesh(dir.write(name, text), {}, &r);
    ASSERT_TRUE(m.ok()) << name << ": " << m.status().message();
    EXPECT_EQ(m->indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3})) << name;
    EXPECT_EQ(r.inconsistent_edges, 1u) << name;
    EXPECT_EQ(r.non_manifold_edges, 0u) << name;
    EXPECT_TRUE(has_note(*m, "1 edges with inconsistent winding")) << name;
  }
}

TEST(Sanitize, NaNInAFileIsDroppedWithANoteNamingTheFile) {
  ScratchDir dir;
  const std::string path = dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nf 1 2 3\nf 1 4 3\n");
  MeshReport r;
  auto m = load_mesh(path, {}, &r);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->triangle_count(), 1u);
  EXPECT_EQ(r.non_finite_vertices, 1u);
  EXPECT_TRUE(all_finite(m->positions));
  EXPECT_TRUE(has_note(*m, path + ": 1 triangles dropped"));

  auto all_bad = load_mesh(dir.write("allnan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_FALSE(all_bad.ok());
  EXPECT_TRUE(contains(all_bad.status().message(), "allnan.obj: no triangles left")) << all_bad.status().message();
}

TEST(Sanitize, SanitizeOffKeepsTheRawData) {
  ScratchDir dir;
  inkwell::scene::MeshLoadParams p;
  p.sanitize = false;
  auto m = load_mesh(dir.write("raw.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nf 1 2 3\nf 1 4 3\n"), p);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->triangle_count(), 2u);
  EXPECT_TRUE(std::isnan(m->positions[9]));
}

}  // namespace
