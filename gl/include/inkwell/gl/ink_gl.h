// The GLSL backend of filters::detect_ink, for planes (gl::detect_ink: upload, passes, read back)
// and for a renderer's own textures (detect_ink_textures: the same passes, no copy).
// Semantics are the CPU's: the same params, validate() and plan (filters::plan_ink), the rules
// and constants of filters/shaders/ink_rules.glsl (in double where the context has
// GL_ARB_gpu_shader_fp64), the taps of filters::kernel_weights as uniforms, replicated borders
// (GL_CLAMP_TO_EDGE). No NaN reaches an output; gl::detect_ink rescales depths far from 1 by a
// power of two (exact) so that no GPU flushes a denormal 1/z (host textures: keep depths within
// [2^-60, 2^60]). Differences from the CPU: a driver's fused multiply-add may move a test that
// sits within ~1e-6 of its threshold; depth-scaled strokes take the width of the Euclidean-nearest
// line pixel where the CPU uses a 5x5 chamfer (stroke rims differ by up to ~0.05).
// tests/gl_ink/README.md states the measured tolerances.
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>

#include <string>
#include <vector>

namespace inkwell::gl {

/// Where one gl::detect_ink call's time went, milliseconds. With a timings pointer the phases
/// are separated by glFinish (honest, but they no longer overlap); without one there is none.
struct InkGlTimings {
  double prepare_ms = 0;   // CPU: validate, quantize_through (packed formats), finite checks, packing
  double upload_ms = 0;    // glTexSubImage2D of depth, normal, valid, ids (+ allocation on a new size)
  double passes_ms = 0;    // the draws, up to glFinish
  double readback_ms = 0;  // glReadPixels of the line types and styled masks, unpacking into planes
  double total_ms() const { return prepare_ms + upload_ms + passes_ms + readback_ms; }
};

/// detect_ink on the GPU: same outputs, notes and errors (Input / Usage, "ink: ..."). The planes
/// must fit ctx.max_size(). Cost: 6 fullscreen passes, O(pixels * taps) and O(pixels * width)
/// for the stroke; uploads ~25 bytes and reads back ~24 bytes per pixel.
Status detect_ink(Context& ctx, const gbuffer::GBuffer& gb, filters::InkMasks& out,
                  const filters::InkParams& p = {}, InkGlTimings* timings = nullptr);

/// A renderer's G-buffer as GL_TEXTURE_2D names in its own context (0 = absent). Every texture
/// is read at level 0 with texelFetch through a NEAREST sampler of our own (its filtering and
/// wrap modes do not matter); rows are in GL order unless top_row_first. Either planar (depth
/// and/or normal) or packed:
struct InkTextureInputs {
  int width = 0;   // pixels; every texture's base level must be width x height
  int height = 0;
  // Planar inputs.
  unsigned depth = 0;   // planar camera depth, scene units, in channel depth_channel; any float format
  int depth_channel = 0;  // 0 = .r (R32F, R16F) or 3 = .a (the G-buffer pass's float32 target: normal xyz, depth)
  float background_depth = 1e9f;  // depth >= this, <= 0 or non-finite is background (no `valid` texture); > 0
  unsigned normal = 0;  // .rgb = unit normal, any float format (RGB16F, RGBA32F ...)
  gbuffer::NormalSpace normal_space = gbuffer::NormalSpace::World;  // View enables borders (with intrinsics)
  // Packed input instead of depth + normal: RGBA8 or RGBA16 unorm in the packed_format.h
  // encoding (RGB = normal codes, A = the log depth code over [near, far]).
  unsigned packed = 0;
  filters::GBufferFormat packed_format = filters::GBufferFormat::Rgba8;  // rgba8 | rgba16
  filters::DepthRange packed_range;  // what alpha encodes; must be a valid non-empty range
  // Optional for both: .r > 0 = surface. Without it: planar = the depth rule above (normal
  // length > 0 without depth); packed = any code non-zero (background texels are cleared to 0).
  unsigned valid = 0;
  unsigned object_id = 0;    // .r = id: integer-valued float (R32F; R16F exact up to 2048) or R32UI
  unsigned material_id = 0;  // same; both ids float or both R32UI (as the G-buffer pass renders them)
  gbuffer::Intrinsics intrinsics;  // pinhole in pixels, rows from the top (as gbuffer.h); for borders
  bool top_row_first = false;  // false: texel row 0 is the image's bottom row (GL); only the view ray uses it
  float min_depth = 0;  // > 0: nearest surface depth, bounds the stroke search of depth-scaled widths
                        // (0 = unknown: searched as for 64 px, the widest; cost grows with the width)
};

/// What detect_ink_textures writes into the host's texture.
enum class InkTextureOutput {
  Image,     // RGBA = the ink_lines node's image: premultiplied linear ink colour of each type,
             // stacked with `over` lowest priority first; alpha = that stack's alpha
  Coverage,  // every channel = coverage (max of the styled types): works for R8/R16F/R32F targets too
};

struct InkTextureStyle {
  InkTextureOutput output = InkTextureOutput::Image;
  float colors[filters::kEdgeTypeCount][3] = {};  // linear RGB per EdgeType, >= 0 (default black)
};

/// Ink lines from the host's textures into the host's texture `ink_texture_out` (GL_TEXTURE_2D,
/// width x height, any colour-renderable format: RGBA8, RGBA16F, RGBA32F, SRGB8_ALPHA8 (then
/// GL_FRAMEBUFFER_SRGB decides), R8 ... for Coverage). The host's context must be current and be
/// ctx (adopt_current_context). No upload, no readback, no glFinish: the draws are queued in the
/// host's command stream. The GL state touched is saved and restored: framebuffer bindings,
/// viewport, program, VAO, active texture, the 2D texture and sampler bindings of units 0-5,
/// pixel pack / unpack buffers and store parameters, blend / depth / stencil / scissor / cull /
/// rasterizer-discard / logic-op / clip-distance enables, polygon mode, colour mask (one mask
/// for all draw buffers: per-buffer glColorMaski masks come back as buffer 0's).
/// `notes` (optional) receives detect_ink's notes ("border: off (...)").
/// Not reported here (no readback): a filter that overflows float draws no line there.
/// Cost: as gl::detect_ink without upload and readback, plus one compose pass.
Status detect_ink_textures(Context& ctx, const InkTextureInputs& in, const filters::InkParams& p,
                           unsigned ink_texture_out, const InkTextureStyle& style = {},
                           std::vector<std::string>* notes = nullptr);

}  // namespace inkwell::gl
