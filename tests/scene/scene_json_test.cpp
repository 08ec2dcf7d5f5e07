// inkwell's scene JSON: the shipped sample, transforms, ids, materials, cameras, and the
// errors (unknown keys with suggestions, missing files, bad transforms).
#include <inkwell/scene/scene.h>

#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/text.h>
#include <inkwell/test/shared_data.h>

#include <cmath>

namespace {

using inkwell::scene::load_scene;
using inkwell::scene::Mat4;
using inkwell::scene::Scene;
using inkwell::test::contains;
using inkwell::test::ScratchDir;

constexpr double kPi = 3.14159265358979323846;
const char* kTri = "o tri\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";

void expect_matrix(const Mat4& got, const Mat4& want, double tol) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(got[i][j], want[i][j], tol) << "[" << i << "][" << j << "]";
  }
}

std::string error_of(const ScratchDir& dir, const std::string& json) {
  auto s = load_scene(dir.write("scene.json", json));
  return s.ok() ? "(loaded)" : s.status().message();
}

TEST(SampleScene, TrioLoadsFromTheSourceTree) {
  const std::string path = inkwell::test::source_dir() + "/samples/scenes/trio.json";
  auto s = load_scene(path);
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->meshes.size(), 3u);
  // Triangle counts from the files: ground.obj 2 faces, suzanne.obj 3936 (its README),
  // bunny.ply "element face 3674".
  EXPECT_EQ(s->meshes[0].mesh.triangle_count(), 2u);
  EXPECT_EQ(s->meshes[1].mesh.triangle_count(), 3936u);
  EXPECT_EQ(s->meshes[2].mesh.triangle_count(), 3674u);
  const char* names[3] = {"ground", "suzanne", "bunny"};
  for (int i = 0; i < 3; ++i) {
    const auto& m = s->meshes[size_t(i)];
    EXPECT_EQ(m.name, names[i]);
    EXPECT_EQ(m.mesh.object_id, std::vector<std::int32_t>(m.mesh.triangle_count(), i + 1));
    EXPECT_EQ(m.mesh.material_id, std::vector<std::int32_t>(m.mesh.triangle_count(), i + 1));
    EXPECT_TRUE(m.mesh.object_names.empty());  // one table per scene, not per instance
    EXPECT_TRUE(m.mesh.material_names.empty());
  }
  EXPECT_EQ(s->object_names, (std::vector<std::string>{"ground", "suzanne", "bunny"}));
  EXPECT_EQ(s->material_names, (std::vector<std::string>{"ground", "suzanne", "bunny"}));
  expect_matrix(s->meshes[0].model, Mat4{{{10, 0, 0, 0}, {0, 10, 0, 0}, {0, 0, 10, 0}, {0, 0, 0, 1}}}, 1e-12);
  ASSERT_TRUE(s->camera.has_value());
  EXPECT_EQ(s->camera->width, 960);
  EXPECT_EQ(s->camera->height, 540);
  EXPECT_NEAR(s->camera->fy, 270 / std::tan(17.5 * kPi / 180), 1e-9);
  ASSERT_EQ(s->lights.size(), 1u);
  EXPECT_EQ(s->lights[0].type, inkwell::scene::Light::Type::Sun);
  EXPECT_EQ(s->materials.size(), 3u);
  EXPECT_EQ(s->triangle_count(), 2u + 3936u + 3674u);
}

