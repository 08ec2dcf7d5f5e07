#include "srgb8.h"

#include <array>
#include <cmath>
#include <cstring>

namespace inkwell::gbuffer::detail {

namespace {

float from_bits(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
std::uint32_t to_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

long exact8(float v) { return std::lround(srgb_encode(v) * 255.0); }

// step[k] = the smallest float of [0, 1] that encodes to k or more (step[0] = 0). Positive
// floats order as their bits do, so each is a binary search over bit patterns.
std::array<float, 256> make_steps() {
  std::array<float, 256> step{};
  const std::uint32_t one = to_bits(1.0f);
  for (int k = 1; k < 256; ++k) {
    std::uint32_t lo = 0, hi = one;  // exact8(lo) < k <= exact8(hi)
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (exact8(from_bits(mid)) >= k ? hi : lo) = mid;
    }
    step[k] = from_bits(hi);
  }
  return step;
}

}  // namespace

double srgb_encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

std::uint8_t srgb8(float v) {
  static const std::array<float, 256> step = make_steps();
  if (!(v > 0.0f)) return 0;  // NaN too
  int k = 0;
  for (int s = 128; s > 0; s >>= 1) k += v >= step[k + s] ? s : 0;
  return static_cast<std::uint8_t>(k);
}

}  // namespace inkwell::gbuffer::detail
