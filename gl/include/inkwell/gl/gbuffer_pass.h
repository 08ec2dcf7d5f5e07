// The G-buffer pass: rasterises a scene::Scene through a gbuffer::Camera into an ordinary
// gbuffer::GBuffer (the planes a renderer's EXR would give), on the GPU through a Context.
//
// What comes out (same conventions as Blender's passes, see ../shared/data/scenes/README.md):
//  - depth: planar depth (-z in camera space, scene units), from the interpolated view-space z
//    of each fragment in float (never reconstructed from the window depth); background
//    = background_depth (1e10, Blender's value); `valid` = 1 where a triangle was hit.
//  - normal: unit shading normal (corner normals interpolated, or the face normal when a mesh
//    has no corner normals), in world or view space; turned toward the viewer where
//    dot(N, view ray) > 0 (as Cycles shows back faces); (0, 0, 0) on background and where the
//    normal is zero. Winding does not matter: nothing is culled.
//  - object_id, material_id (with ids): the triangle's ids as floats, 0 on background.
//  - intrinsics from the camera, normal_space, and notes (depth convention, what was dropped).
// One sample per pixel, at the pixel centre (col + 0.5, row + 0.5); row 0 = top. Visibility:
// a 32-bit float depth buffer holding near/z (reversed, float keeps its relative precision
// at any distance: the `far` scene spans 0.1 .. 1e5).
// Formats: float32 renders RGBA32F (normal xyz, depth) bit for bit; rgba16 / rgba8 render
// GL_RGBA16 / GL_RGBA8 with filters/packed_format.h's codec (normal code = round((n+1)/2 N),
// alpha = ln z linear over [near_clip, far_clip]) and are decoded by filters::unpack_gbuffer,
// so the planes are what a real-time G-buffer of that format gives the ink filter.
// Invariants: no NaN/Inf in any plane (non-finite fragments are counted in notes and made
// background); the size must fit ctx.max_size(). The context keeps the program and the last
// size's framebuffer between calls (freed with the context).
#pragma once

#include <inkwell/filters/gbuffer_pass_params.h>
#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

namespace inkwell::gl {

// The parameters are filters' (filters/gbuffer_pass_params.h: a build without GL knows them too).
using filters::GBufferPassParams;
using filters::validate;

/// Where the time of one call went, in milliseconds (glFinish between phases). Building the
/// program (first call on a context) is not counted.
struct GBufferPassTimings {
  double upload_ms = 0;    // CPU transform to view space (double), checks, vertex buffer upload
  double draw_ms = 0;      // framebuffer (re)allocation on a new size, clear, the draw, up to glFinish
  double readback_ms = 0;  // glReadPixels of every target (into fresh buffers)
  double decode_ms = 0;    // unpack_gbuffer, ids, background and NaN guard, notes (CPU)
  size_t triangles = 0;    // triangles uploaded (after dropping non-finite / out-of-range ones)
};

/// Render `scene` through `camera` into `out` (replaced; untouched on error). Errors: bad params
/// or camera (Usage), a size above ctx.max_size() or bad mesh ids (Input), GL failures
/// (Internal). Cost: O(triangles) on the CPU plus one draw and 2-3 readbacks of width x height.
Status render_gbuffer(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                      const GBufferPassParams& p, gbuffer::GBuffer& out, GBufferPassTimings* timings = nullptr);

}  // namespace inkwell::gl
