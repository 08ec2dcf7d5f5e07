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

#include <algorithm>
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

using Checks = std::array<FirstNonFinite, kChecks>;

// The rows a band [y0, y1) reads: the y-axis halves reach `reach` rows (s0..s1), the x-axis
// smoothing r rows (p0..p1).
struct BandRows {
  int y0, y1, s0, s1, p0, p1;
};

// normal_creases' inputs and the taps derived from them. A band is filtered by one of two
// schedules (unit_halves_band, general_band); both hand each row's two sides to decide_row.
class CreaseBands {
 public:
  CreaseBands(const PlaneF& normal, const Mask& valid, const Mask& footprint, const SeparableKernel& k, int span,
              float crease_deg, Mask& out)
      : m_normal(normal), m_valid(valid), m_footprint(footprint), m_out(out), m_w(normal.width), m_h(normal.height),
        m_r(k.radius()), m_reach(m_r * span), m_n(static_cast<size_t>(m_w) * 3), m_cos_t(crease_cos(crease_deg)) {
    const DerivativeHalves halves = derivative_halves(k, span);
    m_smooth = taps_of(k.smoothing);
    m_plus = taps_of(halves.plus);
    m_minus = taps_of(halves.minus);
    m_unit_halves = m_plus.size() == 1 && m_minus.size() == 1 && m_plus[0].weight == 1.f && m_minus[0].weight == 1.f;
  }

  // Line mask rows [y0, y1); what the checks find goes to f.
  void decide_band(int y0, int y1, Checks& f) const {
    const BandRows b{y0, y1, std::max(0, y0 - m_reach), std::min(m_h, y1 + m_reach), std::max(0, y0 - m_r),
                     std::min(m_h, y1 + m_r)};
    RowScratch work(m_w);
    if (m_unit_halves) {
      unit_halves_band(b, f, work);
    } else {
      general_band(b, f, work);
    }
  }

 private:
  // Values per padded planar channel row: the derivative halves read `reach` px beyond each edge.
  size_t padded_stride() const { return static_cast<size_t>(m_w + 2 * m_reach); }

  // The 3-tap kernels' halves are one tap of weight 1 each: then A and B along x are the normals
  // smoothed along y, read span px to either side, and along y the normals smoothed along x,
  // read span rows up and down. Each is computed once per row and read at both offsets instead
  // of filtered once per half: the same values bit for bit (1 * v added to 0 is v, and the
  // padding replicates the edge as the halves' own padding does), half the filter work.
  // Float scratch slots 0-3.
  void unit_halves_band(const BandRows& b, Checks& f, RowScratch& work) const {
    const size_t stride = padded_stride(), w = static_cast<size_t>(m_w);
    float* across = scratch<float>(0, static_cast<size_t>(b.s1 - b.s0) * m_n);
    // Masked, padded rows p0..p1 (all 3 channels, stride apart) and their y smoothing.
    float* masked = scratch<float>(1, static_cast<size_t>(b.p1 - b.p0) * 3 * stride);
    float* padded = scratch<float>(2, stride * 3);
    float* smooth_y = scratch<float>(3, stride * 3);
    for (int y = b.s0; y < b.s1; ++y) {
      // Rows the y smoothing reads are kept; the others only feed the x smoothing.
      float* row = y >= b.p0 && y < b.p1 ? &masked[static_cast<size_t>(y - b.p0) * 3 * stride] : padded;
      masked_padded_row(m_normal, m_valid, y, m_reach, row);
      for (int c = 0; c < 3; ++c)
        row_taps(row + static_cast<size_t>(c) * stride + m_reach, 1, w, m_smooth,
                 &across[static_cast<size_t>(y - b.s0) * m_n + static_cast<size_t>(c) * w]);
    }
    const ClampedRows across_rows{across, b.s0, m_h, m_n}, masked_rows{masked, b.p0, m_h, 3 * stride};
    for (int y = b.y0; y < b.y1; ++y) {
      column_taps(masked_rows, y, 3 * stride, m_smooth, smooth_y);
      const float* centre = smooth_y + m_reach;
      decide_row(y, centre + m_plus[0].offset, centre + m_minus[0].offset, stride, across_rows(y + m_plus[0].offset),
                 across_rows(y + m_minus[0].offset), w, f, work);
    }
  }

