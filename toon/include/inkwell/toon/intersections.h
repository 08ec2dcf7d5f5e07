// Intersection curves of a mesh scene: where two triangles pass through each other (a pipe
// going into a block, a ball sunk into the ground, one object through itself). No mesh edge
// lies there, so the edge census (mesh_edges.h) cannot see them, and a G-buffer cannot tell
// them from a resting contact (a box on the ground and a box sunk a millimetre into it give
// the same normals, depth and ids): only the geometry decides.
//
// Rules (world space, double):
//  - Two triangles intersect where each crosses the other's plane: corners strictly on both
//    sides of it. A corner within `touch` of the plane (relative to the pair's coordinate
//    scale) lies on it, so faces that only touch make no curve: a box resting on the ground
//    (its bottom face coplanar, its sides ending on the plane), two faces sharing an edge or
//    a corner, coplanar overlaps.
//  - The curve is the overlap, along the line where the two planes meet, of the two pieces
//    where each triangle crosses the other's plane; an overlap no longer than `touch` times
//    the scale is a point contact and no curve.
//  - Pairs of one object (same mesh instance, same object id) count when within_objects is
//    set, except pairs that share a corner position (neighbours on the surface).
//  - Degenerate triangles (area below 1e-12 of the pair's scale squared, or a corner not
//    finite) take part in no pair.
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/scene.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace inkwell::toon {

struct IntersectionSegment {
  std::array<double, 3> a{}, b{};    ///< the ends, world space
  std::array<double, 3> n0{}, n1{};  ///< unit winding normals of the two triangles, world space
  std::uint32_t instance0 = 0, instance1 = 0;  ///< scene.meshes indices of the two triangles
  std::int32_t object0 = 0, object1 = 0;       ///< their object ids (equal: one object through itself)
};

struct IntersectionParams {
  // Relative distance (of the pair's largest coordinate or edge) within which a corner lies on
  // the other triangle's plane: larger reads deeper interpenetrations as touching. [0, 0.01).
  double touch = 1e-6;
  bool within_objects = true;  // also one object through itself
};
Status validate(const IntersectionParams& p);

struct Intersections {
  std::vector<IntersectionSegment> segments;
  size_t pairs_tested = 0;  ///< triangle pairs whose boxes overlapped (the narrow phase's work)
};

/// Every intersection segment of `scene`. Errors: bad params (Usage), an index out of range
/// (Input, naming the mesh). Cost: O(T log T) sort of the T triangles' boxes along the scene's
/// longest axis, then one exact test per pair of boxes that overlap (a ground plane spanning
/// the scene overlaps every triangle: O(T) pairs).
Status find_intersections(const scene::Scene& scene, Intersections& out, const IntersectionParams& p = {});

}  // namespace inkwell::toon
