// Packed G-buffer formats: what a real-time G-buffer pass writes into one render
// target ("normal in RGB, the high bits of depth in alpha"), and what the ink
// filter sees after decoding it.
//
// Formats:
//   float32  no packing: RGBA = normal xyz, planar depth, bit-exact (identity).
//   rgba16   RGB = normal, A = encoded depth, each as a 16-bit unorm (N = 65535).
//   rgba8    the same with 8 bits per channel (N = 255; texels hold 0..255).
//
// Normal (per component): clamp to [-1, 1], code = round((n + 1) / 2 * N), decode
// n' = 2 code / N - 1. Quantization error |n' - n| <= 1/N (half a step of 2/N).
// Decoding then renormalises the vector (what a shader's normalize() does;
// UnpackParams::renormalize = false gives the raw decode), but only if its length
// is > sqrt(3)/N: 0 is not a code (N is odd), a zero normal decodes to (1, 1, 1)/N,
// and a vector that short cannot be told from zero, so it is left as decoded
// (within 1/N of zero) instead of gaining a direction. For a unit input the
// renormalised component error is <= (1 + sqrt 3) h / (1 - sqrt 3 h), h = 1/N
// (2.75/255 for rgba8, 2.73/65535 for rgba16).
//
// Depth (planar depth z, scene units, over a range [near, far] that travels with
// the packed data): 1/z is encoded linearly, like a (reversed-Z) window depth:
//     d = (1/z - 1/far) / (1/near - 1/far)      near -> 1, far -> 0
//     code = round(d * N),   1/z' = 1/far + (code / N) (1/near - 1/far),   z' in [near, far]
// Why 1/z: it is what a perspective depth buffer holds, so the alpha channel
// really is "the high bits of depth" and this module predicts what a renderer's
// buffer gives the ink filter; 1/z is affine in screen x, y, so a plane stays a
// linear ramp of codes (uniform steps, no curvature added by the encoding); and
// the precision goes where perspective puts the pixels (near). The cost is a
// relative error that grows with z: |z' - z| / z = |1/z - 1/z'| / (1/z')
//     <= h_u / max(1/far, 1/z - h_u),   h_u = (1/near - 1/far) / (2 N),
// at most (far/near - 1) / (2 N), reached at far. A log encoding would give a
// constant ln(far/near) / (2 N) instead; it is not what a renderer writes.
// Known limit: on a wide range rgba8 is too coarse for relative thresholds (the
// `far` scene, data range 1978..60099: up to 5.8 % at far, above ink's 5 %).
// Codes are rounded to nearest, not truncated (truncating the top bits of a wider
// depth would double the worst error and bias every depth one way).
// Range: DepthRange{0, 0} means min / max of the valid depths (exact at both ends);
// a given range clamps valid depths outside it (counted in clamped_depths).
// near == far is allowed (every valid depth decodes to near).
//
// Invariants:
// - Validity travels in PackedGBuffer::valid, copied bit-exactly (an empty mask =
//   every pixel is surface). It is never inferred from texel values: a zero normal
//   encodes to mid-grey (128 / 32768), and a valid texel may be all zeros.
// - Background texels are cleared to 0 in all four channels (they carry nothing);
//   decoding writes normal (0, 0, 0) and depth 0 on background.
// - An absent normal or depth plane packs as zeros and unpacks as absent.
// - Decoded values are finite; rgba decoding is monotonic: depth order is kept
//   (non-strictly). All arithmetic of the depth codec is double precision.
// - Packed formats need every valid depth > 0 and finite, every valid normal
//   component finite (Input error naming the first pixel otherwise); float32 copies
//   whatever it is given.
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

/// Validity of a given range: Usage error naming the field ("pack: depth range near=5 far=2 is empty"). O(1).
Status validate(const DepthRange& r);

/// Pack gb's normal (3 ch), depth (1 ch) and valid into format f (out untouched on error).
/// Errors: bad format or range (Usage), mis-sized plane, bad depth / normal on a valid pixel (Input).
/// Cost: one pass over the pixels (two when the range comes from the data).
Status pack_gbuffer(const gbuffer::GBuffer& gb, GBufferFormat f, PackedGBuffer& out, DepthRange range = {});

/// Decode p into a fresh GBuffer: width, height, valid, normal_space and the packed planes only
/// (out untouched on error). Errors: inconsistent sizes, codes above 2^bits - 1, bad range (Input).
/// Cost: one pass over the pixels.
Status unpack_gbuffer(const PackedGBuffer& p, gbuffer::GBuffer& out, const UnpackParams& u = {});

/// What the ink filter sees when its input format is f: gb's normal and depth packed and decoded
/// again (float32: an exact copy); every other plane and field is copied unchanged.
/// Cost: pack + unpack, plus a copy of gb's other planes.
Status quantize_through(const gbuffer::GBuffer& gb, GBufferFormat f, gbuffer::GBuffer& out,
                        DepthRange range = {}, const UnpackParams& u = {});

}  // namespace inkwell::filters
