// Validity masks for detect_ink: box erosion (kernel footprint) and the
// background boundary line.
#include "band_filter.h"
#include "ink_internal.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace inkwell::filters::detail {

namespace {
// m[x] = min(m[x], s[x]): a plain function, so that n is a local the byte stores cannot alias
// (inside a lambda it is read through the closure, and the loop would not vectorise).
void min_into(std::uint8_t* m, const std::uint8_t* s, int n) {
  for (int x = 0; x < n; ++x) m[x] = std::min(m[x], s[x]);
}
// o[x] = v[x] && !b[x], a plain function for the same reason.
void surface_not_inside(const std::uint8_t* v, const std::uint8_t* b, int n, std::uint8_t* o) {
  for (int x = 0; x < n; ++x) o[x] = (v[x] != 0) & (b[x] == 0);
}
}  // namespace

Mask erode_box(const Mask& valid, int radius) {
  const int w = valid.width, h = valid.height;
  const size_t n = static_cast<size_t>(w);
  // Separable: the min over a box is the min over columns of the min over rows. Each pass is
  // a min of shifted whole rows (vectorised); pixels outside the image count as 1, which is
  // the same as replicating the edge pixel, already inside the box. In bands of rows: the row
  // minima of a band's rows (and radius rows either side) stay in cache for the column pass.
  Mask out(w, h);
  for_each_band(h, kBandRows, [&](int, int y0, int y1) {
    const int r0 = std::max(0, y0 - radius), r1 = std::min(h, y1 + radius);
    std::uint8_t* padded = scratch<std::uint8_t>(0, n + 2 * static_cast<size_t>(radius));
    std::uint8_t* rows = scratch<std::uint8_t>(1, static_cast<size_t>(r1 - r0) * n);
    std::fill(padded, padded + radius, std::uint8_t{1});
    std::fill(padded + radius + w, padded + 2 * radius + w, std::uint8_t{1});
    for (int y = r0; y < r1; ++y) {
      std::copy(valid.row(y), valid.row(y) + w, padded + radius);
      std::uint8_t* m = rows + static_cast<size_t>(y - r0) * n;
      std::copy(padded, padded + w, m);
      for (int i = 1; i <= 2 * radius; ++i) min_into(m, padded + i, w);
    }
    for (int y = y0; y < y1; ++y) {
      std::uint8_t* m = out.row(y);
      std::fill(m, m + w, std::uint8_t{1});
      for (int j = std::max(0, y - radius); j <= std::min(h - 1, y + radius); ++j)
        min_into(m, rows + static_cast<size_t>(j - r0) * n, w);
    }
  });
  return out;
}

Mask background_boundary(const Mask& valid, const Mask& box1) {
  const int w = valid.width, h = valid.height;
  // Neighbours outside the image are not background (box1 counts them as surface): the image
  // border is not a silhouette.
  Mask out(w, h, 1);
  for_each_row(h, [&](int y) { surface_not_inside(valid.row(y), box1.row(y), w, out.row(y)); });
  return out;
}

}  // namespace inkwell::filters::detail
