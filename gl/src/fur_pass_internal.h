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
  size_t fin_edges = 0;         ///< fins drawn
  size_t culled_fins = 0;       ///< fins left out: seen face-on at every corner (FinCull)
  double min_depth = 1e300;     ///< smallest planar depth of a base corner (1e300 = none)
  size_t dropped_triangles = 0; ///< a corner not finite or beyond 1e18 in view space
  std::vector<std::string> notes;
};

/// Which fins to build: none, all, or (cull) only those whose fade fur_fin_alpha can be above
/// zero. The fade is max(0, 2 |sin(V, N)| - 1): zero while |cos(V, N)| >= cos 30 deg. A fin is
/// left out when at its four corners (the edge's ends at the skin and at `length` along their
/// normals) the view ray and the normal are within 26 deg of each other, on the same side: the
/// set of directions within 26 deg of a view ray is a convex cap, so the normals interpolated
/// between the corners stay face-on too, with 4 deg to spare for the view ray's change across
/// one fin. A zero normal, or corners facing different ways, keep the fin.
struct FinCull {
  bool fins = false;
  bool cull = true;
  double length = 0;  ///< scene units: the fin's height
};

/// Flattens every instance; fins: run toon::classify_edges per mesh and build the fins.
/// texture_scale: tiles per world unit. Errors (Input, naming the mesh): see make_view_mesh.
Status build_fur_geometry(const scene::Scene& s, const gbuffer::Camera& cam, const FinCull& fins,
                          double texture_scale, FurGeometry& out);

}  // namespace inkwell::gl::detail
