// load_mesh: picks the reader by extension, checks the file is there and has triangles,
// then sanitizes (notes get the file name in front).
#include "detail.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace inkwell::scene {

namespace detail {

std::string file_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace detail

Status validate(const MeshLoadParams&) { return {}; }  // every combination is valid today

Expected<TriangleMesh> load_mesh(const std::string& path, const MeshLoadParams& p, MeshReport* report) {
  INKWELL_TRY(validate(p));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Status::input_error(path + (std::filesystem::exists(path, ec) ? ": not a regular file" : ": file not found"));
  }
  if (const auto bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxMeshFileBytes) {
    return Status::input_error(path + ": " + std::to_string(bytes >> 20) + " MiB, more than the " +
                               std::to_string(kMaxMeshFileBytes >> 30) + " GiB a mesh file may hold");
  }
  const std::string ext = detail::lower_extension(path);
  size_t unread = 0;
  Expected<TriangleMesh> mesh = Status::internal_error("unset");
  if (ext == ".obj") {
    mesh = detail::read_obj(path);
  } else if (ext == ".ply" || ext == ".off" || ext == ".stl") {
    mesh = detail::read_with_openmesh(path, &unread);
  } else {
    return Status::input_error(path + ": unknown mesh extension \"" + ext + "\" (expected .obj, .ply, .off or .stl)");
  }
  if (!mesh) return mesh.status();
  if (mesh->triangle_count() == 0) return Status::input_error(path + ": no triangles");

  MeshReport r;
  if (p.sanitize) {
    const size_t before = mesh->notes.size();
    INKWELL_TRY(sanitize_mesh(*mesh, &r).with_context(path));
    for (size_t i = before; i < mesh->notes.size(); ++i) mesh->notes[i] = path + ": " + mesh->notes[i];
    if (mesh->triangle_count() == 0) {
      return Status::input_error(path + ": no triangles left (all " + std::to_string(r.dropped_triangles) +
                                 " had a non-finite vertex)");
    }
  }
  r.unread_faces = unread;
  if (report) *report = r;
  return mesh;
}

}  // namespace inkwell::scene
