// Silhouettes of a mesh scene by every method class of the lecture, one call, selected by
// SilhouetteParams::method, so that they can be compared on one scene (bench/silhouette_bench.cpp):
//  - SurfaceAngle (class 1): |V.N| < surface_angle per fragment (gl::render_toon's test, drawn
//    alone into one target); inks whole flat faces seen at a grazing angle (the method's known flaw).
//  - ImageSpace (class 3): the pass's own G-buffer (gl::render_gbuffer, float32, view normals,
//    ids) through filters::detect_ink: silhouette/border/object edges -> lines, crease edges ->
//    creases, material edges -> materials.
// and the object-space methods drawn here:
//  - ExplicitEdges (class 4): every mesh edge of toon::classify_edges is a line primitive whose
//    vertices carry both adjacent face normals; the geometry shader keeps it as a silhouette
//    when one face faces the eye and the other away (sign of N.V, V from the vertex to the eye,
//    perspective: exact, N.(eye - p) is the same for every p of the face's plane), as a crease
//    when the census flagged it, and always as a border; it expands the line into a screen-space
//    quad width_px wide (core profile has no wide lines). Material boundaries (two faces of one
//    mesh with different material ids) are drawn like borders, always, in their own class.
//    Intersection curves (toon::find_intersections: two faces through each other, no mesh edge
//    there) are drawn always, depth-tested, in their own class.
//    Gooch convention in one pass: an edge that is both silhouette and crease is a silhouette;
//    one that is both crease and material is a crease (the ink's priority, filters/ink.h); an
//    intersection ranks below silhouettes and above creases.
//  - BackfaceBias (class 2a, Raskar): front faces fill the depth buffer (optionally pushed away
//    by their own slope, front_offset_factor), back faces drawn in ink with glPolygonOffset
//    toward the camera; ink where a back face won.
//  - Shell (class 2b, inverted hull): back faces pushed out along smooth (welded, averaged)
//    vertex normals by width_px converted to scene units at each vertex's depth (w * d / fy),
//    drawn in ink behind the original front faces.
//  - EdgeExpansion (class 2c): every face moved out along its own face normal by the same
//    width_px-at-its-depth; the gaps this opens along each two-face edge are filled with a quad
//    between the edge's two moved copies, and around each vertex with a triangle to the vertex
//    moved along its mean normal; the back faces of this hull drawn in ink behind the front
//    faces. Unlike the shell it needs no smooth normals, so hard-edged meshes keep their shape.
// Visibility: reversed float depth, window depth = n / d (d = planar depth, n = the camera's
// near clip, or half the nearest vertex depth when all geometry is farther: keeps precision on
// distant scenes). Hidden lines are not drawn.
// Out: 1-channel coverage planes, row 0 = top, the camera's size: 1 = ink, 0 = none, nothing
// else, except ImageSpace, whose anti-aliased coverage lies in [0, 1]. Facing for 2a/2b comes from the winding (counter-clockwise = front, scene convention).
// Invariants: no NaN in any output; degenerate faces never make an edge (classify_edges).
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>
#include <inkwell/toon/silhouette_params.h>

#include <cstddef>
#include <string>
#include <vector>

namespace inkwell::gl {

// The parameters are toon's (toon/silhouette_params.h: a build without GL knows them too).
using toon::parse_silhouette_method;
using toon::SilhouetteMethod;
using toon::SilhouetteParams;
using toon::to_string;
using toon::validate;

struct SilhouetteResult {
  PlaneF lines;    ///< 1 channel: silhouettes and borders (all methods), 1 = ink
  PlaneF creases;  ///< 1 channel: creases that are not silhouettes (ExplicitEdges, ImageSpace), else all 0
  PlaneF materials;  ///< 1 channel: material boundaries that are neither (ExplicitEdges, ImageSpace), else all 0
  /// 1 channel: intersection curves that are not silhouettes (ExplicitEdges; all 0 from the other
  /// methods, whose images cannot tell an interpenetration from a resting contact)
  PlaneF intersections;
  std::vector<std::string> notes;  ///< what was assumed or dropped (non-uniform scale, near clipping, ...)
};

/// Milliseconds per phase (glFinish between them); the first call's program build is not counted.
struct SilhouetteTimings {
  double prepare_ms = 0;   // CPU: edge census (classify_edges) or welded normals, view transform, upload
  double draw_ms = 0;      // targets on a new size, clear, the draws
  double readback_ms = 0;  // glReadPixels and the split into planes (SurfaceAngle/ImageSpace: + decode)
  double ink_ms = 0;       // ImageSpace: filters::detect_ink on the pass's G-buffer (CPU)
  size_t triangles = 0;    // triangles drawn
  size_t edges = 0;        // ExplicitEdges: line primitives sent (every edge; the GPU culls)
};

/// Render the silhouettes of `scene` seen by `camera` into `out` (replaced; untouched on error).
/// Errors: bad params or camera (Usage), a size above ctx.max_size(), bad meshes (Input), GL
/// failures (Internal). Cost: O(T log T) CPU for T triangles (the census), 2 draws, 1 readback;
/// SurfaceAngle: one toon pass; ImageSpace: one G-buffer pass + detect_ink.
Status render_silhouettes(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                          const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings* timings = nullptr);

}  // namespace inkwell::gl
