// Depth jumps from the second difference of 1/z: zero on every plane (1/z is affine in
// screen space under perspective), relative (divided by 1/z), and signed so that only
// the nearer pixel of a jump fires: a one-pixel line on the occluding side.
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

// o[x] = 1/z of a surface pixel, else 0. The division is unconditional so that the select
// vectorises (1/0 and 1/background are computed and dropped).
INKWELL_ALWAYS_INLINE void inverse_depth_body(const float* z, const std::uint8_t* v, int w, float* o) {
  for (int x = 0; x < w; ++x) o[x] = kept_or_zero(1.0f / z[x], (v[x] != 0) & (z[x] > 0));
}
INKWELL_VECTOR_DISPATCH(void, inverse_depth_row, inverse_depth_body,
                        (const float* z, const std::uint8_t* v, int w, float* o), (z, v, w, o))

// cand[x] = 1 where dxx or dyy is past the threshold: a necessary condition of a kept pixel
// (rules::ink_depth_kept), tested vectorised so that the exact test runs on candidates only.
INKWELL_ALWAYS_INLINE void candidates_body(const float* dxx, const float* dyy, const float* inv, float depth_rel, int w,
                                           std::int32_t* cand) {
  for (int x = 0; x < w; ++x)
    cand[x] = int(rules::ink_past_threshold(dxx[x], inv[x], depth_rel)) |
              int(rules::ink_past_threshold(dyy[x], inv[x], depth_rel));
}
INKWELL_VECTOR_DISPATCH(void, candidates_row, candidates_body,
                        (const float* dxx, const float* dyy, const float* inv, float depth_rel, int w,
                         std::int32_t* cand),
                        (dxx, dyy, inv, depth_rel, w, cand))

}  // namespace

