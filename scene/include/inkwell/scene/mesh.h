// TriangleMesh: the triangles a G-buffer pass draws, with the ids it writes.
//
// What goes in: a mesh file (OBJ with o/usemtl groups and per-corner vn, read by
// inkwell; PLY, OFF, STL read through OpenMesh), or arrays a program fills by hand.
// What comes out: flat arrays, ready to upload (no OpenMesh type appears here). Every
// face of the file is kept, non-manifold and inconsistently wound ones included.
// Invariants after load_mesh / sanitize_mesh:
//  - positions: 3 floats per vertex, finite; indices: 3 per triangle, each < vertex count.
//  - corner_normals: empty (draw flat: face normals) or 9 floats per triangle (one unit
//    normal per corner, in the same space as the positions).
//  - object_id, material_id: one int per triangle, >= 1 (0 is background in a G-buffer).
//  - Winding is counter-clockwise seen from the front; the pass does not cull, so an
//    inconsistent winding changes no pixel (normals face the viewer either way).
#pragma once

#include <inkwell/gbuffer/status.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::scene {

struct TriangleMesh {
  std::vector<float> positions;              ///< xyz per vertex (object space of the file)
  std::vector<std::uint32_t> indices;        ///< 3 per triangle, counter-clockwise from the front
  std::vector<float> corner_normals;         ///< 9 per triangle, or empty (flat shading)
  std::vector<float> corner_uvs;             ///< 6 per triangle (u, v per corner: OBJ vt), or empty (the fur pass maps by position)
  std::vector<std::int32_t> object_id;       ///< per triangle, >= 1
  std::vector<std::int32_t> material_id;     ///< per triangle, >= 1
  std::vector<std::string> object_names;     ///< object_names[id - 1] ("o" groups; the file stem if none)
  std::vector<std::string> material_names;   ///< material_names[id - 1] ("usemtl"; "default" if none)
  std::vector<std::string> notes;            ///< what loading or sanitizing changed, for the trace

  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const { return indices.size() / 3; }
};

/// What sanitize_mesh found and did (every count is also a line in mesh.notes when non-zero).
struct MeshReport {
  size_t non_finite_vertices = 0;     ///< NaN/Inf positions: their triangles are dropped
  size_t dropped_triangles = 0;       ///< triangles removed (non-finite corner or bad index)
  size_t degenerate_triangles = 0;    ///< zero-area triangles kept (they rasterize to nothing)
  size_t repaired_normals = 0;        ///< non-finite or zero corner normals replaced by the face normal
  size_t non_manifold_edges = 0;      ///< edges shared by more than two triangles (drawn as they are)
  size_t inconsistent_edges = 0;      ///< edges two triangles traverse in the same direction (winding flips)
  size_t rescaled_normals = 0;        ///< finite corner normals with |length - 1| > 1e-3, rescaled to unit
  size_t unread_faces = 0;            ///< faces the file lists but its reader could not keep (see load_mesh)
};

/// The largest mesh file read: 4 GiB (a 980k-triangle OBJ is about 60 MB); read whole.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{4} << 30;

struct MeshLoadParams {
  bool sanitize = true;  // run sanitize_mesh after reading (the G-buffer pass needs its invariants)
};
Status validate(const MeshLoadParams& p);

/// Reads an .obj, .ply, .off or .stl file. Errors name the file and what was wrong
/// ("bunny.ply: no triangles", "x.obj: line 12: face index 40 > 38 vertices").
/// OBJ: inkwell's own reader keeps every face, the o/usemtl ids and per-corner vn exactly
/// (OpenMesh's OBJ reader drops groups and material names). PLY/OFF/STL: OpenMesh parses;
/// the face count is checked against the file's header, faces OpenMesh could not keep
/// (a repeated or out-of-range vertex index) are counted in MeshReport::unread_faces.
/// Polygons are fan-triangulated from their first corner. Cost: O(file size).
Expected<TriangleMesh> load_mesh(const std::string& path, const MeshLoadParams& p = {}, MeshReport* report = nullptr);

/// Enforces the invariants above in place and reports what it changed. An empty mesh is
/// valid (it draws nothing). Empty id arrays become all 1; names are padded so that
/// object_names[id - 1] / material_names[id - 1] exist. Error (nothing changed) when the
/// arrays disagree in size or an id is < 1. Corner normals within 1e-3 of unit length are
/// kept bit for bit (they are what the source renderer shaded with).
/// The edge census works on vertex indices: a seam of duplicated vertices counts as two
/// borders, not as a shared edge. Cost: O(triangles log triangles).
Status sanitize_mesh(TriangleMesh& mesh, MeshReport* report = nullptr);

}  // namespace inkwell::scene