  // Any kernel: each half filtered on its own. Float scratch slots 0-7.
  void general_band(const BandRows& b, Checks& f, RowScratch& work) const {
    const size_t stride = padded_stride(), w = static_cast<size_t>(m_w), n = m_n;
    float* across = scratch<float>(0, static_cast<size_t>(b.s1 - b.s0) * n);
    float* padded = scratch<float>(1, stride * 3);
    float* xplus = scratch<float>(2, static_cast<size_t>(b.p1 - b.p0) * n);
    float* xminus = scratch<float>(3, static_cast<size_t>(b.p1 - b.p0) * n);
    float *ax = scratch<float>(4, n), *bx = scratch<float>(5, n), *ay = scratch<float>(6, n), *by = scratch<float>(7, n);
    for (int y = b.s0; y < b.s1; ++y) {
      masked_padded_row(m_normal, m_valid, y, m_reach, padded);
      for (int c = 0; c < 3; ++c) {
        const float* src = padded + static_cast<size_t>(c) * stride + m_reach;
        const size_t at = static_cast<size_t>(c) * w;
        row_taps(src, 1, w, m_smooth, &across[static_cast<size_t>(y - b.s0) * n + at]);
        if (y >= b.p0 && y < b.p1) {
          row_taps(src, 1, w, m_plus, &xplus[static_cast<size_t>(y - b.p0) * n + at]);
          row_taps(src, 1, w, m_minus, &xminus[static_cast<size_t>(y - b.p0) * n + at]);
        }
      }
    }
    const ClampedRows across_rows{across, b.s0, m_h, n}, xplus_rows{xplus, b.p0, m_h, n},
        xminus_rows{xminus, b.p0, m_h, n};
    for (int y = b.y0; y < b.y1; ++y) {
      column_taps(xplus_rows, y, n, m_smooth, ax);
      column_taps(xminus_rows, y, n, m_smooth, bx);
      column_taps(across_rows, y, n, m_plus, ay);
      column_taps(across_rows, y, n, m_minus, by);
      decide_row(y, ax, bx, w, ay, by, w, f, work);
    }
  }

  // Row y of the line mask from the two sides along x (ax, bx) and along y (ay, by): planar
  // rows, channel c of pixel x at [c * stride + x].
  void decide_row(int y, const float* ax, const float* bx, size_t sx, const float* ay, const float* by, size_t sy,
                  Checks& f, RowScratch& work) const {
    const size_t base = static_cast<size_t>(y) * m_n;
    const float* in = m_normal.row(y);
    if (any_non_finite(in, m_n)) {  // only surface normals enter the filters
      for (size_t e = 0; e < m_n; ++e)
        if (m_valid.data[(base + e) / 3] && !std::isfinite(in[e])) {
          f[kInput].merge({base + e, in[e]});
          break;
        }
    }
    // The filter outputs are searched for a non-finite value only where the band test could
    // not prove them finite.
    if (band_test(ax, bx, sx, m_footprint.row(y), m_w, m_cos_t, work.band_x, work.bands)) {
      note_non_finite_planar(ax, sx, m_w, y, f[kPlusX]);
      note_non_finite_planar(bx, sx, m_w, y, f[kMinusX]);
    }
    if (band_test(ay, by, sy, m_footprint.row(y), m_w, m_cos_t, work.band_y, work.bands)) {
      note_non_finite_planar(ay, sy, m_w, y, f[kPlusY]);
      note_non_finite_planar(by, sy, m_w, y, f[kMinusY]);
    }
    const std::uint8_t* band_x = work.band_x;
    const std::uint8_t* band_y = work.band_y;
    std::uint8_t* o = m_out.row(y);
    for (int x = 0; x < m_w; ++x) {
      if (!(band_x[x] | band_y[x])) continue;
      const bool along_x = band_x[x] && (peak(x, y, 1, 0) || peak(x - 1, y, 1, 0));
      const bool along_y = !along_x && band_y[x] && (peak(x, y, 0, 1) || peak(x, y - 1, 0, 1));
      if (along_x || along_y) o[x] = 1;
    }
  }

  // Turn between adjacent pixels along an axis (rules::ink_turn; 0 where either is not surface):
  // the crease sits where it peaks, which thins the span-wide band to one pixel.
  double turn(int x, int y, int dx, int dy) const {
    const int x1 = x + dx, y1 = y + dy;
    if (x1 >= m_w || y1 >= m_h || x < 0 || y < 0) return 0;
    const size_t p = static_cast<size_t>(y) * m_w + x, q = static_cast<size_t>(y1) * m_w + x1;
    if (!m_valid.data[p] || !m_valid.data[q]) return 0;
    const float* a = &m_normal.data[p * 3];
    const float* b = &m_normal.data[q * 3];
    return rules::ink_turn(a[0], a[1], a[2], b[0], b[1], b[2]);
  }
  // Pair (px, px + dx): is its turn a local maximum?
  bool peak(int px, int py, int dx, int dy) const {
    return rules::ink_turn_peaks(turn(px, py, dx, dy), turn(px - dx, py - dy, dx, dy), turn(px + dx, py + dy, dx, dy));
  }

  const PlaneF& m_normal;
  const Mask& m_valid;
  const Mask& m_footprint;
  Mask& m_out;  // rows written by their own band only
  int m_w, m_h, m_r, m_reach;  // m_reach: px the derivative halves read
  size_t m_n;                  // values per normal row
  double m_cos_t;
  std::vector<Tap> m_smooth, m_plus, m_minus;
  bool m_unit_halves = false;
};

}  // namespace

Status normal_creases(const PlaneF& normal, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                      int span, float crease_deg, Mask& out) {
  out = Mask(normal.width, normal.height, 1, 0);
  const CreaseBands bands(normal, valid, footprint, k, span, crease_deg, out);
  std::vector<Checks> bad(static_cast<size_t>(band_count(normal.height, kBandRows)));
  for_each_band(normal.height, kBandRows,
                [&](int band, int y0, int y1) { bands.decide_band(y0, y1, bad[static_cast<size_t>(band)]); });
  return first_non_finite_error(bad, normal.width, 3, "normal");
}

}  // namespace inkwell::filters::detail
