// load_mesh: the OBJ reader (groups, materials, per-corner normals, fans, errors) and the
// OpenMesh formats (PLY ASCII/binary, OFF, STL ASCII/binary) on files written here by hand.
#include <inkwell/scene/mesh.h>

#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/text.h>

#include <cstring>

namespace {

using inkwell::scene::load_mesh;
using inkwell::scene::MeshReport;
using inkwell::scene::TriangleMesh;
using inkwell::test::contains;
using inkwell::test::ScratchDir;

// The unit tetrahedron, faces wound counter-clockwise seen from outside (checked by hand:
// (0,2,1) has normal -z, (0,1,3) -y, (0,3,2) -x, (1,2,3) +(1,1,1)).
const float kTetV[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const unsigned kTetF[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

const char* kTetPlyHeader =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n";

std::string tet_ply_ascii() {
  return std::string("ply\nformat ascii 1.0\ncomment hand-written tetrahedron\n") + kTetPlyHeader +
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}

std::string tet_ply_binary() {
  std::string s = std::string("ply\nformat binary_little_endian 1.0\n") + kTetPlyHeader;
  for (const auto& v : kTetV) s.append(reinterpret_cast<const char*>(v), 12);
  for (const auto& f : kTetF) {
    s.push_back(3);
    for (unsigned i : f) {
      const std::int32_t k = static_cast<std::int32_t>(i);
      s.append(reinterpret_cast<const char*>(&k), 4);
    }
  }
  return s;
}

std::string tet_off() { return "OFF\n# tetrahedron\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"; }

std::string tet_stl_ascii() {
  std::string s = "solid tet\n";
  for (const auto& f : kTetF) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (unsigned i : f) {
      s += "   vertex " + std::to_string(kTetV[i][0]) + " " + std::to_string(kTetV[i][1]) + " " +
           std::to_string(kTetV[i][2]) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid tet\n";
}

std::string tet_stl_binary() {
  std::string s(80, '\0');
  s.replace(0, 10, "binary tet");
  const std::uint32_t n = 4;
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : kTetF) {
    const float normal[3] = {0, 0, 0};
    s.append(reinterpret_cast<const char*>(normal), 12);
    for (unsigned i : f) s.append(reinterpret_cast<const char*>(kTetV[i]), 12);
    s.append(2, '\0');  // attribute byte count
  }
  return s;
}

// Every triangle's corners are the tetrahedron's, in the file's order.
void expect_tetrahedron(const TriangleMesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(m.triangle_count(), 4u);
  ASSERT_EQ(m.vertex_count(), 4u);
  for (size_t t = 0; t < 4; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[t * 3 + k];
      ASSERT_LT(v, 4u);
      for (int a = 0; a < 3; ++a) EXPECT_EQ(m.positions[v * 3 + a], kTetV[kTetF[t][k]][a]) << "triangle " << t;
    }
  }
  EXPECT_TRUE(m.corner_normals.empty());
  EXPECT_EQ(m.object_id, std::vector<std::int32_t>(4, 1));
  EXPECT_EQ(m.material_id, std::vector<std::int32_t>(4, 1));
  EXPECT_EQ(m.object_names, std::vector<std::string>{"tet"});
  EXPECT_EQ(m.material_names, std::vector<std::string>{"default"});
}

TEST(MeshFormats, TetrahedronRoundTripsThroughEveryFormat) {
  ScratchDir dir;
  const std::pair<std::string, std::string> files[] = {
      {"ply/tet.ply", tet_ply_ascii()}, {"plyb/tet.ply", tet_ply_binary()}, {"off/tet.off", tet_off()},
      {"stl/tet.stl", tet_stl_ascii()}, {"stlb/tet.stl", tet_stl_binary()}, {"upper/tet.PLY", tet_ply_ascii()},
  };
  for (const auto& [name, text] : files) {
    MeshReport r;
    auto m = load_mesh(dir.write(name, text), {}, &r);
    ASSERT_TRUE(m.ok()) << name << ": " << m.status().message();
    expect_tetrahedron(*m, name);
    // Closed and consistently wound: the census finds nothing, so there are no notes.
    EXPECT_EQ(r.non_manifold_edges, 0u) << name;
    EXPECT_EQ(r.inconsistent_edges, 0u) << name;
    EXPECT_EQ(r.unread_faces, 0u) << name;
    EXPECT_TRUE(m->notes.empty()) << name << ": " << m->notes.front();
  }
}

TEST(MeshFormats, PolygonsAreFannedFromTheirFirstCorner) {
  ScratchDir dir;
  const std::string quad_ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                               "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 1 2 3 0\n";
  const std::string pent_off = "OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n";
  const std::string quad_obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 2 3 4 1\n";
  auto ply = load_mesh(dir.write("quad.ply", quad_ply));
  ASSERT_TRUE(ply.ok()) << ply.status().message();
  EXPECT_EQ(ply->indices, (std::vector<std::uint32_t>{1, 2, 3, 1, 3, 0}));
  auto off = load_mesh(dir.write("pent.off", pent_off));
  ASSERT_TRUE(off.ok()) << off.status().message();
  EXPECT_EQ(off->indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  auto obj = load_mesh(dir.write("quad.obj", quad_obj));
  ASSERT_TRUE(obj.ok()) << obj.status().message();
  EXPECT_EQ(obj->indices, (std::vector<std::uint32_t>{1, 2, 3, 1, 3, 0}));
}

TEST(MeshFormats, PlyVertexNormalsBecomeCornerNormals) {
  ScratchDir dir;
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0 0 0 1\n1 0 0 0.6 0 0.8\n0 1 0 0 0.6 0.8\n3 0 1 2\n";
  auto m = load_mesh(dir.write("n.ply", ply));
  ASSERT_TRUE(m.ok()) << m.status().message();
  const std::vector<float> expected = {0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f};
  EXPECT_EQ(m->corner_normals, expected);
}

TEST(MeshFormats, FacesOpenMeshCannotKeepAreCounted) {
  ScratchDir dir;
  // The tetrahedron plus a fifth face with a repeated vertex (zero area).
  std::string ply = tet_ply_ascii();
  ply.replace(ply.find("element face 4"), 14, "element face 5");
  ply += "3 0 0 1\n";
  MeshReport r;
  auto m = load_mesh(dir.write("tet.ply", ply), {}, &r);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->triangle_count(), 4u);
  EXPECT_EQ(r.unread_faces, 1u);
  ASSERT_FALSE(m->notes.empty());
  EXPECT_TRUE(contains(m->notes.front(), "1 of 5 faces not read")) << m->notes.front();
}

// OpenMesh's own lines (omerr: "Unexpected end of file while reading.") printed before our
// one-line error; only ours is said.
TEST(MeshFormats, OpenMeshPrintsNothingOfItsOwn) {
  ScratchDir dir;
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1\n";
  testing::internal::CaptureStderr();
  auto m = load_mesh(dir.write("short.ply", ply));
  const std::string printed = testing::internal::GetCapturedStderr();
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().message(), dir.file("short.ply") + ": OpenMesh could not read it as ply (malformed file?)");
  EXPECT_EQ(printed, "");
}

TEST(MeshFormats, OffCommentsAreAllowed) {
  ScratchDir dir;
  // OpenMesh's OFF reader alone reads nothing from this (it takes '#' for data).
  auto m = load_mesh(dir.write("tet.off", "OFF # a tetrahedron\n# counts:\n4 4 6\n0 0 0\n1 0 0 # x\n0 1 0\n0 0 1\n"
                                          "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->triangle_count(), 4u);
  EXPECT_EQ(m->indices, (std::vector<std::uint32_t>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
}

// Inputs on which OpenMesh 9's readers loop (for ever, or ~4e9 times) are refused first.
TEST(MeshFormats, CorruptFilesAreRefusedNotHung) {
  ScratchDir dir;
  const std::string ply = tet_ply_ascii();
  std::string negative = ply, malformed = ply, cut = ply.substr(0, ply.find("end_header") - 8);
  negative.replace(negative.find("3 1 2 3"), 7, "-3 1 2 3");
  malformed.replace(malformed.find("0 1 0\n"), 6, "0 1.5-2 0\n");
  std::string binary = tet_ply_binary();
  binary[binary.size() - 13] = char(0xff);  // the last face's length byte: 255 indices
  std::string big = ply;
  big.replace(big.find("element face 4"), 14, "element face 4000000");
  const std::pair<std::string, std::string> cases[] = {
      {"cut.ply", cut},
      {"negative.ply", negative},
      {"malformed.ply", malformed},
      {"binary.ply", binary},
      {"big.ply", big},
      {"word.off", "OeF\n4 4 6\n"},
      {"length.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n"},
      {"text.stl", "not an stl file\n"},
  };
  const std::string expected[] = {
      "cut.ply: PLY header has no end_header",
      "negative.ply: line 18: \"-3\" in face 3 is not a list length (a count)",
      "malformed.ply: line 13: \"1.5-2\" in vertex 2 is not a float",
      "binary.ply: face 3: list length 255 runs past the end of the file",
      "big.ply: PLY header line 8: element face count 4000000 exceeds the file's size",
      "word.off: not an OFF file (first word \"OeF\")",
      "length.off: line 6: face length \"-3\" is not the count of the indices after it",
      "text.stl: not an STL file",
  };
  for (size_t i = 0; i < std::size(cases); ++i) {
    auto m = load_mesh(dir.write(cases[i].first, cases[i].second));
    ASSERT_FALSE(m.ok()) << cases[i].first;
    EXPECT_TRUE(contains(m.status().message(), expected[i])) << m.status().message();
  }
}

TEST(ObjReader, GroupsAndMaterialsGetIdsInOrderOfFirstAppearance) {
  ScratchDir dir;
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "f 1 2 3\n"                       // before any o / usemtl: the file stem, "default"
      "o a\nusemtl red\nf 1 2 4\n"
      "o b\nusemtl blue\nf 2 3 4\n"
      "o a\nusemtl red\nf 1 3 4\n";     // back to a / red: their first ids again
  auto m = load_mesh(dir.write("parts.obj", obj));
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->object_names, (std::vector<std::string>{"parts", "a", "b"}));
  EXPECT_EQ(m->material_names, (std::vector<std::string>{"default", "red", "blue"}));
  EXPECT_EQ(m->object_id, (std::vector<std::int32_t>{1, 2, 3, 2}));
  EXPECT_EQ(m->material_id, (std::vector<std::int32_t>{1, 2, 3, 2}));
}

TEST(ObjReader, KeepsPerCornerNormalsAsWritten) {
  ScratchDir dir;
  // Vertex 1 carries a different normal in each face (a hard edge); values not unit-exact
  // in float, within 1e-3 of unit length: they must come through untouched.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "vn 0 0 1\nvn 0.577350 0.577350 0.577350\nvn 0 -1 0\n"
      "f 1//1 2//1 3//1\nf 1//3 4//2 2//3\n";
  auto m = load_mesh(dir.write("split.obj", obj));
  ASSERT_TRUE(m.ok()) << m.status().message();
  const std::vector<float> expected = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, -1, 0, 0.577350f, 0.577350f, 0.577350f, 0, -1, 0};
  EXPECT_EQ(m->corner_normals, expected);
}

TEST(ObjReader, NegativeIndicesAndTextureForms) {
  ScratchDir dir;
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf -3/-3 -2/-2 -1/-1\nv 0 0 1\nf 1/1 2/2 -1/3\n";
  auto m = load_mesh(dir.write("neg.obj", obj));
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3}));
}

