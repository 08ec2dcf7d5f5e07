// The CPU side of render_silhouettes (private to inkwell_gl): the scene flattened into the two
// vertex arrays the GL side draws, in view space, in double until the final float.
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/scene.h>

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

struct SilGeometry {
  std::vector<SilTriVertex> triangles;  ///< 3 per triangle
  std::vector<SilEdgeVertex> edges;     ///< 2 per edge
  double min_depth = 1e300;             ///< smallest planar depth of a drawn corner (1e300 = none)
  size_t dropped_triangles = 0;         ///< a corner non-finite or beyond 1e18 in view space
  size_t dropped_edges = 0;             ///< same, for edge ends
  std::vector<std::string> notes;
};

/// Flattens every instance. `edges`: run toon::classify_edges (crease_deg) per mesh and fill
/// SilGeometry::edges; `push`: compute the welded push normals (else 0). Errors (Input): a
/// non-finite or non-affine model matrix, a position count not a multiple of 3, a bad index.
Status build_silhouette_geometry(const scene::Scene& s, const scene::RenderCamera& cam, bool edges, bool push,
                                 float crease_deg, SilGeometry& out);

}  // namespace inkwell::gl::detail
