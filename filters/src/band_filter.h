// Row-band building blocks of the fused ink filters (depth_edges.cpp, normal_edges.cpp).
// The separable filters of kernels.h run over bands of rows small enough to stay in cache,
// instead of one full-plane pass per filter: the planes are read once per band and the
// intermediate rows never reach memory. Sums run in tap order, zero taps skipped, exactly as
// the GLSL twin sums them (gl/shaders/ink_filter_x.frag, ink_filter_y.frag), so both backends
// round alike. Finite checks are folded into the same passes (FirstNonFinite).
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace inkwell::filters::detail {

/// Rows per band: 1080p bands of 3-channel rows stay within a core's L2.
inline constexpr int kBandRows = 16;

/// Run body(band, y0, y1) for the bands [y0, y1) of `rows` rows that cover [0, height), in
/// parallel (TBB). Band b always covers the same rows, so per-band results merge in order.
template <class Body>
void for_each_band(int height, int rows, const Body& body) {
  const int bands = (height + rows - 1) / rows;
  tbb::parallel_for(0, bands, [&](int b) { body(b, b * rows, std::min(height, (b + 1) * rows)); });
}
inline int band_count(int height, int rows) { return (height + rows - 1) / rows; }

/// One nonzero filter tap: weight times the sample `offset` pixels away.
struct Tap {
  int offset;
  float weight;
};
/// The nonzero taps of `weights` (tap i at offset i - size/2). A zero tap adds 0 to a finite sum.
inline std::vector<Tap> taps_of(const std::vector<float>& weights) {
  std::vector<Tap> taps;
  const int radius = static_cast<int>(weights.size() / 2);
  for (size_t i = 0; i < weights.size(); ++i)
    if (weights[i] != 0.f) taps.push_back({static_cast<int>(i) - radius, weights[i]});
  return taps;
}

/// dst[e] = sum over taps, in order, of weight * src[e + channels * offset], e in [0, n).
/// src is pixel 0 of a row padded by at least max |offset| pixels on each side.
inline void row_taps(const float* src, int channels, size_t n, const std::vector<Tap>& taps, float* dst) {
  std::fill(dst, dst + n, 0.f);
  for (const Tap& t : taps) {
    const float* s = src + static_cast<std::ptrdiff_t>(channels) * t.offset;
    const float wt = t.weight;
    for (size_t e = 0; e < n; ++e) dst[e] += wt * s[e];
  }
}

/// dst[e] = sum over taps, in order, of weight * row_at(y + offset)[e], e in [0, n).
template <class RowAt>
void column_taps(const RowAt& row_at, int y, size_t n, const std::vector<Tap>& taps, float* dst) {
  std::fill(dst, dst + n, 0.f);
  for (const Tap& t : taps) {
    const float* s = row_at(y + t.offset);
    const float wt = t.weight;
    for (size_t e = 0; e < n; ++e) dst[e] += wt * s[e];
  }
}

/// The first non-finite value of a plane (row-major, then channel), found band by band.
struct FirstNonFinite {
  size_t index = SIZE_MAX;  ///< value index: pixel * channels + channel; SIZE_MAX = none
  float value = 0;
  bool found() const { return index != SIZE_MAX; }
  void merge(const FirstNonFinite& o) {
    if (o.index < index) *this = o;
  }
};

/// True when some v[0..n) is NaN or +-Inf: a branch-free OR over the exponent bits (the
/// exponent field is all ones only for NaN and Inf), cheap enough to run on every row.
inline bool any_non_finite(const float* v, size_t n) {
  std::uint32_t acc = 0;
  for (size_t e = 0; e < n; ++e) {
    std::uint32_t bits;
    std::memcpy(&bits, v + e, sizeof bits);
    acc |= (bits & 0x7f800000u) + 0x00800000u;  // sets bit 31 only for an all-ones exponent
  }
  return (acc & 0x80000000u) != 0;
}

/// Records the first non-finite v[e] of the row starting at value index `base` in `f`.
inline void note_non_finite(const float* v, size_t n, size_t base, FirstNonFinite& f) {
  if (!any_non_finite(v, n)) return;
  for (size_t e = 0; e < n; ++e)
    if (!(v[e] - v[e] == 0.f)) {  // false for NaN and +-Inf only
      f.merge({base + e, v[e]});
      return;
    }
}

/// separable_filter's finite-check message for f (sobel.cpp): "sobel: <what> value <v> at pixel
/// (x, y) channel c", plus the overflow remark for outputs.
Status non_finite_error(const char* what, const FirstNonFinite& f, int width, int channels);

}  // namespace inkwell::filters::detail
