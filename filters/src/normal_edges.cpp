// Creases: the normals on either side of a pixel (the two halves of the derivative
// kernel, taps spread `span` px apart, smoothed across) are compared by the cosine of
// their angle, A.B < cos(t) |A| |B| — no acos, so rounding cannot push a dot product
// past 1 into a NaN. The spread baseline measures a smooth-shaded crease (normals
// interpolated over 2-3 px) across its whole width.
//
// One fused pass in bands of rows (band_filter.h): per band, the row halves of the four
// filters (+ half, - half, smoothing) are computed once into cache-sized rows, the column
// halves and the band test follow row by row, and only the line mask is written. The
// filters see the normals zeroed off the surface, as a separate masked copy would give.
#include <inkwell/filters/ink_plan.h>

#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"
#include "vector_isa_dispatch.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace inkwell::filters::detail {

namespace {
// The checks in separable_filter's order: the masked input, then + and - halves along x, along y.
enum Check { kInput, kPlusX, kMinusX, kPlusY, kMinusY, kChecks };

// Row y of the normals, zeroed where not surface, one channel after the other (planar rows
// vectorise), each replicated `pad` pixels beyond both edges: channel c's pixel x sits at
// out[c * (w + 2 pad) + pad + x].
INKWELL_ALWAYS_INLINE void masked_planar(const float* n, const std::uint8_t* v, int w, int stride, float* o0) {
  float* o1 = o0 + stride;
  float* o2 = o1 + stride;
  for (int x = 0; x < w; ++x) {
    const bool on = v[x] != 0;
    o0[x] = kept_or_zero(n[static_cast<size_t>(x) * 3], on);
    o1[x] = kept_or_zero(n[static_cast<size_t>(x) * 3 + 1], on);
    o2[x] = kept_or_zero(n[static_cast<size_t>(x) * 3 + 2], on);
  }
}
INKWELL_VECTOR_DISPATCH(void, masked_planar_on_isa, masked_planar,
                        (const float* n, const std::uint8_t* v, int w, int stride, float* o0), (n, v, w, stride, o0))

void masked_padded_row(const PlaneF& normal, const Mask& valid, int y, int pad, float* out) {
  const int w = normal.width, stride = w + 2 * pad;
  const float* n = normal.row(y);
  const std::uint8_t* v = valid.row(y);
  float* o0 = out + pad;
  masked_planar_on_isa(n, v, w, stride, o0);
  float* o1 = o0 + stride;
  float* o2 = o1 + stride;
  for (float* o : {o0, o1, o2})
    for (int i = 1; i <= pad; ++i) {
      o[-i] = o[0];
      o[w - 1 + i] = o[w - 1];
    }
}

// The band test along one axis at pixel x: the reference decision (rules::ink_crease_band, in
// double). a and b are planar rows, channel c of pixel x at [c * stride + x].
bool turned_exact(const float* a, const float* b, size_t stride, int x, double c2, bool acute) {
  return rules::ink_crease_band(a[x], a[stride + x], a[2 * stride + x], b[x], b[stride + x], b[2 * stride + x], c2,
                                acute);
}

// Margin, relative to |A|^2 |B|^2, outside which the float test decides as the double one: the
// float sums are within 3 ulp (3.6e-7) of |A||B| and the squares within ~16 ulp (1e-6) of
// |A|^2 |B|^2, 100x below this. Inside it (an angle within ~0.01 deg of the threshold or of
// 90 deg, or magnitudes float cannot square) the pixel is decided in double.
constexpr float kFloatMargin = 1e-4f;

// Scratch of band_test: int32 lanes, so that the float pass vectorises (GCC 12 does not mix
// float and byte lanes in one loop).
struct BandScratch {
  std::int32_t *turned, *sure;
  std::uint8_t* unsure;
  explicit BandScratch(int w)
      : turned(scratch<std::int32_t>(0, static_cast<size_t>(w))),
        sure(scratch<std::int32_t>(1, static_cast<size_t>(w))),
        unsure(scratch<std::uint8_t>(0, static_cast<size_t>(w))) {}
};

// Per-band scratch of a row's decision: the two band tests and their scratch.
struct RowScratch {
  std::uint8_t *band_x, *band_y;
  BandScratch bands;
  explicit RowScratch(int w)
      : band_x(scratch<std::uint8_t>(1, static_cast<size_t>(w))),
        band_y(scratch<std::uint8_t>(2, static_cast<size_t>(w))),
        bands(w) {}
};

// The band test along one axis for a row: out[x] = 1 where the footprint holds and the normals
// turned (turned_exact's decision, bit for bit). A vectorised float pass decides every pixel
// outside kFloatMargin; the few others are redone in double. a and b are planar rows: channel
// c of pixel x at [c * stride + x]. Returns false when every |A|^2 |B|^2 is below 1e30, which
// proves every value of a and b finite (a NaN or Inf component makes it NaN or Inf).
template <bool kAcute>
INKWELL_ALWAYS_INLINE bool band_test_body(const float* a, const float* b, size_t stride, const std::uint8_t* footprint, int w, double cos_t,
               std::uint8_t* out, BandScratch& scratch) {
  const double c2 = cos_t * cos_t;
  const float c2f = static_cast<float>(c2);
  const float m = kFloatMargin, m2 = kFloatMargin * kFloatMargin;
  std::int32_t* turned = scratch.turned;
  std::int32_t* sure = scratch.sure;
  std::uint8_t* unsure = scratch.unsure;
  std::int32_t large = 0;
  for (int x = 0; x < w; ++x) {
    const float ax = a[x], ay = a[stride + x], az = a[2 * stride + x], bx = b[x], by = b[stride + x],
                bz = b[2 * stride + x];
    const float dot = ax * bx + ay * by + az * bz;
    const float la = ax * ax + ay * ay + az * az, lb = bx * bx + by * by + bz * bz;
    const float s = la * lb, dot2 = dot * dot, far = c2f * s;
    turned[x] = kAcute ? (dot < 0) | (dot2 < far) : (dot < 0) & (dot2 > far);
    // Unsure: a side too small or too large to square in float (or not finite), A.B near 0, or
    // (A.B)^2 near cos^2 |A|^2 |B|^2.
    const float gap = dot2 - far;
    const std::int32_t small = s < 1e30f;
    large |= small ^ 1;
    sure[x] = (la > 1e-18f) & (lb > 1e-18f) & small & (dot2 > m2 * s) & ((gap > m * s) | (gap < -m * s));
  }
  unsigned any_unsure = 0;
  for (int x = 0; x < w; ++x) {
    const std::uint8_t on = footprint[x] != 0;
    out[x] = on & static_cast<std::uint8_t>(turned[x]);
    unsure[x] = on & static_cast<std::uint8_t>(sure[x] ^ 1);
    any_unsure |= unsure[x];
  }
  if (any_unsure)
    for (int x = 0; x < w; ++x)
      if (unsure[x]) out[x] = static_cast<std::uint8_t>(turned_exact(a, b, stride, x, c2, kAcute));
  return large != 0;
}

INKWELL_ALWAYS_INLINE bool band_test_either(const float* a, const float* b, size_t stride, const std::uint8_t* footprint,
                                            int w, double cos_t, std::uint8_t* out, BandScratch& scratch) {
  return cos_t >= 0 ? band_test_body<true>(a, b, stride, footprint, w, cos_t, out, scratch)
                    : band_test_body<false>(a, b, stride, footprint, w, cos_t, out, scratch);
}
INKWELL_VECTOR_DISPATCH(bool, band_test, band_test_either,
                        (const float* a, const float* b, size_t stride, const std::uint8_t* footprint, int w,
                         double cos_t, std::uint8_t* out, BandScratch& scratch),
                        (a, b, stride, footprint, w, cos_t, out, scratch))

// The first non-finite value of a planar row of pixel row y (channel c of pixel x at
// v[c * stride + x]), in value-index (interleaved) order.
void note_non_finite_planar(const float* v, size_t stride, int w, int y, FirstNonFinite& f) {
  bool any = false;
  for (int c = 0; c < 3; ++c) any = any || any_non_finite(v + c * stride, static_cast<size_t>(w));
  if (!any) return;
  for (int x = 0; x < w; ++x)
    for (int c = 0; c < 3; ++c) {
      const float value = v[static_cast<size_t>(c) * stride + x];
      if (!std::isfinite(value)) {
        f.merge({(static_cast<size_t>(y) * w + x) * 3 + c, value});
        return;
      }
    }
}

}  // namespace

