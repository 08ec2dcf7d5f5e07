// Material and object lines: an id change between 4-neighbours (ids are labels, so
// they are compared, never filtered); the nearer pixel of the pair carries the line.
#include "ink_internal.h"

namespace inkwell::filters::detail {

PlaneF id_changes(const PlaneF& ids, const PlaneF* depth, const Mask& valid) {
  const int w = ids.width, h = ids.height;
  PlaneF out(w, h, 1);
  // Each pixel gathers its four pairs, so rows run in parallel. Pair (i, j) with j the right or
  // lower neighbour marks i when depth[i] <= depth[j] (or without depth), else j.
  auto differ = [&](size_t i, size_t j) { return valid.data[i] && valid.data[j] && ids.data[i] != ids.data[j]; };
  auto first_nearer = [&](size_t i, size_t j) { return !depth || depth->data[i] <= depth->data[j]; };
  for_each_row(h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      bool line = false;
      if (x + 1 < w && differ(i, i + 1)) line = first_nearer(i, i + 1);
      if (!line && x > 0 && differ(i - 1, i)) line = !first_nearer(i - 1, i);
      if (!line && y + 1 < h && differ(i, i + w)) line = first_nearer(i, i + w);
      if (!line && y > 0 && differ(i - w, i)) line = !first_nearer(i - w, i);
      out.data[i] = line ? 1.f : 0.f;
    }
  });
  return out;
}

}  // namespace inkwell::filters::detail
