// Creases: the change of the normal across the kernel, compared as a chord length
// (a unit-normal step of angle t gives |delta n| = 2 sin(t / 2)), so no acos is needed.
#include "ink_internal.h"

#include <inkwell/filters/sobel.h>

#include <cmath>

namespace inkwell::filters::detail {

Status normal_edges(const PlaneF& normal, const Mask& valid, const Mask& footprint, KernelKind kind,
                    float crease_deg, PlaneF& out) {
  const int w = normal.width, h = normal.height, c = normal.channels;
  // Background normals ((0,0,0) or partial AA averages) never enter the filter.
  PlaneF n(w, h, c, 0.f);
  for (size_t p = 0; p < n.pixel_count(); ++p)
    if (valid.data[p])
      for (int k = 0; k < c; ++k) n.data[p * c + k] = normal.data[p * c + k];

  PlaneF gx, gy;
  SobelParams sp;
  sp.kind = kind;
  sp.normalize = true;
  INKWELL_TRY(sobel(n, gx, gy, sp).with_context("normal"));

  const double kPi = 3.14159265358979323846;
  const double chord = 2 * std::sin(static_cast<double>(crease_deg) * kPi / 360);
  out = PlaneF(w, h, 1, 0.f);
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      if (!footprint.data[p]) continue;
      double sum = 0;
      for (int k = 0; k < c; ++k) {
        const double a = gx.data[p * c + k], b = gy.data[p * c + k];
        sum += a * a + b * b;
      }
      out.data[p] = std::sqrt(sum) > chord ? 1.f : 0.f;
    }
  });
  return {};
}

}  // namespace inkwell::filters::detail
