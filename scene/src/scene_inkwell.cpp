// inkwell's own scene JSON (samples/scenes/README.md is the reference for its keys).
// Every key is checked: a typo is an error naming the file and key path, with a
// suggestion, never a silently ignored setting (STYLE.md §3).
#include "detail.h"
#include "json_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace inkwell::scene::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
    }
  }
  return r;
}

// Rotation about axis 0/1/2 by `deg` (right-handed, column vectors).
Mat4 rotation(int axis, double deg) {
  const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  Mat4 m = identity();
  m[a][a] = c, m[a][b] = -s, m[b][a] = s, m[b][b] = c;
  return m;
}

// The largest |value| a transform may hold (matrix entries, translate, scale), scene units.
// Beyond it a float vertex has no precision left and the passes would drop the triangles
// (view coordinates above 1e18) or draw them nowhere: the key is named instead.
constexpr double kMaxTransformValue = 1e15;
// The largest |rotate_deg|: beyond it cos and sin of the angle in radians keep few digits.
constexpr double kMaxRotationDeg = 1e6;

// 16 numbers (or 4 rows of 4), or {translate, rotate_deg, scale}: model = T * Rz * Ry * Rx * S
// (rotate_deg is Blender's default XYZ Euler: about X first).
Expected<Mat4> read_transform(const json* t, const Where& w) {
  if (t->is_array()) {
    auto m = get_mat4(t, w);
    if (!m) return m.status();
    const auto& r = (*m)[3];
    if (r[0] != 0 || r[1] != 0 || r[2] != 0 || r[3] != 1) return w.error("last row must be 0 0 0 1 (an affine transform)");
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (std::abs((*m)[i][j]) > kMaxTransformValue) {
          return w.error("row " + std::to_string(i) + ", column " + std::to_string(j) + ": " + number_text((*m)[i][j]) +
                         " is outside [" + number_text(-kMaxTransformValue) + ", " + number_text(kMaxTransformValue) + "]");
        }
      }
    }
    return *m;
  }
  if (!t->is_object()) return w.error("expected 16 numbers (row-major) or {\"translate\", \"rotate_deg\", \"scale\"}");
  INKWELL_TRY(check_keys(*t, {"translate", "rotate_deg", "scale"}, w));
  Mat4 T = identity(), S = identity(), R = identity();
  if (const json* v = member(*t, "translate")) {
    auto x = get_numbers_in(v, w.key("translate"), 3, 0, -kMaxTransformValue, kMaxTransformValue);
    if (!x) return x.status();
    for (int k = 0; k < 3; ++k) T[k][3] = (*x)[k];
  }
  if (const json* v = member(*t, "rotate_deg")) {
    auto x = get_numbers_in(v, w.key("rotate_deg"), 3, 0, -kMaxRotationDeg, kMaxRotationDeg);
    if (!x) return x.status();
    R = mul(rotation(2, (*x)[2]), mul(rotation(1, (*x)[1]), rotation(0, (*x)[0])));
  }
  if (const json* v = member(*t, "scale")) {
    std::vector<double> s;
    if (v->is_number()) {
      s.assign(3, v->get<double>());
    } else {
      auto x = get_numbers(v, w.key("scale"), 3);
      if (!x) return Status(x.status());
      s = *x;
    }
    for (int k = 0; k < 3; ++k) {
      if (!(std::abs(s[k]) > 0) || !(std::abs(s[k]) <= kMaxTransformValue))
        return w.key("scale").error(number_text(s[k]) + ": must be non-zero and within [" +
                                    number_text(-kMaxTransformValue) + ", " + number_text(kMaxTransformValue) + "]");
      S[k][k] = s[k];
    }
  }
  return mul(T, mul(R, S));
}

