// Scene: meshes placed in world space, their materials, lights and a camera, as a
// G-buffer pass (and later the toon and fur passes) draws them.
//
// A scene comes from inkwell's scene JSON (samples/scenes/README.md describes the keys),
// from a Blender export's scene.json (files.geometry + objects[].obj_group/pass_index,
// as in ../shared/data/scenes), or from a single mesh file plus a camera.
// Conventions: world space is right-handed; the camera looks down its -Z with +Y up
// (OpenGL / Blender camera space); matrices are row-major and transform column vectors
// (p_world = model * [x y z 1]^T), as in Blender's camera.json.
#pragma once

#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/mesh.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace inkwell::scene {

// Model matrices use the camera's matrix type and layout (<inkwell/gbuffer/camera.h>).
using gbuffer::Mat4;
using gbuffer::identity;

struct Material {
  std::string name;
  int id = 1;                                   // material id written to the G-buffer, >= 1
  std::array<float, 4> base_color{0.8f, 0.8f, 0.8f, 1.f};  // scene-linear Rec.709 RGBA
};

struct Light {
  enum class Type { Sun, Point } type = Type::Sun;
  std::array<double, 3> direction{0, 0, -1};    // Sun: direction light travels, world space
  std::array<double, 3> position{0, 0, 0};      // Point: world position
  std::array<float, 3> color{1, 1, 1};          // linear RGB
  float energy = 1;                             // Sun: W/m^2, Point: W
};

/// One mesh placed in the world. Its ids are already the G-buffer's (remapped by the loader:
/// a Blender export's pass_index values, inkwell JSON's object_id / materials[].id). The
/// names of those ids are Scene::object_names / material_names; a loaded instance's own
/// mesh.object_names / material_names are empty (one table per scene, not per instance:
/// 16,000 instances would otherwise hold 16,000 copies of a 16,000-name table).
struct MeshInstance {
  std::string name;      // object name (for messages and the trace)
  TriangleMesh mesh;
  Mat4 model = identity();  // object -> world
};

/// The most instances a scene may place.
constexpr size_t kMaxSceneInstances = 1'000'000;
/// The most triangles a scene may draw (each instance counts its mesh's triangles). A render
/// peaks at about 300 bytes per drawn triangle (the instances' meshes, the flattened corners and
/// the driver's copy; 7.9 million triangles peaked at 2.2 GB): 50 million is about 14 GB.
constexpr size_t kMaxSceneTriangles = 50'000'000;

/// How large a scene may be; checked before the instances are built. A host with less memory
/// lowers them; tests lower them to reach the errors cheaply.
struct SceneLimits {
  size_t max_instances = kMaxSceneInstances;
  size_t max_triangles = kMaxSceneTriangles;  // drawn: the sum over instances
};

struct Scene {
  std::vector<MeshInstance> meshes;
  std::vector<std::string> object_names;    // object_names[id - 1]; ids nobody names are ""
  std::vector<std::string> material_names;  // material_names[id - 1]; ids nobody names are ""
  std::vector<Material> materials;   // materials[i].id is what the triangles carry
  std::vector<Light> lights;
  std::optional<gbuffer::Camera> camera;
  std::vector<std::string> notes;    // assumptions and repairs, for the trace
  size_t triangle_count() const;
};

/// A scene JSON (inkwell's or a Blender export's, told apart by their keys) or a mesh file
/// (.obj/.ply/.off/.stl: one instance, identity model, no camera). Relative paths resolve
/// against the JSON's folder. Errors name the file and key
/// ("scene.json: meshes[2].transform: expected 16 numbers").
/// inkwell JSON: every key is checked (a typo is an error with a suggestion). Blender
/// export: only the keys inkwell uses are read (the exporter writes many descriptive ones);
/// its geometry is already in world space, so matrix_world is not applied; the OBJ is split
/// into one instance per objects[].obj_group, and a group no object claims is an error
/// (every triangle the renderer drew must be drawn). `limits` are checked once every file is
/// read and before any instance is built (errors name the file and the counts).
/// Cost: load_mesh once per distinct file, then O(triangles) per instance.
Expected<Scene> load_scene(const std::string& path, const SceneLimits& limits = {});

/// Error (Input) when `s` is over `limits`; `where` starts the message. load_scene and every
/// pass that builds vertices from a scene check it before allocating.
Status check_scene_size(const Scene& s, const std::string& where, const SceneLimits& limits = {});

}  // namespace inkwell::scene
