// The toon forward pass: draws a scene::Scene through a gbuffer::Camera once, shaded with
// cel (1-3 tones) or Gooch warm-to-cool shading, and writes in the same draw the G-buffer
// planes the image-space inks run on.
//
// What comes out (ToonResult):
//  - color: RGBA32F, scene-linear, premultiplied: alpha 1 on surface, (0, 0, 0, 0) on
//    background. Shading math = toon/shaders/toon_shading.glsl (the CPU relight ops' text).
//  - gbuffer: the G-buffer pass's float32 planes with ids and world normals, by the same
//    conventions (gbuffer_pass.h): planar depth from the interpolated view z, unit normals
//    turned toward the viewer, object_id / material_id, valid; so render_toon's planes equal
//    render_gbuffer's for the same scene and camera (tested).
// Lighting: one directional light. By default N.L is computed per fragment from the
// interpolated normal, renormalised and turned toward the viewer (the G-buffer's normal), so a
// band edge is the light's iso-line of the smooth normal field. With per_vertex_light, N.L of
// the CORNER normals is computed per vertex and interpolated (Gouraud-style, the lecture's
// real-time cel shader: band edges follow the mesh's triangles); the facing flip is then applied
// per fragment to the interpolated N.L (a sign commutes with interpolation, and a per-vertex
// flip would mix the two sides of a silhouette triangle). Either way the band (cel) or the ramp
// lookup (Gooch) is decided per fragment, and the Gooch highlight N.H uses the per-fragment
// normal and view vector.
// Invariants: no NaN/Inf in any output (zero normals give N.L = 0 and no highlight); the size
// must fit ctx.max_size(). Programs, targets and the lookup textures stay on the context.
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>
#include <inkwell/toon/toon_pass_params.h>

#include <array>
#include <cstddef>

namespace inkwell::gl {

// The parameters are toon's (toon/toon_pass_params.h: a build without GL knows them too).
using toon::ToonPassParams;
using toon::ToonShading;
using toon::to_string;
using toon::validate;

struct ToonResult {
  PlaneF color;              ///< 4 channels RGBA, premultiplied, row 0 = top
  gbuffer::GBuffer gbuffer;  ///< normal (world), depth, object_id, material_id, valid, notes
  std::array<double, 3> light_world{0, 0, 1};  ///< the unit direction toward the light that was used
};

/// Milliseconds per phase (glFinish between phases); the first call's program build is not counted.
struct ToonPassTimings {
  double upload_ms = 0;    // build_scene_vertices (CPU, double), vertex upload, lookup textures
  double draw_ms = 0;      // targets (re)allocation on a new size, clear, the draw
  double readback_ms = 0;  // glReadPixels of the 4 colour targets
  double decode_ms = 0;    // unpack_gbuffer, ids, background and NaN guard (CPU)
  size_t triangles = 0;    // triangles drawn
};

/// Render `scene` shaded into `out` (replaced; untouched on error). Errors: bad params or
/// camera (Usage), a size above ctx.max_size(), bad mesh ids (Input), GL failures (Internal).
/// Cost: O(triangles) CPU, one draw, 4 readbacks of width x height RGBA32F/R32UI.
Status render_toon(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                   const ToonPassParams& p, ToonResult& out, ToonPassTimings* timings = nullptr);

}  // namespace inkwell::gl
