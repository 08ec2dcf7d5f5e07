// One mesh instance in view space, in double, as the mesh-drawing passes that need more than
// the G-buffer's corners (silhouettes, fur) prepare it (private to inkwell_gl): checked, its
// vertices transformed, its faces' winding normals, and optionally welded smooth normals.
#pragma once

#include "silhouette_math.h"

#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

struct ViewMesh {
  std::string where;                 ///< "mesh 2 \"Suzanne\"", for messages
  scene::Mat4 model_view{};          ///< view * model
  std::vector<sil::Vec3> view;       ///< per vertex, view space
  std::vector<char> usable;          ///< per vertex: finite and within 1e18 (sil::usable)
  std::vector<sil::Vec3> face;       ///< per triangle: winding normal, view space, |n| = 2 area
  bool non_uniform_scale = false;    ///< the model matrix scales its axes differently
};

/// Errors (Input, naming the mesh): a non-finite or non-affine model matrix, a position or
/// index count not a multiple of 3, an index past the vertex count. O(V + T).
Status make_view_mesh(const scene::MeshInstance& inst, size_t index, const gbuffer::Camera& cam, ViewMesh& out);

/// Smooth normals over welded positions (equal bits = one vertex, as toon::classify_edges):
/// slot[v] = the welded vertex of mesh vertex v; normal[slot] = the unit area-weighted mean of
/// the winding normals of every face there (0 if none is finite). O(V + T) expected.
void welded_normals(const scene::TriangleMesh& mesh, const ViewMesh& vm, std::vector<size_t>& slot,
                    std::vector<sil::Vec3>& normal);

}  // namespace inkwell::gl::detail
