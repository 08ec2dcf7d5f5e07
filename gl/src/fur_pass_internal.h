// The CPU side of render_fur (private to inkwell_gl): the scene as the two vertex arrays the
// fur pass draws (base triangles for skin and shells; fin quads), in view space.
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/scene.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

/// One vertex of fur.vert (40 bytes, interleaved).
struct FurVertex {
  float position[3];      ///< view space
  float normal[3];        ///< view space: the welded mean normal (unit, or 0)
  float uv[2];            ///< base: planar texture coordinate (tiles); fins: (u along the edge in tiles, w)
  std::uint32_t ids[2];   ///< object id, material id (1 when the mesh has none)
};
static_assert(sizeof(FurVertex) == 40, "uploaded as a packed 40-byte record");

struct FurGeometry {
  std::vector<FurVertex> base;  ///< 3 per triangle
  std::vector<FurVertex> fins;  ///< 6 per edge: w = (0, 1, 1) and (1, 0, 0)
  size_t fin_edges = 0;
  double min_depth = 1e300;     ///< smallest planar depth of a base corner (1e300 = none)
  size_t dropped_triangles = 0; ///< a corner not finite or beyond 1e18 in view space
  std::vector<std::string> notes;
};

/// Flattens every instance; `fins`: run toon::classify_edges per mesh and build the fins.
/// texture_scale: tiles per world unit. Errors (Input, naming the mesh): see make_view_mesh.
Status build_fur_geometry(const scene::Scene& s, const gbuffer::Camera& cam, bool fins, double texture_scale,
                          FurGeometry& out);

}  // namespace inkwell::gl::detail