Status read_materials(const json* list, const Where& w, std::vector<Material>& out) {
  if (!list) return {};
  if (!list->is_array()) return w.error("expected an array");
  for (size_t i = 0; i < list->size(); ++i) {
    const json& m = (*list)[i];
    const Where wm = w.at(i);
    INKWELL_TRY(check_keys(m, {"name", "id", "base_color"}, wm));
    Material mat;
    auto name = get_string(member(m, "name"), wm.key("name"));
    if (!name) return name.status();
    mat.name = *name;
    mat.id = static_cast<int>(i + 1);
    if (const json* id = member(m, "id")) {
      auto v = get_int(id, wm.key("id"));
      if (!v) return v.status();
      if (*v < 1) return wm.key("id").error(std::to_string(*v) + " must be >= 1 (0 is the G-buffer's background)");
      mat.id = *v;
    }
    if (const json* c = member(m, "base_color")) {
      auto rgba = get_numbers_in(c, wm.key("base_color"), 3, 4, 0, 1);
      if (!rgba) return rgba.status();
      for (size_t k = 0; k < rgba->size(); ++k) mat.base_color[k] = static_cast<float>((*rgba)[k]);
    }
    for (size_t k = 0; k < out.size(); ++k) {
      if (out[k].name == mat.name) return wm.key("name").error("\"" + mat.name + "\" is also materials[" + std::to_string(k) + "]");
      if (out[k].id == mat.id) return wm.key("id").error(std::to_string(mat.id) + " is also materials[" + std::to_string(k) + "]'s id");
    }
    out.push_back(mat);
  }
  return {};
}

Status read_lights(const json* list, const Where& w, std::vector<Light>& out) {
  if (!list) return {};
  if (!list->is_array()) return w.error("expected an array");
  for (size_t i = 0; i < list->size(); ++i) {
    const json& l = (*list)[i];
    const Where wl = w.at(i);
    INKWELL_TRY(check_keys(l, {"type", "direction", "position", "color", "energy"}, wl));
    auto type = get_string(member(l, "type"), wl.key("type"));
    if (!type) return type.status();
    std::string t = *type;
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    Light light;
    if (t != "sun" && t != "point") return wl.key("type").error("\"" + *type + "\" is not a light type" + suggestion(t, {"sun", "point"}));
    light.type = t == "sun" ? Light::Type::Sun : Light::Type::Point;
    const char* place = t == "sun" ? "direction" : "position";
    auto p = get_numbers(member(l, place), wl.key(place), 3);
    if (!p) return p.status();
    if (t == "sun") {
      const double len = std::sqrt((*p)[0] * (*p)[0] + (*p)[1] * (*p)[1] + (*p)[2] * (*p)[2]);
      if (!(len > 0)) return wl.key("direction").error("must not be zero");
      for (int k = 0; k < 3; ++k) light.direction[k] = (*p)[k] / len;
    } else {
      for (int k = 0; k < 3; ++k) light.position[k] = (*p)[k];
    }
    if (const json* c = member(l, "color")) {
      auto v = get_numbers_in(c, wl.key("color"), 3, 0, 0, 1);
      if (!v) return v.status();
      for (int k = 0; k < 3; ++k) light.color[k] = static_cast<float>((*v)[k]);
    }
    if (const json* e = member(l, "energy")) {
      auto v = get_number_in(e, wl.key("energy"), 0, kMaxLightEnergy);
      if (!v) return v.status();
      light.energy = static_cast<float>(*v);
    }
    out.push_back(light);
  }
  return {};
}