TEST(SceneJson, TransformObjectIsTranslateRotateScale) {
  ScratchDir dir;
  dir.write("tri.obj", kTri);
  // rotate 90 about Z, scale 2, translate (1,2,3): x -> 2x -> (0,2,0) -> (1,4,3), so the
  // columns are (0,2,0), (-2,0,0), (0,0,2) and the translation (1,2,3).
  auto s = load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj",
      "transform": {"translate": [1, 2, 3], "rotate_deg": [0, 0, 90], "scale": 2}}]})"));
  ASSERT_TRUE(s.ok()) << s.status().message();
  expect_matrix(s->meshes[0].model, Mat4{{{0, -2, 0, 1}, {2, 0, 0, 2}, {0, 0, 2, 3}, {0, 0, 0, 1}}}, 1e-12);
  // XYZ Euler: about X first, then Z. (1,0,0) -> X: (1,0,0) -> Z: (0,1,0); (0,1,0) -> (0,0,1)
  // -> (0,0,1); (0,0,1) -> (0,-1,0) -> (1,0,0). Those are the columns.
  auto e = load_scene(dir.write("e.json", R"({"meshes": [{"file": "tri.obj", "transform": {"rotate_deg": [90, 0, 90]}}]})"));
  ASSERT_TRUE(e.ok()) << e.status().message();
  expect_matrix(e->meshes[0].model, Mat4{{{0, 0, 1, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}}}, 1e-12);
  // 16 numbers, row-major.
  auto m = load_scene(dir.write("m.json", R"({"meshes": [{"file": "tri.obj",
      "transform": [1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1]}]})"));
  ASSERT_TRUE(m.ok()) << m.status().message();
  expect_matrix(m->meshes[0].model, Mat4{{{1, 0, 0, 5}, {0, 1, 0, 6}, {0, 0, 1, 7}, {0, 0, 0, 1}}}, 0);
}

TEST(SceneJson, DefaultIdsAndFileMaterials) {
  ScratchDir dir;
  dir.write("tri.obj", kTri);
  dir.write("tri.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  // Objects 1..n by order; "red" (usemtl) is listed with id 7; the PLY's "default" is not
  // listed: it gets the next free id, 8, and a note.
  auto s = load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}, {"file": "tri.ply"}, {"file": "tri.obj", "object_id": 9}],
      "materials": [{"name": "red", "id": 7, "base_color": [1, 0, 0]}]})"));
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->meshes.size(), 3u);
  EXPECT_EQ(s->meshes[0].mesh.object_id[0], 1);
  EXPECT_EQ(s->meshes[1].mesh.object_id[0], 2);
  EXPECT_EQ(s->meshes[2].mesh.object_id[0], 9);
  EXPECT_EQ(s->meshes[0].mesh.material_id[0], 7);
  EXPECT_EQ(s->meshes[1].mesh.material_id[0], 8);
  EXPECT_EQ(s->meshes[0].name, "tri");
  ASSERT_EQ(s->materials.size(), 2u);
  EXPECT_EQ(s->materials[1].name, "default");
  EXPECT_EQ(s->materials[1].id, 8);
  bool noted = false;
  for (const auto& n : s->notes) noted = noted || contains(n, "meshes[1]: material \"default\" of tri.ply is not in materials[]: given id 8");
  EXPECT_TRUE(noted);
  EXPECT_EQ(s->object_names.size(), 9u);
  EXPECT_EQ(s->object_names[8], "tri");
  EXPECT_EQ(s->object_names[4], "");
}