Status depth_jumps(const PlaneF& depth, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                   float depth_rel, Mask& lines) {
  const int w = depth.width, h = depth.height;
  const int r = k.radius();
  const size_t n = static_cast<size_t>(w);
  std::vector<float> smooth = k.smoothing;
  float sum = 0;
  for (float s : smooth) sum += s;
  for (float& s : smooth) s /= sum;  // D2 reads b - a across a step from a to b
  const std::vector<Tap> second = taps_of(k.second), smooth_n = taps_of(smooth);
  enum { kInput, kDxx, kDyy, kChecks };
  std::vector<std::array<FirstNonFinite, kChecks>> bad(static_cast<size_t>(band_count(h, kBandRows)));

  // One pass in bands of rows (band_filter.h). A band's rows [y0, y1) test dxx on their own rows
  // and dyy one row beyond (the neighbour along y), whose smoothing reaches r rows further; the
  // central differences of those neighbours reach 2 rows: 1/z is needed on [y0 - R, y1 + R).
  const int reach = std::max(2, r + 1);
  for_each_band(h, kBandRows, [&](int band, int y0, int y1) {
    const int i0 = std::max(0, y0 - reach), i1 = std::min(h, y1 + reach);  // 1/z rows
    const int d0 = std::max(0, y0 - 1), d1 = std::min(h, y1 + 1);          // dyy rows
    const int s0 = std::max(0, d0 - r), s1 = std::min(h, d1 + r);          // row-filtered rows
    float* inv = scratch<float>(0, static_cast<size_t>(i1 - i0) * n);
    float* padded = scratch<float>(1, n + 2 * static_cast<size_t>(r));
    float* xsecond = scratch<float>(2, static_cast<size_t>(s1 - s0) * n);
    float* xsmooth = scratch<float>(3, static_cast<size_t>(s1 - s0) * n);
    float* dxx = scratch<float>(4, static_cast<size_t>(y1 - y0) * n);
    float* dyy = scratch<float>(5, static_cast<size_t>(d1 - d0) * n);
    auto& f = bad[static_cast<size_t>(band)];
    // 1/z of surfaces only; background (1e10, 1e30, ...) and depth <= 0 become 0 and are
    // outside `footprint` anyway, so they never reach a tested pixel.
    for (int y = i0; y < i1; ++y) {
      const float* z = depth.row(y);
      const std::uint8_t* v = valid.row(y);
      float* o = &inv[static_cast<size_t>(y - i0) * n];
      inverse_depth_row(z, v, w, o);
      if (y >= y0 && y < y1) note_non_finite(o, n, static_cast<size_t>(y) * n, f[kInput]);
    }
    auto inv_row = [&](int yy) { return &inv[static_cast<size_t>(std::clamp(yy, 0, h - 1) - i0) * n]; };
    // dxx = second along x, then smoothing along y; dyy = smoothing along x, then second along y.
    for (int y = s0; y < s1; ++y) {
      const float* src = inv_row(y);
      std::copy(src, src + w, padded + r);  // replicated r pixels beyond both edges
      std::fill(padded, padded + r, src[0]);
      std::fill(padded + r + w, padded + 2 * r + w, src[w - 1]);
      row_taps(padded + r, 1, n, second, &xsecond[static_cast<size_t>(y - s0) * n]);
      row_taps(padded + r, 1, n, smooth_n, &xsmooth[static_cast<size_t>(y - s0) * n]);
    }
    auto rows_of = [&](const float* rows) {
      return [rows, s0, h, n](int yy) { return &rows[static_cast<size_t>(std::clamp(yy, 0, h - 1) - s0) * n]; };
    };
    for (int y = y0; y < y1; ++y) {
      float* o = &dxx[static_cast<size_t>(y - y0) * n];
      column_taps(rows_of(xsecond), y, n, smooth_n, o);
      note_non_finite(o, n, static_cast<size_t>(y) * n, f[kDxx]);
    }
    for (int y = d0; y < d1; ++y) {
      float* o = &dyy[static_cast<size_t>(y - d0) * n];
      column_taps(rows_of(xsmooth), y, n, second, o);
      if (y >= y0 && y < y1) note_non_finite(o, n, static_cast<size_t>(y) * n, f[kDyy]);
    }

    // The rules (ink_rules.glsl): near side of a jump along an axis, then kept unless a near-side
    // neighbour along the axis has a clearly larger central difference (a wide kernel such as
    // Sobel 5 reads the jump on two pixels of the near side; the one touching it is kept).
    auto inv_at = [&](int x, int y) { return inv_row(y)[std::clamp(x, 0, w - 1)]; };
    auto central = [&](int x, int y, int dx, int dy) {
      return rules::ink_central(inv_at(x + dx, y + dy), inv_at(x - dx, y - dy));
    };
    auto d2_at = [&](int x, int y, int dx) {
      return dx ? dxx[static_cast<size_t>(y - y0) * n + x] : dyy[static_cast<size_t>(y - d0) * n + x];
    };
    auto near_side = [&](int x, int y, int dx) {
      return rules::ink_near_side(footprint.at(x, y) != 0, dx ? x : y, dx ? w : h, r, d2_at(x, y, dx), inv_at(x, y));
    };
    auto kept = [&](int x, int y, int dx, int dy) {
      const bool near = near_side(x, y, dx);
      if (!near) return false;
      bool neighbour_near[2] = {false, false};
      float neighbour_central[2] = {0, 0};
      for (int s = 0; s < 2; ++s) {
        const int nx = x + (2 * s - 1) * dx, ny = y + (2 * s - 1) * dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        neighbour_near[s] = near_side(nx, ny, dx);
        neighbour_central[s] = central(nx, ny, dx, dy);
      }
      return rules::ink_depth_kept(near, d2_at(x, y, dx), inv_at(x, y), depth_rel, central(x, y, dx, dy),
                                   neighbour_near[0], neighbour_central[0], neighbour_near[1], neighbour_central[1]);
    };
    std::int32_t* cand = scratch<std::int32_t>(0, n);
    for (int y = y0; y < y1; ++y) {
      candidates_row(&dxx[static_cast<size_t>(y - y0) * n], &dyy[static_cast<size_t>(y - d0) * n], inv_row(y),
                     depth_rel, w, cand);
      const std::uint8_t* fp = footprint.row(y);
      std::uint8_t* o = lines.row(y);
      for (int x = 0; x < w; ++x)
        if (cand[x] && fp[x] && (kept(x, y, 1, 0) || kept(x, y, 0, 1))) o[x] = 1;
    }
  });
  for (int check = 0; check < kChecks; ++check) {
    FirstNonFinite first;
    for (const auto& b : bad) first.merge(b[static_cast<size_t>(check)]);
    if (first.found()) return non_finite_error(check == kInput ? "input" : "output", first, w, 1).with_context("depth");
  }
  return {};
}

}  // namespace inkwell::filters::detail
