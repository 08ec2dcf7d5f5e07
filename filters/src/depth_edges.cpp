// Depth discontinuities: a relative jump, so the same step reads the same at 1 m and at 1 km.
#include "ink_internal.h"

#include <inkwell/filters/sobel.h>

#include <cmath>

namespace inkwell::filters::detail {

Status depth_edges(const PlaneF& depth, const Mask& valid, const Mask& footprint, KernelKind kind, float threshold,
                   PlaneF& out) {
  const int w = depth.width, h = depth.height;
  // Background depth is arbitrary (1e10, 1e30, ...): replace it by 0 so it never meets float
  // arithmetic. Pixels it would have touched are outside `footprint` and masked anyway.
  PlaneF d(w, h, 1, 0.f);
  for (size_t i = 0; i < d.data.size(); ++i) d.data[i] = valid.data[i] ? depth.data[i] : 0.f;

  PlaneF gx, gy;
  SobelParams sp;
  sp.kind = kind;
  sp.normalize = true;
  INKWELL_TRY(sobel(d, gx, gy, sp).with_context("depth"));

  out = PlaneF(w, h, 1, 0.f);
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const double z = d.data[i];
      // Depth <= 0 on a surface (behind the camera plane, or a renderer's "unknown") has no
      // relative scale: no depth edge there. The background boundary still draws silhouettes.
      if (!footprint.data[i] || !(z > 0)) continue;
      const double g = std::hypot(static_cast<double>(gx.data[i]), static_cast<double>(gy.data[i]));
      out.data[i] = g / z > threshold ? 1.f : 0.f;
    }
  });
  return {};
}

}  // namespace inkwell::filters::detail
