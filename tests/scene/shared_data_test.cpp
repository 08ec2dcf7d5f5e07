// Every mesh in ../shared/data/meshes and every Blender export in ../shared/data/scenes:
// face counts, ids, positions and per-corner normals against an independent reading of
// the files (a plain istringstream OBJ parse and nlohmann for the JSON), never against
// numbers taken from the loader.
#include <inkwell/scene/scene.h>

#include <inkwell/test/shared_data.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using inkwell::scene::TriangleMesh;

struct ObjFace {
  std::string group, material;
  std::vector<int> v, vn;  // 0-based; vn empty when the face has none
};
struct ObjFile {
  std::vector<std::array<double, 3>> v, vn;
  std::vector<ObjFace> faces;
  size_t f_lines = 0;
};

// The test's own OBJ reading: o / usemtl / v / vn / f with positive indices, which is
// what every shared file uses.
ObjFile read_obj_independently(const std::string& path) {
  ObjFile obj;
  std::ifstream in(path);
  std::string line, group, material;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "v" || key == "vn") {
      std::array<double, 3> x{};
      ls >> x[0] >> x[1] >> x[2];
      (key == "v" ? obj.v : obj.vn).push_back(x);
    } else if (key == "o") {
      ls >> group;
    } else if (key == "usemtl") {
      ls >> material;
    } else if (key == "f") {
      ++obj.f_lines;
      ObjFace f{group, material, {}, {}};
      std::string corner;
      while (ls >> corner) {  // v, v/vt, v//vn, v/vt/vn
        std::vector<std::string> fields(1);
        for (char c : corner) {
          if (c == '/') fields.emplace_back();
          else fields.back() += c;
        }
        f.v.push_back(std::stoi(fields[0]) - 1);
        if (fields.size() == 3 && !fields[2].empty()) f.vn.push_back(std::stoi(fields[2]) - 1);
      }
      obj.faces.push_back(f);
    }
  }
  return obj;
}

// Face `f`'s triangles (fan) against `m`'s triangles from `*t` on: positions to 1e-6
// relative, normals to 1e-6 absolute and unit length. Callers stop on a fatal failure
// (`*t` is then no longer aligned with the file).
void expect_face(const ObjFile& obj, const ObjFace& f, const TriangleMesh& m, size_t* t, const std::string& where) {
  for (size_t k = 1; k + 1 < f.v.size(); ++k, ++*t) {
    ASSERT_LT(*t, m.triangle_count()) << where;
    const size_t corners[3] = {0, k, k + 1};
    for (int c = 0; c < 3; ++c) {
      const auto& p = obj.v[size_t(f.v[corners[c]])];
      const std::uint32_t vi = m.indices[*t * 3 + size_t(c)];
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(m.positions[vi * 3 + size_t(a)], p[size_t(a)], 1e-6 * std::max(1.0, std::abs(p[size_t(a)])))
            << where << " triangle " << *t;
      }
      if (f.vn.empty()) continue;
      ASSERT_EQ(m.corner_normals.size(), m.triangle_count() * 9) << where;
      const auto& n = obj.vn[size_t(f.vn[corners[c]])];
      const float* got = &m.corner_normals[*t * 9 + size_t(c) * 3];
      for (int a = 0; a < 3; ++a) ASSERT_NEAR(got[a], n[size_t(a)], 1e-6) << where << " triangle " << *t;
      // Unit to what 6 decimals allow: suzanne.obj's own vn reach |n| = 1 + 1.2e-5.
      ASSERT_NEAR(std::sqrt(got[0] * got[0] + got[1] * got[1] + got[2] * got[2]), 1.0, 1e-4) << where;
    }
  }
}

size_t ply_header_faces(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream ls(line);
    std::string a, b;
    size_t n = 0;
    if ((ls >> a >> b >> n) && a == "element" && b == "face") return n;
  }
  return 0;
}

