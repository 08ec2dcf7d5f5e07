// Geometric silhouettes drawn with OpenGL, three of the lecture's object-space methods:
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
// Visibility: reversed float depth, window depth = n / d (d = planar depth, n = the camera's
// near clip, or half the nearest vertex depth when all geometry is farther: keeps precision on
// distant scenes). Hidden lines are not drawn.
// Out: 1-channel coverage planes (1 = ink, 0 = none, nothing else), row 0 = top, the camera's
// size. Facing for 2a/2b comes from the winding (counter-clockwise = front, scene convention).
// Invariants: no NaN in any output; degenerate faces never make an edge (classify_edges).
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace inkwell::gl {

enum class SilhouetteMethod { ExplicitEdges, BackfaceBias, Shell };
const char* to_string(SilhouetteMethod m);  ///< "explicit_edges", "backface_bias", "shell"

struct SilhouetteParams {
  SilhouetteMethod method = SilhouetteMethod::ExplicitEdges;  // explicit_edges | backface_bias | shell
  float width_px = 2;       // line width, pixels, (0, 64]; ExplicitEdges: quad width; Shell: push distance
  float crease_deg = 60;    // ExplicitEdges: dihedral angle that counts as a crease, degrees, (0, 180)
  bool creases = true;      // ExplicitEdges: draw creases into SilhouetteResult::creases
  // ExplicitEdges: lines are drawn at window depth * (1 + line_depth_bias), i.e. toward the
  // camera by about that fraction of their distance, [0, 0.1]. The depth pre-pass triangles also
  // get glPolygonOffset(-(width_px / 2 + 1), 0) (slope only, away from the camera), so a wide
  // quad is not eaten by the sloped face it lies on; the relative bias covers faces seen head-on
  // (slope 0, where line and face depths tie). Measured F1 vs Freestyle, suzanne_trio: 0.990 at
  // 0, 0.988 at 1e-4, 0.983 at 1e-3, 0.922 at 5e-2 (larger: edges just behind a surface show).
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
  PlaneF creases;  ///< 1 channel: creases that are not silhouettes (ExplicitEdges), else all 0
  std::vector<std::string> notes;  ///< what was assumed or dropped (non-uniform scale, near clipping, ...)
};

/// Milliseconds per phase (glFinish between them); the first call's program build is not counted.
struct SilhouetteTimings {
  double prepare_ms = 0;   // CPU: edge census (classify_edges) or welded normals, view transform, upload
  double draw_ms = 0;      // targets on a new size, clear, the draws
  double readback_ms = 0;  // glReadPixels and the split into planes
  size_t triangles = 0;    // triangles drawn
  size_t edges = 0;        // ExplicitEdges: line primitives sent (every edge; the GPU culls)
};

/// Render the silhouettes of `scene` seen by `camera` into `out` (replaced; untouched on error).
/// Errors: bad params or camera (Usage), a size above ctx.max_size(), bad meshes (Input), GL
/// failures (Internal). Cost: O(T log T) CPU for T triangles (the census), 2 draws, 1 readback.
Status render_silhouettes(Context& ctx, const scene::Scene& scene, const scene::RenderCamera& camera,
                          const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings* timings = nullptr);

}  // namespace inkwell::gl
