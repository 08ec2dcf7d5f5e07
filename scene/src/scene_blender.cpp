// A Blender export (../shared/data/scenes/*/scene.json, written by export_scene_obj.py):
// files{geometry, camera}, objects[]{name, obj_group, pass_index, materials[]},
// materials[]{name, pass_index, base_color}, lights[].
//
// Only the keys used here are read: the exporter writes many descriptive ones (bbox,
// shading, world, ...) and adds more over time; rejecting them would break on every
// export. The geometry is in world space already, so matrix_world is NOT applied (doing
// so would move every object a second time); each `o` group becomes one instance.
#include "detail.h"
#include "json_util.h"

#include <map>

namespace inkwell::scene::detail {
namespace {

struct BlenderObject {
  std::string name, group;
  int pass_index = 0;
  std::map<std::string, int> materials;  // name -> pass_index
  const json* triangles = nullptr;       // the exporter's count, checked against the OBJ
};

Expected<int> pass_index(const json& j, const Where& w) {
  auto v = get_int(member(j, "pass_index"), w.key("pass_index"));
  if (!v) return v.status();
  if (*v < 1) {
    return w.key("pass_index").error(std::to_string(*v) + " is 0 or less: the G-buffer keeps 0 for background "
                                     "(set a pass index >= 1 in Blender)");
  }
  return *v;
}

Status read_materials(const json* list, const Where& w, std::map<std::string, int>& ids, Scene* scene) {
  if (!list) return {};
  if (!list->is_array()) return w.error("expected an array");
  for (size_t i = 0; i < list->size(); ++i) {
    const json& m = (*list)[i];
    auto name = get_string(member(m, "name"), w.at(i).key("name"));
    if (!name) return name.status();
    auto id = pass_index(m, w.at(i));
    if (!id) return id.status();
    ids[*name] = *id;
    if (!scene) continue;
    Material mat;
    mat.name = *name;
    mat.id = *id;
    if (const json* c = member(m, "base_color")) {
      auto rgba = get_numbers_in(c, w.at(i).key("base_color"), 4, 3, 0, 1);
      if (!rgba) return rgba.status();
      for (size_t k = 0; k < rgba->size(); ++k) mat.base_color[k] = static_cast<float>((*rgba)[k]);
    }
    scene->materials.push_back(mat);
  }
  return {};
}

Status read_lights(const json* list, const Where& w, Scene& scene) {
  if (!list) return {};
  if (!list->is_array()) return w.error("expected an array");
  for (size_t i = 0; i < list->size(); ++i) {
    const json& l = (*list)[i];
    const Where wl = w.at(i);
    auto type = get_string(member(l, "type"), wl.key("type"));
    if (!type) return type.status();
    Light light;
    if (*type == "SUN") {
      light.type = Light::Type::Sun;
    } else if (*type == "POINT") {
      light.type = Light::Type::Point;
    } else {
      scene.notes.push_back(wl.str() + ": light type " + *type + " skipped (inkwell has SUN and POINT)");
      continue;
    }
    auto read3 = [&](const char* key, auto& out) -> Status {
      const json* v = member(l, key);
      if (!v) return {};
      // Colours within [0, 1]; directions and positions reach pixels through a float: within
      // its range.
      const bool colour = std::string(key) == "color";
      auto x = get_numbers_in(v, wl.key(key), 3, 0, colour ? 0 : -3e38, colour ? 1 : 3e38);
      if (!x) return x.status();
      for (int k = 0; k < 3; ++k) out[k] = static_cast<std::decay_t<decltype(out[k])>>((*x)[k]);
      return {};
    };
    INKWELL_TRY(read3("direction_world", light.direction));
    INKWELL_TRY(read3("position_world", light.position));
    INKWELL_TRY(read3("color", light.color));
    if (const json* e = member(l, "energy")) {
      auto v = get_number_in(e, wl.key("energy"), 0, kMaxLightEnergy);
      if (!v) return v.status();
      light.energy = static_cast<float>(*v);
    }
    scene.lights.push_back(light);
  }
  return {};
}

Status read_objects(const json* objects, const Where& w, std::vector<BlenderObject>& out) {
  if (!objects || !objects->is_array() || objects->empty()) return w.error("expected a non-empty array");
  for (size_t i = 0; i < objects->size(); ++i) {
    const json& o = (*objects)[i];
    const Where wo = w.at(i);
    BlenderObject b;
    auto name = get_string(member(o, "name"), wo.key("name"));
    if (!name) return name.status();
    b.name = *name;
    auto group = member(o, "obj_group") ? get_string(member(o, "obj_group"), wo.key("obj_group")) : name;
    if (!group) return group.status();
    b.group = *group;
    auto id = pass_index(o, wo);
    if (!id) return id.status();
    b.pass_index = *id;
    INKWELL_TRY(read_materials(member(o, "materials"), wo.key("materials"), b.materials, nullptr));
    b.triangles = member(o, "triangles");
    out.push_back(std::move(b));
  }
  return {};
}

// The OBJ's triangles per `o` group, and which object claims each group.
struct Groups {
  explicit Groups(const TriangleMesh& mesh)
      : names(mesh.object_names), triangles(names.size()), claimed(names.size(), -1) {
    for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) triangles[size_t(mesh.object_id[t] - 1)].push_back(t);
  }
  const std::vector<std::string>& names;
  std::vector<std::vector<std::uint32_t>> triangles;
  std::vector<int> claimed;  // objects[] index, -1 = none
};

// What the objects become: the mesh, its materials' pass indices, and the names so far.
struct Instancing {
  const TriangleMesh& mesh;
  const std::string& geometry;  // the OBJ's name in messages
  const std::map<std::string, int>& global_materials;
  Groups groups;
  std::vector<std::pair<int, std::string>> object_names, material_names;  // (id, name)
  std::vector<std::uint32_t> scratch;  // subset()'s vertex table, shared by every object
};

// usemtl index -> pass_index (0 = none): the object's own list, then materials[]; a group without
// usemtl ("default") takes the object's single material.
std::vector<int> material_remap(const Instancing& in, const BlenderObject& b) {
  std::vector<int> remap(in.mesh.material_names.size(), 0);
  for (size_t m = 0; m < remap.size(); ++m) {
    const std::string& name = in.mesh.material_names[m];
    if (auto it = b.materials.find(name); it != b.materials.end()) {
      remap[m] = it->second;
    } else if (auto g = in.global_materials.find(name); g != in.global_materials.end()) {
      remap[m] = g->second;
    } else if (name == "default" && b.materials.size() == 1) {
      remap[m] = b.materials.begin()->second;
    }
  }
  return remap;
}

// objects[i]: the triangles of its group, with its pass index and its materials' pass indices.
Status add_instance(Instancing& in, const BlenderObject& b, size_t i, const Where& wo, Scene& scene) {
  const std::vector<std::string>& groups = in.groups.names;
  size_t g = 0;
  while (g < groups.size() && groups[g] != b.group) ++g;
  if (g == groups.size()) {
    return wo.key("obj_group").error("\"" + b.group + "\" is not an `o` group of " + in.geometry + suggestion(b.group, groups));
  }
  if (in.groups.claimed[g] >= 0) return wo.key("obj_group").error("\"" + b.group + "\" is claimed by objects[" + std::to_string(in.groups.claimed[g]) + "] too");
  in.groups.claimed[g] = static_cast<int>(i);
  in.object_names.emplace_back(b.pass_index, b.name);
  for (const auto& [name, id] : b.materials) in.material_names.emplace_back(id, name);

  const std::vector<int> remap = material_remap(in, b);
  MeshInstance inst;
  inst.name = b.name;
  inst.mesh = subset(in.mesh, in.groups.triangles[g], in.scratch);
  for (size_t t = 0; t < inst.mesh.triangle_count(); ++t) {
    const int src = inst.mesh.material_id[t];
    if (remap[size_t(src - 1)] == 0) {
      return wo.error("material \"" + in.mesh.material_names[size_t(src - 1)] + "\" (usemtl in " + in.geometry +
                      ") has no pass_index in objects[" + std::to_string(i) + "].materials or materials[]");
    }
    inst.mesh.material_id[t] = remap[size_t(src - 1)];
    inst.mesh.object_id[t] = b.pass_index;
  }
  if (b.triangles && b.triangles->is_number_integer() && b.triangles->get<long>() != long(inst.mesh.triangle_count())) {
    scene.notes.push_back(wo.str() + ": lists " + b.triangles->dump() + " triangles, " + in.geometry + " has " +
                          std::to_string(inst.mesh.triangle_count()));
  }
  scene.meshes.push_back(std::move(inst));
  return {};
}

// One instance per object, every non-empty group claimed, then the scene's id -> name tables
// and a material for each pass index the objects name that materials[] does not.
Status add_instances(Instancing& in, const std::vector<BlenderObject>& objs, const Where& w, Scene& scene) {
  for (const auto& [name, id] : in.global_materials) in.material_names.emplace_back(id, name);
  for (size_t i = 0; i < objs.size(); ++i) INKWELL_TRY(add_instance(in, objs[i], i, w.key("objects").at(i), scene));
  const Groups& groups = in.groups;
  for (size_t g = 0; g < groups.names.size(); ++g) {
    if (groups.claimed[g] < 0 && !groups.triangles[g].empty()) {
      return w.key("objects").error("no object has obj_group \"" + groups.names[g] + "\", but " + in.geometry + " has " +
                                    std::to_string(groups.triangles[g].size()) + " triangles in that group");
    }
  }
  scene.object_names = name_table(in.object_names);
  scene.material_names = name_table(in.material_names);
  for (const auto& [id, name] : in.material_names) {
    bool known = false;
    for (const Material& m : scene.materials) known = known || m.name == name;
    if (!known) scene.materials.push_back({name, id, Material{}.base_color});
  }
  return {};
}

Status read_camera(const json* files, const std::string& path, const Where& w, Scene& scene) {
  const json* cam = files ? member(*files, "camera") : nullptr;
  if (!cam) return {};
  auto file = get_string(cam, w.key("files.camera"));
  if (!file) return file.status();
  auto camera = gbuffer::load_camera_json(resolve_path(path, *file), gbuffer::CameraUse::Render);
  if (!camera) return camera.status().with_context(w.key("files.camera").str());
  scene.camera = *camera;
  return {};
}

}  // namespace