TEST(SharedMeshes, EveryFileLoadsWithItsFacesIdsAndNormals) {
  INKWELL_REQUIRE_SHARED(dir, "meshes");
  size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string path = entry.path().string(), ext = entry.path().extension().string();
    if (ext != ".obj" && ext != ".ply") continue;
    SCOPED_TRACE(path);
    auto m = inkwell::scene::load_mesh(path);
    ASSERT_TRUE(m.ok()) << m.status().message();
    ++checked;
    if (ext == ".ply") {
      EXPECT_EQ(m->triangle_count(), ply_header_faces(path));
      continue;
    }
    const ObjFile obj = read_obj_independently(path);
    size_t expected_triangles = 0;
    for (const ObjFace& f : obj.faces) expected_triangles += f.v.size() - 2;
    EXPECT_EQ(m->triangle_count(), expected_triangles);
    EXPECT_EQ(m->triangle_count(), obj.f_lines);  // every shared file is all triangles
    // Names by first appearance; ids per triangle.
    std::vector<std::string> groups, materials;
    size_t t = 0;
    for (const ObjFace& f : obj.faces) {
      const std::string g = f.group.empty() ? entry.path().stem().string() : f.group;
      const std::string mat = f.material.empty() ? "default" : f.material;
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
      if (std::find(materials.begin(), materials.end(), mat) == materials.end()) materials.push_back(mat);
      const size_t first = t;
      expect_face(obj, f, *m, &t, path);
      if (HasFatalFailure()) return;
      for (size_t k = first; k < t; ++k) {
        ASSERT_EQ(m->object_names[size_t(m->object_id[k] - 1)], g);
        ASSERT_EQ(m->material_names[size_t(m->material_id[k] - 1)], mat);
      }
    }
    EXPECT_EQ(m->object_names, groups);
    EXPECT_EQ(m->material_names, materials);
  }
  EXPECT_EQ(checked, 5u);  // bunny.obj, bunny.ply, mechanical.obj, open_cylinder.obj, suzanne.obj
}

TEST(SharedScenes, EveryExportLoadsWithPassIndicesAndExactNormals) {
  INKWELL_REQUIRE_SHARED(dir, "scenes");
  size_t checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path json_path = entry.path() / "scene.json";
    if (!fs::exists(json_path)) continue;
    SCOPED_TRACE(json_path.string());
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(json_path));
    const ObjFile obj = read_obj_independently((entry.path() / j["files"]["geometry"].get<std::string>()).string());
    auto s = inkwell::scene::load_scene(json_path.string());
    ASSERT_TRUE(s.ok()) << s.status().message();
    ++checked;
    EXPECT_EQ(s->triangle_count(), obj.f_lines);
    const auto& objects = j["objects"];
    ASSERT_EQ(s->meshes.size(), objects.size());
    for (size_t i = 0; i < objects.size(); ++i) {
      const auto& o = objects[i];
      const auto& inst = s->meshes[i];
      const std::string group = o["obj_group"];
      const int pass_index = o["pass_index"];
      std::map<std::string, int> material_pass;
      for (const auto& mat : o["materials"]) material_pass[mat["name"]] = mat["pass_index"];
      EXPECT_EQ(inst.name, o["name"].get<std::string>());
      EXPECT_EQ(inst.model, inkwell::scene::identity());
      size_t t = 0, in_group = 0;
      for (const ObjFace& f : obj.faces) {
        if (f.group != group) continue;
        in_group += f.v.size() - 2;
        const size_t first = t;
        expect_face(obj, f, inst.mesh, &t, group);
        if (HasFatalFailure()) return;
        for (size_t k = first; k < t; ++k) {
          ASSERT_EQ(inst.mesh.object_id[k], pass_index) << group;
          ASSERT_EQ(inst.mesh.material_id[k], material_pass.at(f.material)) << group << " " << f.material;
        }
      }
      EXPECT_EQ(inst.mesh.triangle_count(), in_group) << group;
      EXPECT_EQ(inst.mesh.triangle_count(), o["triangles"].get<size_t>()) << group;
    }
    const nlohmann::json cam = nlohmann::json::parse(std::ifstream(entry.path() / j["files"]["camera"].get<std::string>()));
    ASSERT_TRUE(s->camera.has_value());
    EXPECT_EQ(s->camera->fx, cam["intrinsics_px"]["fx"].get<double>());
    EXPECT_EQ(s->camera->far_clip, cam["clip_end"].get<double>());
  }
  EXPECT_EQ(checked, 6u);
}

}  // namespace
