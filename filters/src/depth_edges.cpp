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

enum DepthCheck { kInput, kDxx, kDyy, kChecks };
using Checks = std::array<FirstNonFinite, kChecks>;

// What every band of depth_jumps reads: the inputs and the taps.
struct DepthInputs {
  const PlaneF& depth;
  const Mask& valid;
  const Mask& footprint;
  Mask& lines;  // rows written by their own band only
  float depth_rel;
  int w, h, r;
  size_t n;                          // values per row
  std::vector<Tap> second, smooth_n;  // smooth_n: the smoothing taps summing to 1
};

// One band of rows [y0, y1) (band_filter.h): 1/z, then its second differences along x and y,
// then the lines. The band tests dxx on its own rows and dyy one row beyond (the neighbour along
// y), whose smoothing reaches r rows further; the central differences of those neighbours reach
// 2 rows: 1/z is needed on [y0 - reach, y1 + reach).
class DepthBand {
 public:
  DepthBand(const DepthInputs& in, int y0, int y1)
      : m_in(in), m_y0(y0), m_y1(y1), m_i0(std::max(0, y0 - reach(in.r))), m_i1(std::min(in.h, y1 + reach(in.r))),
        m_d0(std::max(0, y0 - 1)), m_d1(std::min(in.h, y1 + 1)),
        m_inv(scratch<float>(0, static_cast<size_t>(m_i1 - m_i0) * in.n)),
        m_dxx(scratch<float>(4, static_cast<size_t>(y1 - y0) * in.n)),
        m_dyy(scratch<float>(5, static_cast<size_t>(m_d1 - m_d0) * in.n)) {}

  // 1/z of surfaces only; background (1e10, 1e30, ...) and depth <= 0 become 0 and are
  // outside `footprint` anyway, so they never reach a tested pixel.
  void inverse_depths(Checks& f) {
    const size_t n = m_in.n;
    for (int y = m_i0; y < m_i1; ++y) {
      float* o = &m_inv[static_cast<size_t>(y - m_i0) * n];
      inverse_depth_row(m_in.depth.row(y), m_in.valid.row(y), m_in.w, o);
      if (y >= m_y0 && y < m_y1) note_non_finite(o, n, static_cast<size_t>(y) * n, f[kInput]);
    }
  }

  // dxx = second along x, then smoothing along y; dyy = smoothing along x, then second along y.
  void second_differences(Checks& f) {
    const int w = m_in.w, r = m_in.r;
    const size_t n = m_in.n;
    const int s0 = std::max(0, m_d0 - r), s1 = std::min(m_in.h, m_d1 + r);  // row-filtered rows
    float* padded = scratch<float>(1, n + 2 * static_cast<size_t>(r));
    float* xsecond = scratch<float>(2, static_cast<size_t>(s1 - s0) * n);
    float* xsmooth = scratch<float>(3, static_cast<size_t>(s1 - s0) * n);
    for (int y = s0; y < s1; ++y) {
      const float* src = inv_row(y);
      std::copy(src, src + w, padded + r);  // replicated r pixels beyond both edges
      std::fill(padded, padded + r, src[0]);
      std::fill(padded + r + w, padded + 2 * r + w, src[w - 1]);
      row_taps(padded + r, 1, n, m_in.second, &xsecond[static_cast<size_t>(y - s0) * n]);
      row_taps(padded + r, 1, n, m_in.smooth_n, &xsmooth[static_cast<size_t>(y - s0) * n]);
    }
    const ClampedRows xsecond_rows{xsecond, s0, m_in.h, n}, xsmooth_rows{xsmooth, s0, m_in.h, n};
    for (int y = m_y0; y < m_y1; ++y) {
      float* o = &m_dxx[static_cast<size_t>(y - m_y0) * n];
      column_taps(xsecond_rows, y, n, m_in.smooth_n, o);
      note_non_finite(o, n, static_cast<size_t>(y) * n, f[kDxx]);
    }
    for (int y = m_d0; y < m_d1; ++y) {
      float* o = &m_dyy[static_cast<size_t>(y - m_d0) * n];
      column_taps(xsmooth_rows, y, n, m_in.second, o);
      if (y >= m_y0 && y < m_y1) note_non_finite(o, n, static_cast<size_t>(y) * n, f[kDyy]);
    }
  }

