// Validity masks for detect_ink: box erosion (kernel footprint) and the
// background boundary line.
#include "ink_internal.h"

#include <algorithm>
#include <cstdint>

namespace inkwell::filters::detail {

Mask erode_box(const Mask& valid, int radius) {
  const int w = valid.width, h = valid.height;
  // Separable: the min over a box is the min over columns of the min over rows.
  Mask rows(w, h), out(w, h);
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t m = 1;
      for (int i = std::max(0, x - radius); i <= std::min(w - 1, x + radius); ++i) m = std::min(m, valid.at(i, y));
      rows.at(x, y) = m;
    }
  });
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t m = 1;
      for (int j = std::max(0, y - radius); j <= std::min(h - 1, y + radius); ++j) m = std::min(m, rows.at(x, j));
      out.at(x, y) = m;
    }
  });
  return out;
}

PlaneF background_boundary(const Mask& valid) {
  const int w = valid.width, h = valid.height;
  PlaneF out(w, h, 1, 0.f);
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      if (!valid.at(x, y)) continue;
      bool touches_background = false;
      // Neighbours outside the image are not background: the image border is not a silhouette.
      for (int j = std::max(0, y - 1); j <= std::min(h - 1, y + 1) && !touches_background; ++j)
        for (int i = std::max(0, x - 1); i <= std::min(w - 1, x + 1) && !touches_background; ++i)
          touches_background = !valid.at(i, j);
      out.at(x, y) = touches_background ? 1.f : 0.f;
    }
  });
  return out;
}

}  // namespace inkwell::filters::detail
