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
#include "band_filter.h"
#include "ink_internal.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace inkwell::filters::detail {

namespace {
// 1 - cos below this is float rounding, not a turn (a 1e-12 turn is an angle of 1.4e-6 rad);
// the GLSL twin (gl/shaders/ink_classify.frag) uses the same cut.
constexpr double kTurnNoise = 1e-12;

// The checks in separable_filter's order: the masked input, then + and - halves along x, along y.
enum Check { kInput, kPlusX, kMinusX, kPlusY, kMinusY, kChecks };

// Row y of the normals, zeroed where not surface, one channel after the other (planar rows
// vectorise), each replicated `pad` pixels beyond both edges: channel c's pixel x sits at
// out[c * (w + 2 pad) + pad + x].
void masked_padded_row(const PlaneF& normal, const Mask& valid, int y, int pad, std::vector<float>& out) {
  const int w = normal.width, stride = w + 2 * pad;
  const float* n = normal.row(y);
  const std::uint8_t* v = valid.row(y);
  float* o0 = &out[static_cast<size_t>(pad)];
  float* o1 = o0 + stride;
  float* o2 = o1 + stride;
  for (int x = 0; x < w; ++x) {
    const bool on = v[x] != 0;
    o0[x] = kept_or_zero(n[static_cast<size_t>(x) * 3], on);
    o1[x] = kept_or_zero(n[static_cast<size_t>(x) * 3 + 1], on);
    o2[x] = kept_or_zero(n[static_cast<size_t>(x) * 3 + 2], on);
  }
  for (float* o : {o0, o1, o2})
    for (int i = 1; i <= pad; ++i) {
      o[-i] = o[0];
      o[w - 1 + i] = o[w - 1];
    }
}

// The band test along one axis at pixel x, in double (the products of floats are exact there),
// without the square root: for cos(t) >= 0 the test is A.B < 0 or (A.B)^2 < cos^2 |A|^2 |B|^2, for
// cos(t) < 0 it is A.B < 0 and (A.B)^2 > cos^2 |A|^2 |B|^2. A zero side (cannot happen inside a
// valid footprint of unit normals) compares as no crease. This is the reference decision.
bool turned_exact(const float* a, const float* b, int w, int x, double c2, bool acute) {
  const double ax = a[x], ay = a[w + x], az = a[2 * w + x], bx = b[x], by = b[w + x], bz = b[2 * w + x];
  const double dot = ax * bx + ay * by + az * bz;
  const double la = ax * ax + ay * ay + az * az, lb = bx * bx + by * by + bz * bz;
  const double far = c2 * la * lb, dot2 = dot * dot;
  const bool turned = acute ? (dot < 0) | (dot2 < far) : (dot < 0) & (dot2 > far);
  return (la > 0) & (lb > 0) & turned;
}

// Margin, relative to |A|^2 |B|^2, outside which the float test decides as the double one: the
// float sums are within 3 ulp (3.6e-7) of |A||B| and the squares within ~16 ulp (1e-6) of
// |A|^2 |B|^2, 100x below this. Inside it (an angle within ~0.01 deg of the threshold or of
// 90 deg, or magnitudes float cannot square) the pixel is decided in double.
constexpr float kFloatMargin = 1e-4f;

// Scratch of band_test: int32 lanes, so that the float pass vectorises (GCC 12 does not mix
// float and byte lanes in one loop).
struct BandScratch {
  std::vector<std::int32_t> turned, sure;
  std::vector<std::uint8_t> unsure;
  explicit BandScratch(int w)
      : turned(static_cast<size_t>(w)), sure(static_cast<size_t>(w)), unsure(static_cast<size_t>(w)) {}
};

// The band test along one axis for a row: out[x] = 1 where the footprint holds and the normals
// turned (turned_exact's decision, bit for bit). A vectorised float pass decides every pixel
// outside kFloatMargin; the few others are redone in double.
template <bool kAcute>
void band_test(const float* a, const float* b, const std::uint8_t* footprint, int w, double cos_t, std::uint8_t* out,
               BandScratch& scratch) {
  const double c2 = cos_t * cos_t;
  const float c2f = static_cast<float>(c2);
  const float m = kFloatMargin, m2 = kFloatMargin * kFloatMargin;
  std::int32_t* turned = scratch.turned.data();
  std::int32_t* sure = scratch.sure.data();
  std::uint8_t* unsure = scratch.unsure.data();
  for (int x = 0; x < w; ++x) {
    const float ax = a[x], ay = a[w + x], az = a[2 * w + x], bx = b[x], by = b[w + x], bz = b[2 * w + x];
    const float dot = ax * bx + ay * by + az * bz;
    const float la = ax * ax + ay * ay + az * az, lb = bx * bx + by * by + bz * bz;
    const float s = la * lb, dot2 = dot * dot, far = c2f * s;
    turned[x] = kAcute ? (dot < 0) | (dot2 < far) : (dot < 0) & (dot2 > far);
    // Unsure: a side too small or too large to square in float (or not finite), A.B near 0, or
    // (A.B)^2 near cos^2 |A|^2 |B|^2.
    const float gap = dot2 - far;
    sure[x] = (la > 1e-18f) & (lb > 1e-18f) & (s < 1e30f) & (dot2 > m2 * s) & ((gap > m * s) | (gap < -m * s));
  }
  unsigned any_unsure = 0;
  for (int x = 0; x < w; ++x) {
    const std::uint8_t on = footprint[x] != 0;
    out[x] = on & static_cast<std::uint8_t>(turned[x]);
    unsure[x] = on & static_cast<std::uint8_t>(sure[x] ^ 1);
    any_unsure |= unsure[x];
  }
  if (!any_unsure) return;
  for (int x = 0; x < w; ++x)
    if (unsure[x]) out[x] = static_cast<std::uint8_t>(turned_exact(a, b, w, x, c2, kAcute));
}

void band_test(const float* a, const float* b, const std::uint8_t* footprint, int w, double cos_t, std::uint8_t* out,
               BandScratch& scratch) {
  if (cos_t >= 0) band_test<true>(a, b, footprint, w, cos_t, out, scratch);
  else band_test<false>(a, b, footprint, w, cos_t, out, scratch);
}

// The first non-finite value of a planar row of pixel row y, in value-index (interleaved) order.
void note_non_finite_planar(const float* v, int w, int y, FirstNonFinite& f) {
  if (!any_non_finite(v, static_cast<size_t>(w) * 3)) return;
  for (int x = 0; x < w; ++x)
    for (int c = 0; c < 3; ++c) {
      const float value = v[static_cast<size_t>(c) * w + x];
      if (!std::isfinite(value)) {
        f.merge({(static_cast<size_t>(y) * w + x) * 3 + c, value});
        return;
      }
    }
}

}  // namespace