Expected<gbuffer::Camera> read_camera(const std::string& path, const json& c, const Where& w) {
  INKWELL_TRY(check_keys(c, {"camera_json", "size", "eye", "target", "up", "fov_y_deg", "near", "far"}, w));
  std::vector<double> size = {960, 540};
  if (const json* s = member(c, "size")) {
    auto v = get_numbers(s, w.key("size"), 2);
    if (!v) return v.status();
    size = *v;
    if (size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]) || size[0] < 1 || size[1] < 1 ||
        size[0] > 16384 || size[1] > 16384) {
      return w.key("size").error("expected two integers in [1, 16384] (width, height in pixels)");
    }
  }
  if (const json* file = member(c, "camera_json")) {
    for (const char* k : {"eye", "target", "up", "fov_y_deg", "near", "far"}) {
      if (member(c, k)) return w.error(std::string("key \"") + k + "\" does not go with \"camera_json\" (one or the other)");
    }
    auto name = get_string(file, w.key("camera_json"));
    if (!name) return name.status();
    auto cam = gbuffer::load_camera_json(resolve_path(path, *name), gbuffer::CameraUse::Render);
    if (!cam) return cam.status().with_context(w.key("camera_json").str());
    if (!member(c, "size")) return cam;
    return gbuffer::resized(*cam, int(size[0]), int(size[1]));
  }
  std::array<double, 3> eye{}, target{}, up{0, 1, 0};
  auto read3 = [&](const char* key, std::array<double, 3>& out, bool required) -> Status {
    const json* v = member(c, key);
    if (!v && !required) return {};
    auto x = get_numbers(v, w.key(key), 3);
    if (!x) return x.status();
    for (int k = 0; k < 3; ++k) out[k] = (*x)[k];
    return {};
  };
  INKWELL_TRY(read3("eye", eye, true));
  INKWELL_TRY(read3("target", target, true));
  INKWELL_TRY(read3("up", up, false));
  double fov = 40, near_clip = 0.1, far_clip = 1000;
  auto read1 = [&](const char* key, double& out) -> Status {
    const json* v = member(c, key);
    if (!v) return {};
    auto x = get_number(v, w.key(key));
    if (!x) return x.status();
    out = *x;
    return {};
  };
  INKWELL_TRY(read1("fov_y_deg", fov));
  INKWELL_TRY(read1("near", near_clip));
  INKWELL_TRY(read1("far", far_clip));
  if (!(fov > 0 && fov < 180)) {
    std::ostringstream v;
    v << fov;
    return w.key("fov_y_deg").error(v.str() + " is outside (0, 180) degrees");
  }
  auto cam = gbuffer::look_at_camera(eye, target, up, fov, int(size[0]), int(size[1]), near_clip, far_clip);
  if (!cam) return cam.status().with_context(w.str());
  cam->source = "look-at in " + path;
  return cam;
}

// Every file the instances name, each read once (by resolved path), then the limits checked
// against what the instances would draw: before any instance copies its mesh.
Status read_instance_meshes(const std::string& path, const json& meshes, const Where& w, const SceneLimits& limits,
                            std::map<std::string, TriangleMesh>& loaded, std::vector<std::string>& notes) {
  if (meshes.size() > limits.max_instances) {
    return w.error(std::to_string(meshes.size()) + " instances; at most " + std::to_string(limits.max_instances) +
                   " are drawn (scene::SceneLimits)");
  }
  size_t drawn = 0;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const Where wm = w.at(i);
    INKWELL_TRY(check_keys(meshes[i], {"file", "name", "transform", "object_id", "material"}, wm));
    auto file = get_string(member(meshes[i], "file"), wm.key("file"));
    if (!file) return file.status();
    const std::string resolved = resolve_path(path, *file);
    auto it = loaded.find(resolved);
    if (it == loaded.end()) {
      auto mesh = load_mesh(resolved);
      if (!mesh) return mesh.status().with_context(wm.key("file").str());
      notes.insert(notes.end(), mesh->notes.begin(), mesh->notes.end());
      it = loaded.emplace(resolved, std::move(*mesh)).first;
    }
    drawn += it->second.triangle_count();
  }
  if (drawn > limits.max_triangles) {
    return w.error(std::to_string(meshes.size()) + " instances draw " + std::to_string(drawn) +
                   " triangles; at most " + std::to_string(limits.max_triangles) + " are drawn (scene::SceneLimits)");
  }
  return {};
}

}  // namespace

