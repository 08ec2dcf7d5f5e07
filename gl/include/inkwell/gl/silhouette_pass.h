// Silhouettes of a mesh scene by every method class of the lecture, one call, selected by
// SilhouetteParams::method, so that they can be compared on one scene (bench/silhouette_bench.cpp):
//  - SurfaceAngle (class 1): |V.N| < surface_angle per fragment (the toon pass's test,
//    gl::render_toon); inks whole flat faces seen at a grazing angle (the method's known flaw).
//  - ImageSpace (class 3): the pass's own G-buffer (gl::render_gbuffer, float32, view normals,
//    ids) through filters::detect_ink: silhouette/border/object edges -> lines, crease and
//    material edges -> creases.
// and the object-space methods drawn here:
//  - ExplicitEdges (class 4): every mesh edge of toon::classify_edges is a line primitive whose
//    vertices carry both adjacent face normals; the geometry shader keeps it as a silhouette
//    when one face faces the eye and the other away (sign of N.V, V from the vertex to the eye,
//    perspective: exact, N.(eye - p) is the same for every p of the face's plane), as a crease
//    when the census flagged it, and always as a border; it expands the line into a screen-space
//    quad width_px wide (core profile has no wide lines). Gooch convention in one pass: an edge
//    that is both silhouette and crease is a silhouette.
//  - BackfaceBias (class 2a, Raskar): front faces fill the depth buffer, back faces drawn in ink
//    with glPolygonOffset toward the camera; ink where a back face won.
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

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace inkwell::gl {

enum class SilhouetteMethod { SurfaceAngle, BackfaceBias, Shell, EdgeExpansion, ImageSpace, ExplicitEdges };
/// "surface_angle", "backface_bias", "shell", "edge_expansion", "image_space", "explicit_edges"
const char* to_string(SilhouetteMethod m);
/// The inverse of to_string; a Usage error listing the names otherwise.
Status parse_silhouette_method(const std::string& name, SilhouetteMethod& out);

struct SilhouetteParams {
  SilhouetteMethod method = SilhouetteMethod::ExplicitEdges;  // any of the six (to_string's names)
  // Line width, pixels, (0, 64]. ExplicitEdges: quad width; Shell/EdgeExpansion: push distance;
  // ImageSpace: ink.width_px (must then lie in [0.5, 64]). SurfaceAngle has no width (set by curvature).
  float width_px = 2;
  // Angle between face (ExplicitEdges) or pixel (ImageSpace: ink.crease_deg) normals that counts
  // as a crease, degrees, (0, 180).
  float crease_deg = 60;
  bool creases = true;      // ExplicitEdges, ImageSpace: fill SilhouetteResult::creases
  float surface_angle = 0.25f;  // SurfaceAngle: |V.N| below this is silhouette, (0, 1)
  // ImageSpace: the ink settings; width_px, crease_deg and creases above override its
  // width_px, crease_deg and crease/material.
  filters::InkParams ink;
  // ExplicitEdges: lines are drawn at window depth * (1 + line_depth_bias), i.e. toward the
  // camera by about that fraction of their distance, [0, 0.1]. The depth pre-pass triangles also
  // get glPolygonOffset(-(width_px / 2 + 1), 0) (slope only, away from the camera), so a wide
  // quad is not eaten by the sloped face it lies on; the relative bias covers faces seen head-on
  // (slope 0, where line and face depths tie). Larger biases let edges just behind a surface show
  // (F1 against Freestyle per bias: bench/silhouette_bench.cpp).
  float line_depth_bias = 1e-4f;
  // BackfaceBias: glPolygonOffset(offset_factor, offset_units) of the back faces toward the
  // camera. factor: multiples of the face's window-depth slope per pixel, [0, 1000]; the line is
  // about factor pixels wide on grazing faces only. units: on a float depth buffer one unit is
  // 2^-23 of the face's largest window depth, so 1e4 ~ 1.2e-3 of the distance, [0, 1e6].
  float offset_factor = 2;
  float offset_units = 1e4f;
};
/// Usage error naming the field, the value and the range. O(1).
Status validate(const SilhouetteParams& p);

struct SilhouetteResult {
  PlaneF lines;    ///< 1 channel: silhouettes and borders (all methods), 1 = ink
  PlaneF creases;  ///< 1 channel: creases that are not silhouettes (ExplicitEdges, ImageSpace), else all 0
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
