// Blender exports (scene.json + scene.obj + camera.json), on a small export written here
// by hand: the split per obj_group, pass_index remapping, world-space geometry, errors.
#include <inkwell/scene/scene.h>

#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/text.h>

namespace {

using inkwell::scene::load_scene;
using inkwell::test::contains;
using inkwell::test::ScratchDir;

const char* kObj =
    "# two objects, three materials\n"
    "o ground\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nusemtl floor\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n"
    "o block\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 0 0 2\nvn 0 0 1\nvn 0 -1 0\n"
    "usemtl steel\nf 5//2 6//2 7//2\nusemtl paint\nf 5//3 6//3 8//3\n";

const char* kCamera = R"({"resolution": [320, 240], "clip_start": 0.1, "clip_end": 100,
    "intrinsics_px": {"fx": 300, "fy": 300, "cx": 160, "cy": 120},
    "view_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,-10],[0,0,0,1]]})";

std::string export_json(const std::string& objects) {
  return R"({"scene": "hand", "files": {"geometry": "scene.obj", "materials": "scene.mtl", "camera": "camera.json"},
    "objects": )" + objects + R"(,
    "materials": [{"name": "steel", "pass_index": 1, "base_color": [0.5, 0.5, 0.5, 1]},
                  {"name": "paint", "pass_index": 2, "base_color": [1, 0, 0, 1]},
                  {"name": "floor", "pass_index": 3, "base_color": [0.2, 0.2, 0.2, 1]}],
    "lights": [{"type": "SUN", "direction_world": [0, 0, -1], "energy": 3, "color": [1, 1, 1]}, {"type": "AREA"}],
    "world": {"note": "descriptive keys like this one are not read"}})";
}

const char* kObjects = R"([
    {"name": "ground", "obj_group": "ground", "pass_index": 1, "materials": [{"name": "floor", "pass_index": 3}],
     "matrix_world": [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]], "triangles": 2},
    {"name": "block", "obj_group": "block", "pass_index": 5,
     "materials": [{"name": "steel", "pass_index": 1}, {"name": "paint", "pass_index": 2}]}])";

struct Export {
  ScratchDir dir;
  Export() {
    dir.write("scene.obj", kObj);
    dir.write("camera.json", kCamera);
  }
};

TEST(BlenderScene, SplitsPerObjectAndRemapsIdsToPassIndex) {
  Export e;
  auto s = load_scene(e.dir.write("scene.json", export_json(kObjects)));
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->meshes.size(), 2u);
  const auto& ground = s->meshes[0];
  const auto& block = s->meshes[1];
  EXPECT_EQ(ground.name, "ground");
  EXPECT_EQ(ground.mesh.object_id, (std::vector<std::int32_t>{1, 1}));
  EXPECT_EQ(ground.mesh.material_id, (std::vector<std::int32_t>{3, 3}));
  EXPECT_EQ(block.mesh.object_id, (std::vector<std::int32_t>{5, 5}));
  EXPECT_EQ(block.mesh.material_id, (std::vector<std::int32_t>{1, 2}));
  // World space as written: matrix_world (a scale of 2 here) is not applied, anywhere.
  inkwell::scene::Mat4 id = inkwell::scene::identity();
  EXPECT_EQ(ground.model, id);
  EXPECT_EQ(ground.mesh.positions, (std::vector<float>{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}));
  // The block keeps only its own 4 vertices, renumbered in file order.
  EXPECT_EQ(block.mesh.positions, (std::vector<float>{0, 0, 1, 1, 0, 1, 0, 1, 1, 0, 0, 2}));
  EXPECT_EQ(block.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3}));
  EXPECT_EQ(block.mesh.corner_normals, (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, -1, 0, 0, -1, 0, 0, -1, 0}));
  // Name tables indexed by the G-buffer ids.
  EXPECT_EQ(s->object_names, (std::vector<std::string>{"ground", "", "", "", "block"}));
  EXPECT_EQ(s->material_names, (std::vector<std::string>{"steel", "paint", "floor"}));
  EXPECT_TRUE(block.mesh.object_names.empty());
  ASSERT_EQ(s->materials.size(), 3u);
  EXPECT_EQ(s->materials[1].name, "paint");
  EXPECT_EQ(s->materials[1].id, 2);
  EXPECT_EQ(s->materials[1].base_color, (std::array<float, 4>{1, 0, 0, 1}));
  ASSERT_EQ(s->lights.size(), 1u);  // AREA is skipped, with a note
  EXPECT_EQ(s->lights[0].energy, 3);
  bool skipped = false;
  for (const auto& n : s->notes) skipped = skipped || contains(n, "lights[1]: light type AREA skipped");
  EXPECT_TRUE(skipped);
  ASSERT_TRUE(s->camera.has_value());
  EXPECT_EQ(s->camera->width, 320);
  EXPECT_EQ(s->camera->view[2][3], -10);
}

TEST(BlenderScene, ErrorsNameTheObject) {
  Export e;
  const std::string file = e.dir.file("scene.json");
  auto err = [&](const std::string& objects) {
    auto s = load_scene(e.dir.write("scene.json", export_json(objects)));
    return s.ok() ? std::string("(loaded)") : s.status().message();
  };
  EXPECT_EQ(err(R"([{"name": "ground", "pass_index": 1, "materials": [{"name": "floor", "pass_index": 3}]}])"),
            file + ": objects: no object has obj_group \"block\", but scene.obj has 2 triangles in that group");
  EXPECT_EQ(err(R"([{"name": "ground", "pass_index": 1}, {"name": "b", "obj_group": "blok", "pass_index": 2}])"),
            file + ": objects[1].obj_group: \"blok\" is not an `o` group of scene.obj (did you mean \"block\"?)");
  EXPECT_TRUE(contains(err(R"([{"name": "ground", "pass_index": 0}])"), file + ": objects[0].pass_index: 0 is 0 or less"));
  std::string obj = kObj;
  obj.replace(obj.find("usemtl paint"), 12, "usemtl lacquer");
  e.dir.write("scene.obj", obj);
  EXPECT_EQ(err(kObjects), file + ": objects[1]: material \"lacquer\" (usemtl in scene.obj) has no pass_index in "
                                  "objects[1].materials or materials[]");
  e.dir.write("scene.obj", "o ground\nv 0 0 0\nv 1 0 0\n");  // vertices, no faces
  EXPECT_TRUE(contains(err(kObjects), file + ": files.geometry: " + e.dir.file("scene.obj") + ": no triangles"));
}

}  // namespace
