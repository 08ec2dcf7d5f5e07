// Packed G-buffer formats: what a real-time G-buffer pass writes into one render target
// ("normal in RGB, the high bits of depth in alpha"), and what the ink filter sees after
// decoding it. float32 is the identity; rgba16 / rgba8 store each channel as a unorm of
// N = 65535 / 255 steps: normal code = round((n + 1) / 2 N), decoded 2 code / N - 1 and
// renormalised unless within sqrt(3)/N of zero; depth as ln z linear over [near, far]
// (near -> 1, far -> 0), rounded to nearest: the same relative error at every depth.
// The error bounds and why logarithmic: docs/gbuffer.md ("Packed formats").
// Invariants: validity travels in PackedGBuffer::valid, never inferred from texels; background
// texels are 0 and decode to normal 0 and depth 0; decoded values are finite and depth order is
// kept; the depth codec computes in double. Packed formats need every valid depth > 0 and
// finite and every valid normal finite (Input error naming the first pixel).
#pragma once

#include <inkwell/gbuffer/gbuffer.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::filters {

enum class GBufferFormat { Float32, Rgba16, Rgba8 };

/// "float32", "rgba16", "rgba8" ("unknown" for a value outside the enum). O(1).
const char* to_string(GBufferFormat f);
/// Inverse of to_string; false (out untouched) if the name is unknown. O(1).
bool parse_gbuffer_format(const std::string& name, GBufferFormat& out);
/// Bits per channel: 32, 16, 8 (0 for a value outside the enum). O(1).
int gbuffer_format_bits(GBufferFormat f);

/// Planar depth range that alpha encodes, scene units. {0, 0} = from the valid depths.
struct DepthRange {
  float near_depth = 0;  // nearest encodable depth, scene units; > 0 and finite (or 0 with far 0)
  float far_depth = 0;   // farthest encodable depth, scene units; >= near_depth and finite
};

struct PackedGBuffer {
  GBufferFormat format = GBufferFormat::Rgba8;
  int width = 0;
  int height = 0;
  bool has_normal = false;  ///< gb had a normal plane (else RGB are 0)
  bool has_depth = false;   ///< gb had a depth plane (else A is 0)
  /// rgba8 / rgba16: RGBA interleaved, 4 codes per pixel, row 0 = top; rgba8 uses 0..255.
  /// Empty for float32.
  std::vector<std::uint16_t> texels;
  /// float32 only: RGBA interleaved = normal xyz, planar depth, copied bit-exactly.
  std::vector<float> texels_f32;
  DepthRange range;                   ///< what alpha encodes; {0, 0} when nothing was encoded
  Mask valid;                         ///< carried apart from the texels, bit-exact copy of gb.valid
  gbuffer::NormalSpace normal_space = gbuffer::NormalSpace::Unknown;  ///< copied from gb
  std::size_t clamped_depths = 0;     ///< valid depths outside a given range, clamped into it
};

struct UnpackParams {
  bool renormalize = true;  // scale each decoded normal of length > 0 to unit length (rgba only)
};

/// Relative step of f's depth code over r: ln(far / near) / N, the ratio of two neighbouring
/// decoded depths minus one is at most exp(step) - 1. 0 for float32, an empty range or near == far. O(1).
double depth_step_rel(GBufferFormat f, const DepthRange& r);

/// Validity of a given range: Usage error naming the field ("pack: depth range near=5 far=2 is empty"). O(1).
Status validate(const DepthRange& r);

/// Pack gb's normal (3 ch), depth (1 ch) and valid into format f (out untouched on error).
/// Errors: bad format or range (Usage), mis-sized plane, bad depth / normal on a valid pixel (Input).
/// Cost: one pass over the pixels (two when the range comes from the data).
Status pack_gbuffer(const gbuffer::GBuffer& gb, GBufferFormat f, PackedGBuffer& out, DepthRange range = {});

/// Decode p into a fresh GBuffer: width, height, valid, normal_space, depth_step_rel and the
/// packed planes only (out untouched on error). Errors: inconsistent sizes, codes above 2^bits - 1, bad range (Input).
/// Cost: one pass over the pixels.
Status unpack_gbuffer(const PackedGBuffer& p, gbuffer::GBuffer& out, const UnpackParams& u = {});

/// What the ink filter sees when its input format is f: gb's normal and depth packed and decoded
/// again (float32: an exact copy); every other plane and field is copied unchanged.
/// Cost: pack + unpack, plus a copy of gb's other planes.
Status quantize_through(const gbuffer::GBuffer& gb, GBufferFormat f, gbuffer::GBuffer& out,
                        DepthRange range = {}, const UnpackParams& u = {});

}  // namespace inkwell::filters
