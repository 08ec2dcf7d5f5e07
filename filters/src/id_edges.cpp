// Material and object lines: an id change between 4-neighbours (ids are labels, so
// they are compared, never filtered); the nearer pixel of the pair carries the line.
#include "ink_internal.h"

namespace inkwell::filters::detail {

PlaneF id_changes(const PlaneF& ids, const PlaneF* depth, const Mask& valid) {
  const int w = ids.width, h = ids.height;
  PlaneF out(w, h, 1, 0.f);
  auto mark_pair = [&](size_t i, size_t j) {
    if (!valid.data[i] || !valid.data[j] || ids.data[i] == ids.data[j]) return;
    const bool i_nearer = !depth || depth->data[i] <= depth->data[j];
    out.data[i_nearer ? i : j] = 1.f;
  };
  // Rows are independent for horizontal pairs; vertical pairs write row y or y+1, so run serially.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (x + 1 < w) mark_pair(i, i + 1);
      if (y + 1 < h) mark_pair(i, i + w);
    }
  }
  return out;
}

}  // namespace inkwell::filters::detail
