// The scalar codec of packed_format.h, shared by packing and unpacking (the math
// written once; a GLSL decoder would take the same constants as uniforms).
#pragma once

#include <inkwell/filters/packed_format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace inkwell::filters::detail {

/// Largest code of an rgba format: 2^bits - 1 (0 for float32 / unknown).
inline std::uint32_t max_code(GBufferFormat f) {
  const int bits = gbuffer_format_bits(f);
  return bits == 8 || bits == 16 ? (1u << bits) - 1u : 0u;
}

/// Unorm code of a normal component: clamp to [-1, 1], round((n + 1) / 2 * N). n must not be NaN.
inline std::uint16_t encode_normal(float n, std::uint32_t N) {
  const double c = std::clamp(static_cast<double>(n), -1.0, 1.0);
  return static_cast<std::uint16_t>(std::floor((c + 1.0) * 0.5 * N + 0.5));
}

inline float decode_normal(std::uint16_t code, std::uint32_t N) {
  return static_cast<float>(2.0 * code / N - 1.0);
}

/// The logarithmic depth code over [near, far] (double): d = ln(far / z) / ln(far / near),
/// near -> 1, far -> 0. near == far gives one code (N). Only used with a validated, non-zero range.
struct DepthCodec {
  double near_depth = 1, far_depth = 1, log_far = 0, log_ratio = 0;
  std::uint32_t N = 1;

  DepthCodec(const DepthRange& r, std::uint32_t n)
      : near_depth(r.near_depth), far_depth(r.far_depth),
        log_far(r.far_depth > 0 ? std::log(static_cast<double>(r.far_depth)) : 0.0),
        log_ratio(r.near_depth > 0 && r.far_depth > r.near_depth
                      ? std::log(static_cast<double>(r.far_depth) / r.near_depth)
                      : 0.0),
        N(n) {}

  /// z already clamped to [near, far], > 0.
  std::uint16_t encode(double z) const {
    if (!(log_ratio > 0)) return static_cast<std::uint16_t>(N);  // near == far: one depth
    const double d = std::clamp((log_far - std::log(z)) / log_ratio, 0.0, 1.0);
    return static_cast<std::uint16_t>(std::floor(d * N + 0.5));
  }

  float decode(std::uint16_t code) const {
    const double z = std::exp(log_far - log_ratio * (static_cast<double>(code) / N));
    return static_cast<float>(std::clamp(z, static_cast<double>(near_depth), static_cast<double>(far_depth)));
  }
};

/// "(x, y)" of pixel index p in a w-wide image.
inline std::string pixel_text(std::size_t p, int w) {
  const std::size_t width = static_cast<std::size_t>(w > 0 ? w : 1);
  return "(" + std::to_string(p % width) + ", " + std::to_string(p / width) + ")";
}

}  // namespace inkwell::filters::detail