Status normal_creases(const PlaneF& normal, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                      int span, float crease_deg, Mask& out) {
  const int w = normal.width, h = normal.height, r = k.radius(), reach = r * span;  // px the derivative halves read
  const size_t n = static_cast<size_t>(w) * 3;
  const DerivativeHalves halves = derivative_halves(k, span);
  const std::vector<Tap> smooth = taps_of(k.smoothing), plus = taps_of(halves.plus), minus = taps_of(halves.minus);
  const double cos_t = crease_cos(crease_deg);

  // Turn between adjacent pixels along an axis (rules::ink_turn; 0 where either is not surface):
  // the crease sits where it peaks, which thins the span-wide band to one pixel.
  auto turn = [&](int x, int y, int dx, int dy) -> double {
    const int x1 = x + dx, y1 = y + dy;
    if (x1 >= w || y1 >= h || x < 0 || y < 0) return 0;
    const size_t p = static_cast<size_t>(y) * w + x, q = static_cast<size_t>(y1) * w + x1;
    if (!valid.data[p] || !valid.data[q]) return 0;
    const float* a = &normal.data[p * 3];
    const float* b = &normal.data[q * 3];
    return rules::ink_turn(a[0], a[1], a[2], b[0], b[1], b[2]);
  };
  auto peak = [&](int px, int py, int dx, int dy) {  // pair (px, px + dx): is its turn a local maximum?
    return rules::ink_turn_peaks(turn(px, py, dx, dy), turn(px - dx, py - dy, dx, dy), turn(px + dx, py + dy, dx, dy));
  };

  // One row's decision from the two sides along x (ax, bx) and along y (ay, by): planar rows,
  // channel c of pixel x at [c * stride + x].
  auto decide_row = [&](int y, const float* ax, const float* bx, size_t sx, const float* ay, const float* by,
                        size_t sy, std::array<FirstNonFinite, kChecks>& f, RowScratch& work) {
    const size_t base = static_cast<size_t>(y) * n;
    const float* in = normal.row(y);
    if (any_non_finite(in, n)) {  // only surface normals enter the filters
      for (size_t e = 0; e < n; ++e)
        if (valid.data[(base + e) / 3] && !std::isfinite(in[e])) {
          f[kInput].merge({base + e, in[e]});
          break;
        }
    }
    // The filter outputs are searched for a non-finite value only where the band test could
    // not prove them finite.
    if (band_test(ax, bx, sx, footprint.row(y), w, cos_t, work.band_x, work.bands)) {
      note_non_finite_planar(ax, sx, w, y, f[kPlusX]);
      note_non_finite_planar(bx, sx, w, y, f[kMinusX]);
    }
    if (band_test(ay, by, sy, footprint.row(y), w, cos_t, work.band_y, work.bands)) {
      note_non_finite_planar(ay, sy, w, y, f[kPlusY]);
      note_non_finite_planar(by, sy, w, y, f[kMinusY]);
    }
    const std::uint8_t* band_x = work.band_x;
    const std::uint8_t* band_y = work.band_y;
    std::uint8_t* o = out.row(y);
    for (int x = 0; x < w; ++x) {
      if (!(band_x[x] | band_y[x])) continue;
      const bool along_x = band_x[x] && (peak(x, y, 1, 0) || peak(x - 1, y, 1, 0));
      const bool along_y = !along_x && band_y[x] && (peak(x, y, 0, 1) || peak(x, y - 1, 0, 1));
      if (along_x || along_y) o[x] = 1;
    }
  };

  // The 3-tap kernels' halves are one tap of weight 1 each: then A and B along x are the normals
  // smoothed along y, read span px to either side, and along y the normals smoothed along x,
  // read span rows up and down. Each is computed once per row and read at both offsets instead
  // of filtered once per half: the same values bit for bit (1 * v added to 0 is v, and the
  // padding replicates the edge as the halves' own padding does), half the filter work.
  const bool unit_halves = plus.size() == 1 && minus.size() == 1 && plus[0].weight == 1.f && minus[0].weight == 1.f;

  out = Mask(w, h, 1, 0);
  std::vector<std::array<FirstNonFinite, kChecks>> bad(static_cast<size_t>(band_count(h, kBandRows)));
  for_each_band(h, kBandRows, [&](int band, int y0, int y1) {
    // Image rows feeding the band: the y-axis halves read `reach` rows, the x-axis smoothing r rows.
    const int s0 = std::max(0, y0 - reach), s1 = std::min(h, y1 + reach);
    const int p0 = std::max(0, y0 - r), p1 = std::min(h, y1 + r);
    const size_t stride = static_cast<size_t>(w + 2 * reach);
    auto rows_of = [h](const float* rows, int first, size_t row_size) {
      return [rows, first, h, row_size](int yy) {
        return &rows[static_cast<size_t>(std::clamp(yy, 0, h - 1) - first) * row_size];
      };
    };
    auto& f = bad[static_cast<size_t>(band)];
    RowScratch row_scratch(w);
    // Float scratch slots: 0 across, then 1-3 (one-tap halves) or 1-7 (general).
    float* across = scratch<float>(0, static_cast<size_t>(s1 - s0) * n);
    if (unit_halves) {
      // Masked, padded rows p0..p1 (all 3 channels, stride apart) and their y smoothing.
      float* masked = scratch<float>(1, static_cast<size_t>(p1 - p0) * 3 * stride);
      float* padded = scratch<float>(2, stride * 3);
      float* smooth_y = scratch<float>(3, stride * 3);
      for (int y = s0; y < s1; ++y) {
        // Rows the y smoothing reads are kept; the others only feed the x smoothing.
        float* row = y >= p0 && y < p1 ? &masked[static_cast<size_t>(y - p0) * 3 * stride] : padded;
        masked_padded_row(normal, valid, y, reach, row);
        for (int c = 0; c < 3; ++c)
          row_taps(row + static_cast<size_t>(c) * stride + reach, 1, static_cast<size_t>(w), smooth,
                   &across[static_cast<size_t>(y - s0) * n + static_cast<size_t>(c) * w]);
      }
      const auto across_row = rows_of(across, s0, n);
      for (int y = y0; y < y1; ++y) {
        column_taps(rows_of(masked, p0, 3 * stride), y, 3 * stride, smooth, smooth_y);
        const float* centre = smooth_y + reach;
        decide_row(y, centre + plus[0].offset, centre + minus[0].offset, stride, across_row(y + plus[0].offset),
                   across_row(y + minus[0].offset), static_cast<size_t>(w), f, row_scratch);
      }
      return;
    }
    float* padded = scratch<float>(1, stride * 3);
    float* xplus = scratch<float>(2, static_cast<size_t>(p1 - p0) * n);
    float* xminus = scratch<float>(3, static_cast<size_t>(p1 - p0) * n);
    float *ax = scratch<float>(4, n), *bx = scratch<float>(5, n), *ay = scratch<float>(6, n), *by = scratch<float>(7, n);
    for (int y = s0; y < s1; ++y) {
      masked_padded_row(normal, valid, y, reach, padded);
      for (int c = 0; c < 3; ++c) {
        const float* src = padded + static_cast<size_t>(c) * stride + reach;
        const size_t at = static_cast<size_t>(c) * w;
        row_taps(src, 1, static_cast<size_t>(w), smooth, &across[static_cast<size_t>(y - s0) * n + at]);
        if (y >= p0 && y < p1) {
          row_taps(src, 1, static_cast<size_t>(w), plus, &xplus[static_cast<size_t>(y - p0) * n + at]);
          row_taps(src, 1, static_cast<size_t>(w), minus, &xminus[static_cast<size_t>(y - p0) * n + at]);
        }
      }
    }
    for (int y = y0; y < y1; ++y) {
      column_taps(rows_of(xplus, p0, n), y, n, smooth, ax);
      column_taps(rows_of(xminus, p0, n), y, n, smooth, bx);
      column_taps(rows_of(across, s0, n), y, n, plus, ay);
      column_taps(rows_of(across, s0, n), y, n, minus, by);
      decide_row(y, ax, bx, static_cast<size_t>(w), ay, by, static_cast<size_t>(w), f, row_scratch);
    }
  });
  for (int check = 0; check < kChecks; ++check) {
    FirstNonFinite first;
    for (const auto& b : bad) first.merge(b[static_cast<size_t>(check)]);
    if (first.found()) return non_finite_error(check == kInput ? "input" : "output", first, w, 3).with_context("normal");
  }
  return {};
}

}  // namespace inkwell::filters::detail
