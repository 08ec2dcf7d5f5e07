// Private to inkwell::scene: the readers behind load_mesh and the helpers both scene
// loaders share. Nothing here is installed.
#pragma once

#include <inkwell/scene/scene.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace inkwell::scene::detail {

/// inkwell's OBJ reader (mesh_obj.cpp): o/usemtl ids, per-corner vn, every face.
Expected<TriangleMesh> read_obj(const std::string& path);

/// PLY, OFF, STL through OpenMesh (mesh_openmesh.cpp). *unread_faces = faces the file's
/// header lists that OpenMesh did not keep.
Expected<TriangleMesh> read_with_openmesh(const std::string& path, size_t* unread_faces);

/// Checks a PLY/OFF/STL header before OpenMesh reads the file (openmesh_guard.cpp) and
/// returns the face count it lists (none for binary OFF). For ASCII OFF, *off_text gets
/// the file without its '#' comments: OpenMesh reads that text instead of the file.
Expected<std::optional<size_t>> listed_faces(const std::string& path, const std::string& ext, std::string* off_text);

/// "suzanne" for "/a/b/suzanne.obj".
std::string file_stem(const std::string& path);

/// Lower-case extension with its dot (".obj"), "" if none.
std::string lower_extension(const std::string& path);

/// The triangles of `src` listed in `triangles` (in that order), with only the vertices
/// they use (kept in their original order). Ids are copied; names and notes are not
/// (an instance's names are the scene's tables).
/// `scratch`: empty, or what the last call on `src` left (kept between calls).
TriangleMesh subset(const TriangleMesh& src, const std::vector<std::uint32_t>& triangles,
                    std::vector<std::uint32_t>& scratch);

/// names[id - 1] = name for each (id, name); ids nobody names stay "".
std::vector<std::string> name_table(const std::vector<std::pair<int, std::string>>& ids);

}  // namespace inkwell::scene::detail