Expected<Scene> load_blender_scene(const std::string& path, const json& j) {
  const Where w{path, "", false};
  Scene scene;
  const json* files = member(j, "files");
  auto geometry = get_string(files ? member(*files, "geometry") : nullptr, w.key("files.geometry"));
  if (!geometry) return geometry.status();

  // Objects and their materials' pass indices.
  std::map<std::string, int> global_materials;
  INKWELL_TRY(read_materials(member(j, "materials"), w.key("materials"), global_materials, &scene));
  std::vector<BlenderObject> objs;
  INKWELL_TRY(read_objects(member(j, "objects"), w.key("objects"), objs));

  auto mesh = load_mesh(resolve_path(path, *geometry));
  if (!mesh) return mesh.status().with_context(w.key("files.geometry").str());
  scene.notes = mesh->notes;
  scene.notes.push_back(path + ": " + *geometry + " is in world space: objects[].matrix_world not applied");
  Instancing in{*mesh, *geometry, global_materials, Groups(*mesh), {}, {}, {}};
  INKWELL_TRY(add_instances(in, objs, w, scene));

  INKWELL_TRY(read_lights(member(j, "lights"), w.key("lights"), scene));
  INKWELL_TRY(read_camera(files, path, w, scene));
  return scene;
}

}  // namespace inkwell::scene::detail