Expected<Scene> load_inkwell_scene(const std::string& path, const json& j, const SceneLimits& limits) {
  const Where w{path, "", true};
  INKWELL_TRY(check_keys(j, {"description", "meshes", "materials", "lights", "camera"}, w));
  if (const json* d = member(j, "description"); d && !d->is_string()) return w.key("description").error("expected a string");
  Scene scene;
  INKWELL_TRY(read_materials(member(j, "materials"), w.key("materials"), scene.materials));

  const json* meshes = member(j, "meshes");
  if (!meshes || !meshes->is_array() || meshes->empty()) return w.key("meshes").error("expected a non-empty array");
  std::map<std::string, TriangleMesh> loaded;  // a file placed twice is read once
  INKWELL_TRY(read_instance_meshes(path, *meshes, w.key("meshes"), limits, loaded, scene.notes));
  std::vector<std::pair<int, std::string>> object_names;
  for (size_t i = 0; i < meshes->size(); ++i) {
    const json& m = (*meshes)[i];
    const Where wm = w.key("meshes").at(i);
    const std::string* file = member(m, "file")->get_ptr<const std::string*>();  // checked above
    const std::string resolved = resolve_path(path, *file);
    const TriangleMesh& source = loaded.at(resolved);
    MeshInstance inst;
    inst.mesh = source;
    inst.mesh.notes.clear();
    inst.mesh.object_names.clear();  // the scene's tables name the ids (Scene::object_names)
    inst.name = file_stem(resolved);
    if (const json* n = member(m, "name")) {
      auto v = get_string(n, wm.key("name"));
      if (!v) return v.status();
      inst.name = *v;
    }
    if (const json* t = member(m, "transform")) {
      auto model = read_transform(t, wm.key("transform"));
      if (!model) return model.status();
      inst.model = *model;
    }
    int object_id = static_cast<int>(i + 1);
    if (const json* o = member(m, "object_id")) {
      auto v = get_int(o, wm.key("object_id"));
      if (!v) return v.status();
      if (*v < 1) return wm.key("object_id").error(std::to_string(*v) + " must be >= 1 (0 is the G-buffer's background)");
      object_id = *v;
    }
    std::fill(inst.mesh.object_id.begin(), inst.mesh.object_id.end(), object_id);
    object_names.emplace_back(object_id, inst.name);

    // Material ids: "material" overrides the file's; else each usemtl name is looked up in
    // materials[], and a name not listed there gets the next free id (noted).
    auto find = [&](const std::string& name) {
      return std::find_if(scene.materials.begin(), scene.materials.end(), [&](const Material& x) { return x.name == name; });
    };
    std::vector<int> remap(inst.mesh.material_names.size());
    if (const json* mat = member(m, "material")) {
      auto name = get_string(mat, wm.key("material"));
      if (!name) return name.status();
      auto found = find(*name);
      if (found == scene.materials.end()) {
        std::vector<std::string> names;
        for (const Material& x : scene.materials) names.push_back(x.name);
        return wm.key("material").error("\"" + *name + "\" is not in materials[]" +
                                        (names.empty() ? std::string(" (there are none)") : suggestion(*name, names)));
      }
      std::fill(remap.begin(), remap.end(), found->id);
    } else {
      for (size_t k = 0; k < remap.size(); ++k) {
        auto found = find(inst.mesh.material_names[k]);
        if (found == scene.materials.end()) {
          int next = 1;
          for (const Material& x : scene.materials) next = std::max(next, x.id + 1);
          scene.materials.push_back({inst.mesh.material_names[k], next, Material{}.base_color});
          scene.notes.push_back(wm.str() + ": material \"" + inst.mesh.material_names[k] + "\" of " + *file +
                                " is not in materials[]: given id " + std::to_string(next));
          found = scene.materials.end() - 1;
        }
        remap[k] = found->id;
      }
    }
    for (auto& id : inst.mesh.material_id) id = remap[size_t(id - 1)];
    inst.mesh.material_names.clear();
    scene.meshes.push_back(std::move(inst));
  }

  std::vector<std::pair<int, std::string>> material_names;
  for (const Material& x : scene.materials) material_names.emplace_back(x.id, x.name);
  scene.object_names = name_table(object_names);
  scene.material_names = name_table(material_names);
  INKWELL_TRY(read_lights(member(j, "lights"), w.key("lights"), scene.lights));
  if (const json* c = member(j, "camera")) {
    auto cam = read_camera(path, *c, w.key("camera"));
    if (!cam) return cam.status();
    scene.camera = *cam;
  }
  return scene;
}

}  // namespace inkwell::scene::detail