TEST(SceneJson, InstancesShareOneNameTableAndStayWithinTheLimits) {
  ScratchDir dir;
  dir.write("tri.obj", kTri);
  std::string meshes;
  for (int i = 0; i < 2000; ++i) meshes += std::string(i ? "," : "") + R"({"file": "tri.obj"})";
  const std::string path = dir.write("many.json", R"({"meshes": [)" + meshes + "]}");
  auto s = load_scene(path);
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->meshes.size(), 2000u);
  EXPECT_EQ(s->object_names.size(), 2000u);  // one table for the scene ...
  for (const auto& m : s->meshes) ASSERT_TRUE(m.mesh.object_names.empty() && m.mesh.material_names.empty());  // ... none per instance
  EXPECT_EQ(s->meshes[1999].mesh.object_id[0], 2000);

  inkwell::scene::SceneLimits few;
  few.max_instances = 1999;
  auto over = load_scene(path, few);
  ASSERT_FALSE(over.ok());
  EXPECT_TRUE(contains(over.status().message(), "many.json: meshes: 2000 instances; at most 1999")) << over.status().message();
  few = {};
  few.max_triangles = 1999;
  over = load_scene(path, few);
  ASSERT_FALSE(over.ok());
  EXPECT_TRUE(contains(over.status().message(), "meshes: 2000 instances draw 2000 triangles; at most 1999")) << over.status().message();
  // A bare mesh file and a scene built by hand meet the same limits.
  few.max_triangles = 0;
  over = load_scene((dir.path() / "tri.obj").string(), few);
  ASSERT_FALSE(over.ok());
  EXPECT_TRUE(contains(over.status().message(), "tri.obj: the scene draws 1 triangles; at most 0")) << over.status().message();
  few.max_triangles = 1999;
  const auto st = inkwell::scene::check_scene_size(*s, "by hand", few);
  EXPECT_TRUE(contains(st.message(), "by hand: the scene draws 2000 triangles")) << st.message();
  EXPECT_TRUE(inkwell::scene::check_scene_size(*s, "by hand").ok());
}

TEST(SceneJson, CameraFromCameraJsonResized) {
  ScratchDir dir;
  dir.write("tri.obj", kTri);
  dir.write("cams/cam.json", R"({"resolution": [640, 480], "clip_start": 0.1, "clip_end": 10,
      "intrinsics_px": {"fx": 500, "fy": 400, "cx": 320, "cy": 240},
      "view_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  auto s = load_scene(dir.write("s.json", R"({"meshes": [{"file": "tri.obj"}], "camera": {"camera_json": "cams/cam.json", "size": [320, 480]}})"));
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_TRUE(s->camera.has_value());
  EXPECT_EQ(s->camera->width, 320);
  EXPECT_DOUBLE_EQ(s->camera->fx, 250);
  EXPECT_DOUBLE_EQ(s->camera->fy, 400);
  EXPECT_DOUBLE_EQ(s->camera->cx, 160);
}

TEST(SceneJson, AMeshFileIsASceneOfOne) {
  ScratchDir dir;
  auto s = load_scene(dir.write("tri.obj", kTri));
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->meshes.size(), 1u);
  EXPECT_EQ(s->meshes[0].name, "tri");
  expect_matrix(s->meshes[0].model, inkwell::scene::identity(), 0);
  EXPECT_FALSE(s->camera.has_value());
  ASSERT_EQ(s->materials.size(), 1u);
  EXPECT_EQ(s->materials[0].name, "red");
}

TEST(SceneJsonErrors, UnknownKeysAreNamedWithASuggestion) {
  ScratchDir dir;
  dir.write("tri.obj", kTri);
  const std::string file = dir.file("scene.json");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}, {"fiel": "tri.obj"}]})"),
            file + ": meshes[1]: unknown key \"fiel\" (did you mean \"file\"?)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "lihgts": []})"),
            file + ": unknown key \"lihgts\" (did you mean \"lights\"?)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": {"rotate": [0, 0, 1]}}]})"),
            file + ": meshes[0].transform: unknown key \"rotate\" (did you mean \"rotate_deg\"?)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 40}})"),
            file + ": camera: unknown key \"fov\" (did you mean \"fov_y_deg\"?)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "lights": [{"type": "spot", "position": [0, 0, 0]}]})"),
            file + ": lights[0].type: \"spot\" is not a light type (expected one of: sun, point)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "material": "rde"}], "materials": [{"name": "red"}]})"),
            file + ": meshes[0].material: \"rde\" is not in materials[] (did you mean \"red\"?)");
}

TEST(SceneJsonErrors, MissingMeshFileNamesThePath) {
  ScratchDir dir;
  const std::string m = error_of(dir, R"({"meshes": [{"file": "meshes/gone.obj"}]})");
  EXPECT_EQ(m, dir.file("scene.json") + ": meshes[0].file: " + dir.file("meshes/gone.obj") + ": file not found");
}

