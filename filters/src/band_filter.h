// Row-band building blocks of the fused ink filters (depth_edges.cpp, normal_edges.cpp).
// The separable filters of kernels.h run over bands of rows small enough to stay in cache,
// instead of one full-plane pass per filter: the planes are read once per band and the
// intermediate rows never reach memory. Sums run in tap order, zero taps skipped, exactly as
// the GLSL twin sums them (gl/shaders/ink_filter_x.frag, ink_filter_y.frag), so both backends
// round alike. Finite checks are folded into the same passes (FirstNonFinite).
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include "vector_isa_dispatch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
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

/// Scratch slots of the band bodies: at most this many buffers in use at once.
inline constexpr int kScratchSlots = 8;
/// n values of this thread's scratch slot `slot`, as earlier users left them (each user writes
/// every value it reads). Bands reuse them instead of allocating and zeroing ~1 MB of rows
/// each. A band body runs to its end on one thread and starts no parallel work, so a thread
/// never has a slot in use twice. The slots grow to the largest request and are kept.
template <class T>
T* scratch(int slot, size_t n) {
  thread_local std::vector<T> slots[kScratchSlots];
  std::vector<T>& s = slots[slot];
  if (s.size() < n) s.resize(n);
  return s.data();
}

/// f where `keep`, else +0, by a bit mask: no branch (GCC 12 does not if-convert these selects)
/// and no NaN * 0, so that the loops using it vectorise.
inline float kept_or_zero(float f, bool keep) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits &= 0u - static_cast<std::uint32_t>(keep);
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

/// f(x) for each x in [0, w) with row[x] != 0, in order, skipping zero runs 8 bytes at a time:
/// line masks are mostly zero.
template <class F>
void for_each_nonzero(const std::uint8_t* row, int w, const F& f) {
  int x = 0;
  for (; x + 8 <= w; x += 8) {
    std::uint64_t word;
    std::memcpy(&word, row + x, sizeof word);
    if (!word) continue;
    for (int i = 0; i < 8; ++i)
      if (row[x + i]) f(x + i);
  }
  for (; x < w; ++x)
    if (row[x]) f(x);
}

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

namespace band_detail {
/// dst[e] = sum over i in [0, N), in order, of w[i] * src[i][e]: one pass with the sum in a
/// register (N is fixed, so the tap loop unrolls and the pixel loop vectorises).
template <int N>
INKWELL_ALWAYS_INLINE void weighted_sum_n(const float* const* src, const float* w, size_t n, float* dst) {
  const float* s[N];
  float wt[N];
  for (int i = 0; i < N; ++i) {
    s[i] = src[i];
    wt[i] = w[i];
  }
  for (size_t e = 0; e < n; ++e) {
    float acc = 0.f;
    for (int i = 0; i < N; ++i) acc += wt[i] * s[i][e];
    dst[e] = acc;
  }
}

INKWELL_ALWAYS_INLINE void weighted_sum_any(const float* const* src, const float* w, int count, size_t n, float* dst) {
  switch (count) {
    case 1: return weighted_sum_n<1>(src, w, n, dst);
    case 2: return weighted_sum_n<2>(src, w, n, dst);
    case 3: return weighted_sum_n<3>(src, w, n, dst);
    case 4: return weighted_sum_n<4>(src, w, n, dst);
    case 5: return weighted_sum_n<5>(src, w, n, dst);
    default:
      std::fill(dst, dst + n, 0.f);
      for (int i = 0; i < count; ++i)
        for (size_t e = 0; e < n; ++e) dst[e] += w[i] * src[i][e];
  }
}
INKWELL_VECTOR_DISPATCH(void, weighted_sum_on_isa, weighted_sum_any,
                        (const float* const* src, const float* w, int count, size_t n, float* dst),
                        (src, w, count, n, dst))
}  // namespace band_detail

