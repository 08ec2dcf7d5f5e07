// Scene helpers shared by every loader, and load_scene's choice of loader.
#include "detail.h"
#include "json_util.h"

#include <limits>

namespace inkwell::scene {

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const MeshInstance& m : meshes) n += m.mesh.triangle_count();
  return n;
}

namespace detail {

TriangleMesh subset(const TriangleMesh& src, const std::vector<std::uint32_t>& triangles) {
  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> remap(src.vertex_count(), kUnused);
  for (std::uint32_t t : triangles) {
    for (int k = 0; k < 3; ++k) remap[src.indices[t * 3 + k]] = 0;
  }
  TriangleMesh out;
  std::uint32_t next = 0;
  for (size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] == kUnused) continue;
    remap[v] = next++;
    out.positions.insert(out.positions.end(), src.positions.begin() + long(v * 3), src.positions.begin() + long(v * 3 + 3));
  }
  const bool normals = !src.corner_normals.empty();
  for (std::uint32_t t : triangles) {
    for (int k = 0; k < 3; ++k) out.indices.push_back(remap[src.indices[t * 3 + k]]);
    if (normals) {
      out.corner_normals.insert(out.corner_normals.end(), src.corner_normals.begin() + long(t) * 9,
                                src.corner_normals.begin() + long(t) * 9 + 9);
    }
    out.object_id.push_back(src.object_id[t]);
    out.material_id.push_back(src.material_id[t]);
  }
  out.object_names = src.object_names;
  out.material_names = src.material_names;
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
  s.meshes.push_back({detail::file_stem(path), std::move(*mesh), identity()});
  return s;
}

}  // namespace

Expected<Scene> load_scene(const std::string& path) {
  const std::string ext = detail::lower_extension(path);
  if (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl") return mesh_scene(path);
  if (ext != ".json") {
    return Status::input_error(path + ": unknown scene extension \"" + ext + "\" (expected .json, .obj, .ply, .off or .stl)");
  }
  auto j = detail::read_json(path);
  if (!j) return j.status();
  if (!j->is_object()) return Status::input_error(path + ": expected a JSON object");
  if (j->contains("meshes")) return detail::load_inkwell_scene(path, *j);
  if (j->contains("files") && j->contains("objects")) return detail::load_blender_scene(path, *j);
  return Status::input_error(path + ": neither an inkwell scene (key \"meshes\") nor a Blender export (keys \"files\" "
                             "and \"objects\"); see samples/scenes/README.md");
}

}  // namespace inkwell::scene
