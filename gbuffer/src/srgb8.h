// The sRGB encoding of PNG/TIFF outputs, and its exact 8-bit fast path.
#pragma once

#include <cstdint>

namespace inkwell::gbuffer::detail {

/// Exact piecewise sRGB OETF (IEC 61966-2-1), on [0, 1].
double srgb_encode(double v);

/// lround(srgb_encode(v) * 255) for v in [0, 1] (NaN, negatives -> 0, above 1 -> 255), bit for bit,
/// without pow: the 255 steps of that function are found once, from srgb_encode itself (binary
/// searches over the floats of [0, 1]), and each value is placed among them in 8 comparisons.
/// An 8-bit output of a 1080p frame encodes 6 million samples: pow was most of the encode.
std::uint8_t srgb8(float v);

}  // namespace inkwell::gbuffer::detail
