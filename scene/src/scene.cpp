// Scene helpers shared by every loader, and load_scene's choice of loader.
#include "detail.h"
#include "json_util.h"

#include <algorithm>
#include <limits>

namespace inkwell::scene {

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const MeshInstance& m : meshes) n += m.mesh.triangle_count();
  return n;
}

namespace detail {

TriangleMesh subset(const TriangleMesh& src, const std::vector<std::uint32_t>& triangles,
                    std::vector<std::uint32_t>& scratch) {
  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  if (scratch.size() != src.vertex_count()) scratch.assign(src.vertex_count(), kUnused);
  // Only the vertices these triangles use are visited (and reset below): one scratch table
  // serves every group, so splitting an OBJ into n groups costs O(triangles), not O(n * vertices).
  std::vector<std::uint32_t> used;
  for (std::uint32_t t : triangles) {
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& slot = scratch[src.indices[t * 3 + k]];
      if (slot == kUnused) slot = 0, used.push_back(src.indices[t * 3 + k]);
    }
  }
  std::sort(used.begin(), used.end());
  TriangleMesh out;
  out.positions.reserve(used.size() * 3);
  for (size_t i = 0; i < used.size(); ++i) {
    scratch[used[i]] = static_cast<std::uint32_t>(i);
    out.positions.insert(out.positions.end(), src.positions.begin() + long(used[i]) * 3,
                         src.positions.begin() + long(used[i]) * 3 + 3);
  }
  const bool normals = !src.corner_normals.empty(), uvs = !src.corner_uvs.empty();
  for (std::uint32_t t : triangles) {
    for (int k = 0; k < 3; ++k) out.indices.push_back(scratch[src.indices[t * 3 + k]]);
    if (normals) {
      out.corner_normals.insert(out.corner_normals.end(), src.corner_normals.begin() + long(t) * 9,
                                src.corner_normals.begin() + long(t) * 9 + 9);
    }
    if (uvs) {
      out.corner_uvs.insert(out.corner_uvs.end(), src.corner_uvs.begin() + long(t) * 6,
                            src.corner_uvs.begin() + long(t) * 6 + 6);
    }
    out.object_id.push_back(src.object_id[t]);
    out.material_id.push_back(src.material_id[t]);
  }
  for (std::uint32_t v : used) scratch[v] = kUnused;
  return out;
}

std::vector<std::string> name_table(const std::vector<std::pair<int, std::string>>& ids) {
  std::vector<std::string> names;
  for (const auto& [id, name] : ids) {
    if (id < 1) continue;
    if (names.size() < static_cast<size_t>(id)) names.resize(static_cast<size_t>(id));
    if (names[static_cast<size_t>(id - 1)].empty()) names[static_cast<size_t>(id - 1)] = name;
  }
  return names;
}

}  // namespace detail

namespace {

// A bare mesh file: one instance, identity model, the file's materials with default colours.
Expected<Scene> mesh_scene(const std::string& path) {
  auto mesh = load_mesh(path);
  if (!mesh) return mesh.status();
  Scene s;
  for (size_t i = 0; i < mesh->material_names.size(); ++i) {
    Material m;
    m.name = mesh->material_names[i];
    m.id = static_cast<int>(i + 1);
    s.materials.push_back(m);
  }
  s.notes = mesh->notes;
  s.object_names = std::move(mesh->object_names);
  s.material_names = std::move(mesh->material_names);
  mesh->object_names.clear();
  mesh->material_names.clear();
  mesh->notes.clear();
  s.meshes.push_back({detail::file_stem(path), std::move(*mesh), identity()});
  return s;
}

}  // namespace

namespace {

Expected<Scene> read_scene(const std::string& path, const SceneLimits& limits) {
  const std::string ext = detail::lower_extension(path);
  if (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl") return mesh_scene(path);
  if (ext != ".json") {
    return Status::input_error(path + ": unknown scene extension \"" + ext + "\" (expected .json, .obj, .ply, .off or .stl)");
  }
  auto j = detail::read_json(path);
  if (!j) return j.status();
  if (!j->is_object()) return Status::input_error(path + ": expected a JSON object");
  if (j->contains("meshes")) return detail::load_inkwell_scene(path, *j, limits);
  if (j->contains("files") && j->contains("objects")) return detail::load_blender_scene(path, *j);
  return Status::input_error(path + ": neither an inkwell scene (key \"meshes\") nor a Blender export (keys \"files\" "
                             "and \"objects\"); see samples/scenes/README.md");
}

}  // namespace

Status check_scene_size(const Scene& s, const std::string& where, const SceneLimits& limits) {
  if (s.meshes.size() > limits.max_instances) {
    return Status::input_error(where + ": " + std::to_string(s.meshes.size()) + " instances; at most " +
                               std::to_string(limits.max_instances) + " are drawn (scene::SceneLimits)");
  }
  if (const size_t n = s.triangle_count(); n > limits.max_triangles) {
    return Status::input_error(where + ": the scene draws " + std::to_string(n) + " triangles; at most " +
                               std::to_string(limits.max_triangles) + " are drawn (scene::SceneLimits)");
  }
  return {};
}

Expected<Scene> load_scene(const std::string& path, const SceneLimits& limits) {
  auto s = read_scene(path, limits);
  if (!s) return s;
  // The inkwell loader checks before it copies instances; the others read one mesh, whose
  // size only the file cap bounds.
  INKWELL_TRY(check_scene_size(*s, path, limits));
  return s;
}

}  // namespace inkwell::scene
