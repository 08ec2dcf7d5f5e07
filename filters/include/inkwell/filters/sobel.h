// Separable first-derivative filtering of a multi-channel plane (OpenCV).
//
// gx is the derivative along +x (columns, left to right), gy along +y (rows,
// top to bottom, row 0 = top). Each channel is filtered on its own. The border
// rule is explicit: Replicate == GL_CLAMP_TO_EDGE == Blender's Sobel node.
// Input must be finite (the G-buffer reader guarantees it): a NaN or Inf is an
// Input error naming the pixel, never filtered silently; so is a result that
// overflows float. Any size works, 1x1 included (the border replicates).
// Output planes may alias the input.
#pragma once

#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <vector>

namespace inkwell::filters {

enum class Border { Replicate };

struct SobelParams {
  KernelKind kind = KernelKind::Sobel3;  // Sobel3 | Sobel5 | Scharr3 | Prewitt3
  Border border = Border::Replicate;     // always explicit
  bool normalize = false;  // divide by the kernel's step_response (a unit step reads 1)
};

/// gx, gy get src's size and channel count (unchanged on error). Cost: two separable passes per channel.
Status sobel(const PlaneF& src, PlaneF& gx, PlaneF& gy, const SobelParams& p = {});

/// dst = src correlated with `along_x` (taps along x) then `along_y`, replicate border,
/// per channel (the building block every kernel of kernels.h runs through). Taps odd length.
/// Input must be finite. Cost: two 1D passes per channel, O(pixels * taps).
Status separable_filter(const PlaneF& src, const std::vector<float>& along_x, const std::vector<float>& along_y,
                        PlaneF& dst);

/// Per-channel gradient magnitude sqrt(gx^2 + gy^2) (what Blender's Sobel node outputs
/// with normalize = false). Cost: sobel() plus O(values).
Status sobel_magnitude(const PlaneF& src, PlaneF& magnitude, const SobelParams& p = {});

}  // namespace inkwell::filters
