// Depth jumps from the second difference of 1/z: zero on every plane (1/z is affine in
// screen space under perspective), relative (divided by 1/z), and signed so that only
// the nearer pixel of a jump fires: a one-pixel line on the occluding side.
#include "ink_internal.h"

#include <inkwell/filters/sobel.h>

#include <algorithm>
#include <cmath>

namespace inkwell::filters::detail {

Status depth_jumps(const PlaneF& depth, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                   float depth_rel, PlaneF& out) {
  const int w = depth.width, h = depth.height;
  // 1/z of surfaces only; background (1e10, 1e30, ...) and depth <= 0 become 0 and are
  // outside `footprint` anyway, so they never reach a tested pixel.
  PlaneF inv(w, h, 1, 0.f);
  for (size_t i = 0; i < inv.data.size(); ++i)
    if (valid.data[i] && depth.data[i] > 0) inv.data[i] = 1.0f / depth.data[i];

  std::vector<float> smooth = k.smoothing;
  float sum = 0;
  for (float s : smooth) sum += s;
  for (float& s : smooth) s /= sum;  // D2 reads b - a across a step from a to b
  PlaneF dxx, dyy;
  INKWELL_TRY(separable_filter(inv, k.second, smooth, dxx).with_context("depth"));
  INKWELL_TRY(separable_filter(inv, smooth, k.second, dyy).with_context("depth"));

  // Thin to the jump itself: a wide kernel (Sobel 5) reads the jump on two pixels of the near
  // side; the one touching it has the larger central difference |1/z(x+1) - 1/z(x-1)|. A pixel is
  // dropped only when a firing neighbour along the axis is larger by a clear relative margin, so
  // float rounding (depths scaled by 1000, say) cannot flip a near-tie.
  auto central = [&](int x, int y, int dx, int dy) {
    const int x0 = std::clamp(x - dx, 0, w - 1), x1 = std::clamp(x + dx, 0, w - 1);
    const int y0 = std::clamp(y - dy, 0, h - 1), y1 = std::clamp(y + dy, 0, h - 1);
    return std::fabs(inv.at(x1, y1) - inv.at(x0, y0));
  };
  const int r = k.radius();
  // On the near side of a jump, inside the tested area (D2 < 0 by a margin; within r of the image edge the
  // replicated border makes D2 of a plane non-zero, so there is no test along that axis).
  auto near_side = [&](const PlaneF& d2, int x, int y, int dx) {
    const size_t i = static_cast<size_t>(y) * w + x;
    const int pos = dx ? x : y, len = dx ? w : h;
    // A 0.1 % kink, not merely D2 < 0: on planes D2 is 0 up to float rounding (~1e-7 relative),
    // whose sign must not decide anything (mirroring or scaling the image would flip it).
    return footprint.data[i] && inv.data[i] > 0 && pos >= r && pos < len - r && d2.data[i] < -1e-3f * inv.data[i];
  };
  // Kept: past the threshold, and no near-side neighbour along the axis has a clearly larger
  // central difference. The neighbour test does not depend on depth_rel, so raising the
  // threshold can only remove pixels (monotonic).
  auto kept = [&](const PlaneF& d2, int x, int y, int dx, int dy) {
    const size_t i = static_cast<size_t>(y) * w + x;
    if (!near_side(d2, x, y, dx) || !(d2.data[i] < -depth_rel * inv.data[i])) return false;
    const float mine = central(x, y, dx, dy) * 1.01f;
    for (int s = -1; s <= 1; s += 2) {
      const int nx = x + s * dx, ny = y + s * dy;
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      if (near_side(d2, nx, ny, dx) && central(nx, ny, dx, dy) > mine) return false;
    }
    return true;
  };
  out = PlaneF(w, h, 1, 0.f);
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const bool along_x = kept(dxx, x, y, 1, 0);
      const bool along_y = kept(dyy, x, y, 0, 1);
      out.data[i] = (along_x || along_y) ? 1.f : 0.f;
    }
  });
  return {};
}

}  // namespace inkwell::filters::detail
