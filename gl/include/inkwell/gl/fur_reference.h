// The ground truth of the shells-and-fins pass: the strand set its textures are slices of
// (fur::make_strands), drawn as geometry over the same mesh, with the same lighting, colour and
// shadowing, supersampled. gl::render_fur approximates this picture; bench/fur_bench.cpp and
// the report measure how well, per shell count and with or without fins.
//
// Where the strands stand: the fur pass maps a surface point to the tile by its texture
// coordinate (fur_pass.h: object-space planar projection times texture_scale, the tile
// repeating). Every copy of every strand root (x_i, y_i) / texture_size + (tile offsets) that
// falls inside a base triangle's texture footprint becomes a strand at that point, with
// barycentric weights b: root p = sum b_k P_k, axis a = sum b_k N_k (the welded normals, not
// renormalised: the shells move the same interpolated point out along the same vector, so the
// strand runs through the points where shell i shows it). It ends at length_i * length along a.
//
// What it looks like: a cone of 8 sides from the root disc to a point at the tip, the root
// radius thickness_texels in scene units (the triangle's mean texel size, sqrt of its area over
// its texture area, times 1.054 so that the octagon has the disc's area), as the shell texture's
// disc that shrinks to nothing at the strand's length. Colour per fragment: fur_color * tint_i *
// K * S, with K = fur_lighting(a, L, V) (the surface normal as the hair direction, as the shells)
// and S = fur_shell_shadow(D) at the fragment's height D along the strand. The skin is the base
// mesh in skin_tint, lit the same way at D = 0 (as the shells' level 0 on bare skin). Everything
// is opaque and depth-tested; coverage comes from supersampling (s x s samples per pixel, box
// filtered), so the output is premultiplied RGBA like render_fur's.
// What it does not model: the texture mapping's stretch on faces slanted to their projection
// axis (the shells' discs become ellipses there; the strands stay round), mip filtering of the
// textures, and the fin texture (a side view of the same strands, which this draws directly).
#pragma once

#include <inkwell/fur/fur_pass_params.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace inkwell::gl {

struct FurReferenceParams {
  int supersample = 4;  // samples per pixel side, [1, 8]: the image is drawn at s x the size
};

struct FurReference {
  PlaneF color;     ///< RGBA, premultiplied, row 0 = top, the camera's size
  PlaneF coverage;  ///< 1 channel: colour's alpha
  size_t strands = 0;
  std::vector<std::string> notes;
};

struct FurReferenceTimings {
  double prepare_ms = 0;   // strands, geometry (CPU) and upload
  double draw_ms = 0;      // up to glFinish
  double readback_ms = 0;  // readback and box filter
  size_t triangles = 0;    // skin + strand cone triangles
};

/// Draw the strands of p over every mesh of `scene` seen by `camera` into `out` (replaced;
/// untouched on error). p.shells, fins and the texture cache do not matter; p.shell_images is
/// refused (files have no strands to draw). Errors: bad params or camera (Usage), a
/// supersampled size above ctx.max_size() or more than 4 million strands expected (density x
/// the mapped texture area; Input), GL failures (Internal).
/// Cost: one draw of (skin + 8 triangles per strand) at s^2 times the pixels.
Status render_fur_reference(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                            const fur::FurPassParams& p, const FurReferenceParams& rp, FurReference& out,
                            FurReferenceTimings* timings = nullptr);

}  // namespace inkwell::gl