/// dst[e] = sum over i in [0, count), in order and starting from 0, of w[i] * src[i][e], e in
/// [0, n): the rounding of successive `dst += w * src` passes, in one pass. The kernels of
/// kernels.h have 1 to 5 nonzero taps; other counts take the successive passes themselves.
/// On the instruction set in use (vector_isa.h), the same values.
inline void weighted_sum(const float* const* src, const float* w, int count, size_t n, float* dst) {
  band_detail::weighted_sum_on_isa(src, w, count, n, dst);
}

/// Taps row_taps / column_taps gather on the stack: a filter of kernels.h has at most 2 r span + 1
/// = 33 weights (radius 2, span 8).
inline constexpr size_t kMaxTaps = 33;

/// dst[e] = sum over taps, in order, of weight * src[e + channels * offset], e in [0, n).
/// src is pixel 0 of a row padded by at least max |offset| pixels on each side.
inline void row_taps(const float* src, int channels, size_t n, const std::vector<Tap>& taps, float* dst) {
  INKWELL_CHECK(taps.size() <= kMaxTaps, "row_taps: more taps than any kernel of kernels.h has");
  const float* rows[kMaxTaps];
  float w[kMaxTaps];
  const int count = static_cast<int>(taps.size());
  for (int i = 0; i < count; ++i) {
    rows[i] = src + static_cast<std::ptrdiff_t>(channels) * taps[static_cast<size_t>(i)].offset;
    w[i] = taps[static_cast<size_t>(i)].weight;
  }
  weighted_sum(rows, w, count, n, dst);
}

/// Row yy of the image, clamped to [0, height) (replicate border), in a block of consecutive
/// rows of row_size values that starts at image row `first`: the row_at of column_taps.
struct ClampedRows {
  const float* rows;
  int first, height;
  size_t row_size;
  const float* operator()(int yy) const {
    return &rows[static_cast<size_t>(std::clamp(yy, 0, height - 1) - first) * row_size];
  }
};

/// dst[e] = sum over taps, in order, of weight * row_at(y + offset)[e], e in [0, n).
template <class RowAt>
void column_taps(const RowAt& row_at, int y, size_t n, const std::vector<Tap>& taps, float* dst) {
  INKWELL_CHECK(taps.size() <= kMaxTaps, "column_taps: more taps than any kernel of kernels.h has");
  const float* rows[kMaxTaps];
  float w[kMaxTaps];
  const int count = static_cast<int>(taps.size());
  for (int i = 0; i < count; ++i) {
    rows[i] = row_at(y + taps[static_cast<size_t>(i)].offset);
    w[i] = taps[static_cast<size_t>(i)].weight;
  }
  weighted_sum(rows, w, count, n, dst);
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

namespace band_detail {
INKWELL_ALWAYS_INLINE bool any_non_finite_body(const float* v, size_t n) {
  std::uint32_t acc = 0;
  for (size_t e = 0; e < n; ++e) {
    std::uint32_t bits;
    std::memcpy(&bits, v + e, sizeof bits);
    acc |= (bits & 0x7f800000u) + 0x00800000u;  // sets bit 31 only for an all-ones exponent
  }
  return (acc & 0x80000000u) != 0;
}
INKWELL_VECTOR_DISPATCH(bool, any_non_finite_on_isa, any_non_finite_body, (const float* v, size_t n), (v, n))
}  // namespace band_detail

/// True when some v[0..n) is NaN or +-Inf: a branch-free OR over the exponent bits (the
/// exponent field is all ones only for NaN and Inf), cheap enough to run on every row.
inline bool any_non_finite(const float* v, size_t n) {
  return band_detail::any_non_finite_on_isa(v, n);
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

/// The first check that found a non-finite value in any band, as non_finite_error (check 0 is
/// the input, the others outputs), with `context` ("depth", "normal"); ok when none did.
template <size_t kChecks>
Status first_non_finite_error(const std::vector<std::array<FirstNonFinite, kChecks>>& per_band, int width,
                              int channels, const char* context) {
  for (size_t check = 0; check < kChecks; ++check) {
    FirstNonFinite first;
    for (const auto& band : per_band) first.merge(band[check]);
    if (first.found()) return non_finite_error(check == 0 ? "input" : "output", first, width, channels).with_context(context);
  }
  return {};
}

}  // namespace inkwell::filters::detail