Status normal_creases(const PlaneF& normal, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                      int span, float crease_deg, Mask& out) {
  const int w = normal.width, h = normal.height, r = k.radius(), rs = r * span;
  const size_t n = static_cast<size_t>(w) * 3;
  const DerivativeHalves halves = derivative_halves(k, span);
  const std::vector<Tap> smooth = taps_of(k.smoothing), plus = taps_of(halves.plus), minus = taps_of(halves.minus);
  const double cos_t = std::cos(static_cast<double>(crease_deg) * 3.14159265358979323846 / 180.0);

  // Turn between adjacent pixels along an axis, 1 - cos (0 where either is not surface): the
  // crease sits where it peaks, which thins the span-wide band to one pixel.
  auto turn = [&](int x, int y, int dx, int dy) -> double {
    const int x1 = x + dx, y1 = y + dy;
    if (x1 >= w || y1 >= h || x < 0 || y < 0) return 0;
    const size_t p = static_cast<size_t>(y) * w + x, q = static_cast<size_t>(y1) * w + x1;
    if (!valid.data[p] || !valid.data[q]) return 0;
    const float* a = &normal.data[p * 3];
    const float* b = &normal.data[q * 3];
    const double dot = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
    const double la = double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2];
    const double lb = double(b[0]) * b[0] + double(b[1]) * b[1] + double(b[2]) * b[2];
    // Turns below kTurnNoise are rounding (normals a float ulp apart give ~1e-16): they count
    // as 0, so that no peak is chosen between noise values beside a real crease.
    const double t = la > 0 && lb > 0 ? 1 - dot / std::sqrt(la * lb) : 0;
    return t > kTurnNoise ? t : 0;
  };
  // Thin the band to the adjacent pair where the turn peaks; both pixels of that pair carry
  // the line (the crease lies between them), so a mirrored or transposed G-buffer gives
  // exactly the mirrored or transposed line.
  auto peak = [&](int px, int py, int dx, int dy) {  // pair (px, px + dx): is its turn a local maximum?
    const double t = turn(px, py, dx, dy);
    return t > 0 && t >= turn(px - dx, py - dy, dx, dy) && t >= turn(px + dx, py + dy, dx, dy);
  };

  out = Mask(w, h, 1, 0);
  std::vector<std::array<FirstNonFinite, kChecks>> bad(static_cast<size_t>(band_count(h, kBandRows)));
  for_each_band(h, kBandRows, [&](int band, int y0, int y1) {
    // Image rows feeding the band: the y-axis halves reach rs rows, the x-axis smoothing r rows.
    const int s0 = std::max(0, y0 - rs), s1 = std::min(h, y1 + rs);
    const int p0 = std::max(0, y0 - r), p1 = std::min(h, y1 + r);
    const size_t stride = static_cast<size_t>(w + 2 * rs);
    std::vector<float> padded(stride * 3);
    std::vector<float> across(static_cast<size_t>(s1 - s0) * n), xplus(static_cast<size_t>(p1 - p0) * n),
        xminus(xplus.size()), ax(n), bx(n), ay(n), by(n);
    std::vector<std::uint8_t> band_x(static_cast<size_t>(w)), band_y(static_cast<size_t>(w));
    BandScratch scratch(w);
    for (int y = s0; y < s1; ++y) {
      masked_padded_row(normal, valid, y, rs, padded);
      for (int c = 0; c < 3; ++c) {
        const float* src = padded.data() + static_cast<size_t>(c) * stride + rs;
        const size_t at = static_cast<size_t>(c) * w;
        row_taps(src, 1, static_cast<size_t>(w), smooth, &across[static_cast<size_t>(y - s0) * n + at]);
        if (y >= p0 && y < p1) {
          row_taps(src, 1, static_cast<size_t>(w), plus, &xplus[static_cast<size_t>(y - p0) * n + at]);
          row_taps(src, 1, static_cast<size_t>(w), minus, &xminus[static_cast<size_t>(y - p0) * n + at]);
        }
      }
    }
    auto rows_of = [&](const std::vector<float>& rows, int first) {
      return [&rows, first, h, n](int yy) { return &rows[static_cast<size_t>(std::clamp(yy, 0, h - 1) - first) * n]; };
    };
    auto& f = bad[static_cast<size_t>(band)];
    for (int y = y0; y < y1; ++y) {
      column_taps(rows_of(xplus, p0), y, n, smooth, ax.data());
      column_taps(rows_of(xminus, p0), y, n, smooth, bx.data());
      column_taps(rows_of(across, s0), y, n, plus, ay.data());
      column_taps(rows_of(across, s0), y, n, minus, by.data());
      const size_t base = static_cast<size_t>(y) * n;
      const float* in = normal.row(y);
      if (any_non_finite(in, n)) {  // only surface normals enter the filters
        for (size_t e = 0; e < n; ++e)
          if (valid.data[(base + e) / 3] && !std::isfinite(in[e])) {
            f[kInput].merge({base + e, in[e]});
            break;
          }
      }
      note_non_finite_planar(ax.data(), w, y, f[kPlusX]);
      note_non_finite_planar(bx.data(), w, y, f[kMinusX]);
      note_non_finite_planar(ay.data(), w, y, f[kPlusY]);
      note_non_finite_planar(by.data(), w, y, f[kMinusY]);
      band_test(ax.data(), bx.data(), footprint.row(y), w, cos_t, band_x.data(), scratch);
      band_test(ay.data(), by.data(), footprint.row(y), w, cos_t, band_y.data(), scratch);
      std::uint8_t* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        if (!(band_x[x] | band_y[x])) continue;
        const bool along_x = band_x[x] && (peak(x, y, 1, 0) || peak(x - 1, y, 1, 0));
        const bool along_y = !along_x && band_y[x] && (peak(x, y, 0, 1) || peak(x, y - 1, 0, 1));
        if (along_x || along_y) o[x] = 1;
      }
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