TEST(SceneJsonErrors, BadTransformsAndValues) {
  ScratchDir dir;
  dir.write("tri.obj", kTri);
  const std::string file = dir.file("scene.json");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]}]})"),
            file + ": meshes[0].transform: expected 16 numbers (got 12)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]}]})"),
            file + ": meshes[0].transform: last row must be 0 0 0 1 (an affine transform)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": {"scale": 0}}]})"),
            file + ": meshes[0].transform.scale: 0: must be non-zero and within [-1e+15, 1e+15]");
  // Transforms are bounded at load (a vertex out there has no float precision left, and the
  // pass would drop its triangles without naming the key).
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": {"scale": [1, -1e16, 1]}}]})"),
            file + ": meshes[0].transform.scale: -1e+16: must be non-zero and within [-1e+15, 1e+15]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": {"translate": [0, 2e15, 0]}}]})"),
            file + ": meshes[0].transform.translate[1]: 2e+15 is outside [-1e+15, 1e+15]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": {"rotate_deg": [0, 0, 1e7]}}]})"),
            file + ": meshes[0].transform.rotate_deg[2]: 1e+07 is outside [-1e+06, 1e+06]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "transform": [1, 0, 0, 0, 0, 1, 0, 1e300, 0, 0, 1, 0, 0, 0, 0, 1]}]})"),
            file + ": meshes[0].transform: row 1, column 3: 1e+300 is outside [-1e+15, 1e+15]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "object_id": 0}]})"),
            file + ": meshes[0].object_id: 0 must be >= 1 (0 is the G-buffer's background)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "object_id": 1.5}]})"),
            file + ": meshes[0].object_id: expected an integer, got 1.5");
  EXPECT_EQ(error_of(dir, R"({"meshes": []})"), file + ": meshes: expected a non-empty array");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "camera": {"camera_json": "c.json", "eye": [0, 0, 1]}})"),
            file + ": camera: key \"eye\" does not go with \"camera_json\" (one or the other)");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov_y_deg": 0}})"),
            file + ": camera.fov_y_deg: 0 is outside (0, 180) degrees");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "materials": [{"name": "a", "id": 2}, {"name": "b", "id": 2}]})"),
            file + ": materials[1].id: 2 is also materials[0]'s id");
  // Numbers that reach pixels are range-checked at load: 1e39 is a float Inf in Combined, -1 was
  // clamped without a word.
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "materials": [{"name": "a", "base_color": [-1, 2, 1e39]}]})"),
            file + ": materials[0].base_color[0]: -1 is outside [0, 1]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "materials": [{"name": "a", "base_color": [0, 0.5, 1e39]}]})"),
            file + ": materials[0].base_color[2]: 1e+39 is outside [0, 1]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "lights": [{"type": "sun", "direction": [0, 0, 1], "color": [1, 1, 3]}]})"),
            file + ": lights[0].color[2]: 3 is outside [0, 1]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj"}], "lights": [{"type": "sun", "direction": [0, 0, 1], "energy": 1e40}]})"),
            file + ": lights[0].energy: 1e+40 is outside [0, 1e+09]");
  EXPECT_EQ(error_of(dir, R"({"meshes": [{"file": "tri.obj", "object_id": 2, "object_id": 3}]})"),
            file + ": key \"object_id\" is given twice in \"meshes\" (the last would win silently)");
  EXPECT_EQ(error_of(dir, "."), file + ": not valid JSON: [json.exception.parse_error.101] parse error at line 1, "
                                       "column 1: syntax error while parsing value - invalid literal; last read: '.'");
  EXPECT_TRUE(contains(error_of(dir, R"({"nothing": 1})"), "neither an inkwell scene"));
  EXPECT_TRUE(contains(error_of(dir, R"({"meshes": [)"), "scene.json: not valid JSON"));
}

}  // namespace