  // The lines of the band's rows: a vectorised necessary condition, then the exact rules.
  void mark_jumps() const {
    const size_t n = m_in.n;
    std::int32_t* cand = scratch<std::int32_t>(0, n);
    for (int y = m_y0; y < m_y1; ++y) {
      candidates_row(&m_dxx[static_cast<size_t>(y - m_y0) * n], &m_dyy[static_cast<size_t>(y - m_d0) * n], inv_row(y),
                     m_in.depth_rel, m_in.w, cand);
      const std::uint8_t* fp = m_in.footprint.row(y);
      std::uint8_t* o = m_in.lines.row(y);
      for (int x = 0; x < m_in.w; ++x)
        if (cand[x] && fp[x] && (kept(x, y, 1, 0) || kept(x, y, 0, 1))) o[x] = 1;
    }
  }

 private:
  static int reach(int r) { return std::max(2, r + 1); }

  const float* inv_row(int yy) const { return ClampedRows{m_inv, m_i0, m_in.h, m_in.n}(yy); }
  float inv_at(int x, int y) const { return inv_row(y)[std::clamp(x, 0, m_in.w - 1)]; }
  float central(int x, int y, int dx, int dy) const {
    return rules::ink_central(inv_at(x + dx, y + dy), inv_at(x - dx, y - dy));
  }
  float d2_at(int x, int y, int dx) const {
    return dx ? m_dxx[static_cast<size_t>(y - m_y0) * m_in.n + x] : m_dyy[static_cast<size_t>(y - m_d0) * m_in.n + x];
  }
  bool near_side(int x, int y, int dx) const {
    return rules::ink_near_side(m_in.footprint.at(x, y) != 0, dx ? x : y, dx ? m_in.w : m_in.h, m_in.r,
                                d2_at(x, y, dx), inv_at(x, y));
  }

  // The rules (ink_rules.glsl): near side of a jump along an axis, then kept unless a near-side
  // neighbour along the axis has a clearly larger central difference (a wide kernel such as
  // Sobel 5 reads the jump on two pixels of the near side; the one touching it is kept).
  bool kept(int x, int y, int dx, int dy) const {
    const bool near = near_side(x, y, dx);
    if (!near) return false;
    bool neighbour_near[2] = {false, false};
    float neighbour_central[2] = {0, 0};
    for (int s = 0; s < 2; ++s) {
      const int nx = x + (2 * s - 1) * dx, ny = y + (2 * s - 1) * dy;
      if (nx < 0 || ny < 0 || nx >= m_in.w || ny >= m_in.h) continue;
      neighbour_near[s] = near_side(nx, ny, dx);
      neighbour_central[s] = central(nx, ny, dx, dy);
    }
    return rules::ink_depth_kept(near, d2_at(x, y, dx), inv_at(x, y), m_in.depth_rel, central(x, y, dx, dy),
                                 neighbour_near[0], neighbour_central[0], neighbour_near[1], neighbour_central[1]);
  }

  const DepthInputs& m_in;
  int m_y0, m_y1;
  int m_i0, m_i1;  // 1/z rows
  int m_d0, m_d1;  // dyy rows
  float *m_inv, *m_dxx, *m_dyy;
};

}  // namespace

Status depth_jumps(const PlaneF& depth, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                   float depth_rel, Mask& lines) {
  const int w = depth.width, h = depth.height;
  const DepthInputs in{depth, valid, footprint, lines, depth_rel, w, h, k.radius(), static_cast<size_t>(w),
                       taps_of(k.second), taps_of(normalized_smoothing(k))};
  std::vector<Checks> bad(static_cast<size_t>(band_count(h, kBandRows)));
  for_each_band(h, kBandRows, [&](int band, int y0, int y1) {
    Checks& f = bad[static_cast<size_t>(band)];
    DepthBand b(in, y0, y1);
    b.inverse_depths(f);
    b.second_differences(f);
    b.mark_jumps();
  });
  return first_non_finite_error(bad, w, 1, "depth");
}

}  // namespace inkwell::filters::detail
