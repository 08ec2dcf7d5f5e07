// GLSL twins of filters::sobel and filters::separable_filter, with the same semantics.
//
// Correlation with the taps of filters::kernel_weights (passed as uniforms: the weights
// are defined once), replicate border (== GL_CLAMP_TO_EDGE), gx along +x (left to right),
// gy along +y (row 0 = top, going down the plane), each channel on its own, two 1D passes
// (x then y) through RGBA32F framebuffer objects, up to 4 channels per pass (a plane of
// more channels takes several passes). Input must be finite: NaN/Inf is rejected on the
// CPU before upload with an Input error naming the pixel (GLSL would turn 0*NaN into NaN
// where OpenCV skips zero taps); a result that overflows float is an Input error too.
// Results agree with the OpenCV path to float32 rounding (different summation order; see
// tests/gl/parity_test.cpp for the bound), not bit for bit. Outputs may alias the input
// and are unchanged on error. The plane must fit ctx.max_size(); at most 63 taps per axis.
// The context keeps the compiled program and the last call's three float textures (up to
// 16 bytes per pixel each) for later calls of the same size; it frees them when destroyed.
#pragma once

#include <inkwell/filters/sobel.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>

#include <vector>

namespace inkwell::gl {

/// Where the time of one call went, in milliseconds (glFinish between the phases, so the
/// figures are honest but the phases do not overlap). Building the program (first call on a
/// context, ~20 ms on llvmpipe) is not counted.
struct GlTimings {
  double upload_ms = 0;    // CPU finite check, packing, glTexSubImage2D (+ texture allocation on a new size)
  double filter_ms = 0;    // the draws, up to glFinish
  double readback_ms = 0;  // glReadPixels (GL_FLOAT) and unpacking, output checks
};

/// gx, gy get src's size and channel count. Cost: 4 fullscreen passes per 4 channels plus one
/// upload and two readbacks; `timings` (optional) receives the split.
Status sobel_gl(Context& ctx, const PlaneF& src, PlaneF& gx, PlaneF& gy, const filters::SobelParams& p = {},
                GlTimings* timings = nullptr);

/// dst = src correlated with `along_x` then `along_y` (odd lengths, <= 63 taps), replicate
/// border, per channel. Cost: 2 fullscreen passes per 4 channels, O(pixels * taps).
Status separable_filter_gl(Context& ctx, const PlaneF& src, const std::vector<float>& along_x,
                           const std::vector<float>& along_y, PlaneF& dst, GlTimings* timings = nullptr);

}  // namespace inkwell::gl
