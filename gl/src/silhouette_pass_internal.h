// The CPU side of render_silhouettes (private to inkwell_gl): the scene flattened into the two
// vertex arrays the GL side draws, in view space, in double until the final float.
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/scene/scene.h>

#include <inkwell/toon/mesh_edges.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

/// A triangle corner: view-space position and the shell's push direction (unit, view space,
/// the area-weighted mean of the winding normals of every face at this position; 0 if none).
struct SilTriVertex {
  float position[3];
  float push[3];
};
static_assert(sizeof(SilTriVertex) == 24, "uploaded as a packed 24-byte record");

/// One end of an edge line: view-space position, the winding normals (view space, unit or 0)
/// of its two faces (n1 = 0 for a border), and kSil* flags. Both ends carry the same normals.
struct SilEdgeVertex {
  float position[3];
  float n0[3];
  float n1[3];
  std::uint32_t flags;
};
static_assert(sizeof(SilEdgeVertex) == 40, "uploaded as a packed 40-byte record");

constexpr std::uint32_t kSilBorder = 1;  ///< one usable face: always drawn as a silhouette
constexpr std::uint32_t kSilCrease = 2;  ///< crease, non-manifold or winding flip (classify_edges)
constexpr std::uint32_t kSilMaterial = 4;  ///< faces of different material ids: always drawn, like a border
constexpr std::uint32_t kSilIntersection = 8;  ///< a curve where two faces pass through each other (toon::find_intersections)

struct SilGeometry {
  std::vector<SilTriVertex> triangles;  ///< 3 per triangle: the scene's, then (EdgeExpansion) the hull's
  size_t scene_corners = 0;             ///< triangles[0, scene_corners) are the scene's own
  std::vector<SilTriVertex> hull;       ///< while building: the hull, moved to triangles at the end
  std::vector<SilEdgeVertex> edges;     ///< 2 per edge
  double min_depth = 1e300;             ///< smallest planar depth of a drawn corner (1e300 = none)
  size_t dropped_triangles = 0;         ///< a corner non-finite or beyond 1e18 in view space
  size_t dropped_edges = 0;             ///< same, for edge ends
  size_t intersection_segments = 0;     ///< of edges, the intersection curves' segments
  std::vector<std::string> notes;
};

struct SilGeometryRequest {
  bool edges = false;  ///< run toon::classify_edges (crease_deg) per mesh and fill SilGeometry::edges
  bool push = false;   ///< compute the welded push normals of the shell (else 0)
  // > 0: append the edge-expansion hull (already moved: push 0) after the scene's triangles,
  // every corner moved expand_per_depth * (its planar depth) scene units. 0: none.
  double expand_per_depth = 0;
  float crease_deg = 60;
  bool intersections = false;  ///< append the scene's intersection curves (toon::find_intersections) to edges
};

/// Flattens every instance. Errors (Input): a non-finite or non-affine model matrix, a position
/// count not a multiple of 3, a bad index.
Status build_silhouette_geometry(const scene::Scene& s, const gbuffer::Camera& cam, const SilGeometryRequest& r,
                                 SilGeometry& out);

/// The edge-expansion hull of one mesh (silhouette_pass_expand.cpp). `view`: the mesh's
/// vertices in view space, `usable`: per vertex, finite and within 1e18; `face`: the winding
/// normal per triangle, view space, unnormalised; `me`: the mesh's edge census; `model_view`
/// maps its welded positions to view space. Appends to out.hull. O(T + E).
void append_expanded_hull(const scene::TriangleMesh& mesh, const std::vector<std::array<double, 3>>& view,
                          const std::vector<char>& usable, const std::vector<std::array<double, 3>>& face,
                          const toon::MeshEdges& me, const scene::Mat4& model_view, double per_depth,
                          SilGeometry& out);

/// The two methods that reuse other passes (silhouette_pass_image.cpp): SurfaceAngle through
/// render_toon, ImageSpace through render_gbuffer + filters::detect_ink.
Status render_silhouettes_by_pass(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                                  const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings& t);

}  // namespace inkwell::gl::detail
