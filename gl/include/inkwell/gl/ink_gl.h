// The GLSL twin of filters::detect_ink, for planes (detect_ink_gl) and for a renderer's own
// textures (detect_ink_textures), with one implementation: detect_ink_gl uploads the planes,
// runs the same passes as detect_ink_textures and reads the masks back.
//
// Semantics are the CPU's (filters/include/inkwell/filters/ink.h): the same params and
// validate(), the packed formats through filters::quantize_through on the CPU before upload,
// the same notes, priority and thinning rules, the taps of filters::kernel_weights /
// derivative_halves as uniforms, replicate border (clamped texel fetches == GL_CLAMP_TO_EDGE).
// Background and invalid pixels are zeroed before any filter (GLSL gives 0 * NaN = NaN where
// the CPU skips zero taps), no NaN reaches an output, and detect_ink_gl rescales depths far from
// 1 by a power of two (exact) so that no GPU flushes a denormal 1/z to zero (host textures are
// read as they are: keep depths within [2^-60, 2^60]). The tap sums run in the CPU's order
// (filters/src/band_filter.h); results agree with the CPU up to the rounding of the band test
// (float here, double there) and of any fused multiply-add a driver makes: a test sitting
// within ~1e-6 relative of its threshold may go the other way. The crease peak is computed in double where the
// context has GL_ARB_gpu_shader_fp64 (llvmpipe and softpipe have it; measured bit-identical to
// the CPU's), else by a float formula (crease lines may then differ where the CPU decides
// between turns of 1e-16). tests/gl_ink/README.md states the measured tolerances.
// Stroke: constant widths use the exact Euclidean distance to the nearest line pixel (two
// bounded 1D passes, radius ceil(w/2 + 1/2)), as OpenCV's precise transform; depth-scaled widths
// (width_ref_depth > 0) take the width of the Euclidean-nearest line pixel where the CPU uses a
// 5x5 chamfer with labels, so pixels on the rim of a stroke differ by up to ~0.05, and ties
// between equally near lines of different widths more (README).
// Passes: prepare, filter x, filter y, classify, stroke v, stroke h (+ compose for a texture
// output), through R32F/RGBA32F framebuffer objects the context keeps for calls of the same size.
// GLSL 330 core: runs on llvmpipe and softpipe (3.3).
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>

#include <string>
#include <vector>

namespace inkwell::gl {

/// Where one detect_ink_gl call's time went, milliseconds. With a timings pointer the phases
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
Status detect_ink_gl(Context& ctx, const gbuffer::GBuffer& gb, filters::InkMasks& out,
                     const filters::InkParams& p = {}, InkGlTimings* timings = nullptr);

/// A renderer's G-buffer as GL_TEXTURE_2D names in its own context (0 = absent). Every texture
/// is read at level 0 with texelFetch through a NEAREST sampler of our own (its filtering and
/// wrap modes do not matter); rows are in GL order unless top_row_first. Either planar (depth
/// and/or normal) or packed:
struct InkTextureInputs {
  int width = 0;   // pixels; every texture's base level must be width x height
  int height = 0;
  // Planar inputs.
  unsigned depth = 0;   // .r = planar camera depth, scene units; any float format (R32F, R16F, RGBA32F)
  float background_depth = 1e9f;  // depth >= this, <= 0 or non-finite is background (no `valid` texture); > 0
  unsigned normal = 0;  // .rgb = unit normal, any float format (RGB16F, RGBA32F ...)
  gbuffer::NormalSpace normal_space = gbuffer::NormalSpace::World;  // View enables borders (with intrinsics)
  // Packed input instead of depth + normal: RGBA8 or RGBA16 unorm in the packed_format.h
  // encoding (RGB = normal codes, A = the 1/z code over [near, far]).
  unsigned packed = 0;
  filters::GBufferFormat packed_format = filters::GBufferFormat::Rgba8;  // rgba8 | rgba16
  filters::DepthRange packed_range;  // what alpha encodes; must be a valid non-empty range
  // Optional for both: .r > 0 = surface. Without it: planar = the depth rule above (normal
  // length > 0 without depth); packed = any code non-zero (background texels are cleared to 0).
  unsigned valid = 0;
  unsigned object_id = 0;    // .r = integer-valued float id (R32F; R16F exact up to 2048); no integer formats
  unsigned material_id = 0;  // same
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
/// Cost: as detect_ink_gl without upload and readback, plus one compose pass.
Status detect_ink_textures(Context& ctx, const InkTextureInputs& in, const filters::InkParams& p,
                           unsigned ink_texture_out, const InkTextureStyle& style = {},
                           std::vector<std::string>* notes = nullptr);

}  // namespace inkwell::gl
