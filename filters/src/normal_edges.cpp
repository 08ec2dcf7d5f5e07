// Creases: the normals on either side of a pixel (the two halves of the derivative
// kernel, taps spread `span` px apart, smoothed across) are compared by the cosine of
// their angle, A.B < cos(t) |A| |B| — no acos, so rounding cannot push a dot product
// past 1 into a NaN. The spread baseline measures a smooth-shaded crease (normals
// interpolated over 2-3 px) across its whole width.
#include "ink_internal.h"

#include <inkwell/filters/sobel.h>

#include <cmath>

namespace inkwell::filters::detail {

namespace {
// 1 - cos below this is float rounding, not a turn (a 1e-12 turn is an angle of 1.4e-6 rad);
// the GLSL twin (gl/shaders/ink_classify.frag) uses the same cut.
constexpr double kTurnNoise = 1e-12;
}  // namespace

Status normal_creases(const PlaneF& normal, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                      int span, float crease_deg, PlaneF& out) {
  const int w = normal.width, h = normal.height;
  // Background normals ((0,0,0) or partial AA averages) never enter the filter.
  PlaneF n(w, h, 3, 0.f);
  for (size_t p = 0; p < n.pixel_count(); ++p)
    if (valid.data[p])
      for (int c = 0; c < 3; ++c) n.data[p * 3 + c] = normal.data[p * 3 + c];

  // Turn between adjacent pixels along an axis, 1 - cos (0 where either is not surface): the
  // crease sits where it peaks, which thins the span-wide band to one pixel.
  auto turn = [&](int x, int y, int dx, int dy) -> double {
    const int x1 = x + dx, y1 = y + dy;
    if (x1 >= w || y1 >= h || x < 0 || y < 0) return 0;
    const size_t p = static_cast<size_t>(y) * w + x, q = static_cast<size_t>(y1) * w + x1;
    if (!valid.data[p] || !valid.data[q]) return 0;
    const float* a = &n.data[p * 3];
    const float* b = &n.data[q * 3];
    const double dot = double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
    const double la = double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2];
    const double lb = double(b[0]) * b[0] + double(b[1]) * b[1] + double(b[2]) * b[2];
    // Turns below kTurnNoise are rounding (normals a float ulp apart give ~1e-16): they count
    // as 0, so that no peak is chosen between noise values beside a real crease.
    const double t = la > 0 && lb > 0 ? 1 - dot / std::sqrt(la * lb) : 0;
    return t > kTurnNoise ? t : 0;
  };

  const DerivativeHalves halves = derivative_halves(k, span);
  const double cos_t = std::cos(static_cast<double>(crease_deg) * 3.14159265358979323846 / 180.0);
  out = PlaneF(w, h, 1, 0.f);
  for (int axis = 0; axis < 2; ++axis) {
    const int dx = axis == 0 ? 1 : 0, dy = 1 - dx;
    PlaneF a, b;
    if (axis == 0) {
      INKWELL_TRY(separable_filter(n, halves.plus, k.smoothing, a).with_context("normal"));
      INKWELL_TRY(separable_filter(n, halves.minus, k.smoothing, b).with_context("normal"));
    } else {
      INKWELL_TRY(separable_filter(n, k.smoothing, halves.plus, a).with_context("normal"));
      INKWELL_TRY(separable_filter(n, k.smoothing, halves.minus, b).with_context("normal"));
    }
    for_each_row(h, [&](int y) {
      for (int x = 0; x < w; ++x) {
        const size_t p = static_cast<size_t>(y) * w + x;
        if (!footprint.data[p]) continue;
        const float* pa = &a.data[p * 3];
        const float* pb = &b.data[p * 3];
        double dot = 0, la = 0, lb = 0;
        for (int c = 0; c < 3; ++c) {
          dot += static_cast<double>(pa[c]) * pb[c];
          la += static_cast<double>(pa[c]) * pa[c];
          lb += static_cast<double>(pb[c]) * pb[c];
        }
        // A zero side (cannot happen inside a valid footprint of unit normals) compares as no crease.
        if (!(la > 0 && lb > 0 && dot < cos_t * std::sqrt(la * lb))) continue;
        // Thin the span-wide band to the adjacent pair where the turn peaks; both pixels of
        // that pair carry the line (the crease lies between them), so a mirrored or
        // transposed G-buffer gives exactly the mirrored or transposed line.
        auto peak = [&](int px, int py) {  // pair (px, px + dx): is its turn a local maximum?
          const double t = turn(px, py, dx, dy);
          return t > 0 && t >= turn(px - dx, py - dy, dx, dy) && t >= turn(px + dx, py + dy, dx, dy);
        };
        if (peak(x, y) || peak(x - dx, y - dy)) out.data[p] = 1.f;
      }
    });
  }
  return {};
}

}  // namespace inkwell::filters::detail