TEST(ObjReader, TextureCoordinatesBecomeCornerUvsWhenEveryCornerHasOne) {
  ScratchDir dir;
  // The negative-index file above: its corners' vt, in triangle order.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf -3/-3 -2/-2 -1/-1\nv 0 0 1\nf 1/1 2/2 -1/3\n";
  auto m = load_mesh(dir.write("uv.obj", obj));
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->corner_uvs, (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
  // One corner without vt: none are used, and the notes say why.
  auto some = load_mesh(dir.write("some.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nf 1/1 2/2 3\n"));
  ASSERT_TRUE(some.ok()) << some.status().message();
  EXPECT_TRUE(some->corner_uvs.empty());
  bool noted = false;
  for (const std::string& n : some->notes) noted = noted || contains(n, "1 of 3 triangle corners have no vt");
  EXPECT_TRUE(noted);
  // A vt index past the file's vt lines is no error (vt was never required): that corner has none.
  auto past = load_mesh(dir.write("past.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/7 3/1\n"));
  ASSERT_TRUE(past.ok()) << past.status().message();
  EXPECT_TRUE(past->corner_uvs.empty());
  // Non-finite coordinates: the mesh falls back to no texture coordinates, noted.
  auto nan = load_mesh(dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 nan\nf 1/1 2/1 3/1\n"));
  ASSERT_TRUE(nan.ok()) << nan.status().message();
  EXPECT_TRUE(nan->corner_uvs.empty());
  // A bad vt line is an error naming it.
  auto bad = load_mesh(dir.write("bad_vt.obj", "v 0 0 0\nvt 0 x\n"));
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(contains(bad.status().message(), "bad_vt.obj: line 2: bad texture coordinate (expected 2 numbers): \"0 x\""))
      << bad.status().message();
}

TEST(ObjReader, ErrorsNameTheFileAndLine) {
  ScratchDir dir;
  struct Case {
    std::string text, expected;
  } cases[] = {
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n\nf 1 2 9\n", "bad.obj: line 6: face vertex index 9 > 4 vertices"},
      {"v 0 0 0\nv 1 x 0\n", "bad.obj: line 2: bad vertex (expected 3 numbers): \"1 x 0\""},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", "bad.obj: line 3: face with 2 corners (needs at least 3)"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "bad.obj: line 4: face vertex index 0 (OBJ indices start at 1)"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", "bad.obj: line 5: face normal index 2 > 1 normal"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a\n", "bad.obj: line 4: bad face corner \"a\""},
  };
  for (const Case& c : cases) {
    auto m = load_mesh(dir.write("bad.obj", c.text));
    ASSERT_FALSE(m.ok()) << c.expected;
    EXPECT_TRUE(contains(m.status().message(), c.expected)) << m.status().message();
    EXPECT_EQ(m.status().kind(), inkwell::ErrorKind::Input);
  }
}

TEST(MeshErrors, MissingFileUnknownExtensionAndNoTriangles) {
  ScratchDir dir;
  auto missing = load_mesh(dir.file("nope.obj"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().message(), dir.file("nope.obj") + ": file not found");

  auto ext = load_mesh(dir.write("mesh.xyz", "v 0 0 0\n"));
  ASSERT_FALSE(ext.ok());
  EXPECT_TRUE(contains(ext.status().message(), "mesh.xyz: unknown mesh extension \".xyz\"")) << ext.status().message();

  // Vertices but no faces, in the OBJ reader and through OpenMesh.
  const std::string points_ply = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                 "property float z\nend_header\n0 0 0\n1 0 0\n";
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"},
                                   {"points.ply", points_ply},
                                   {"empty.off", "OFF\n0 0 0\n"}}) {
    auto m = load_mesh(dir.write(name, text));
    ASSERT_FALSE(m.ok()) << name;
    EXPECT_EQ(m.status().message(), dir.file(name) + ": no triangles");
  }
}

}  // namespace
