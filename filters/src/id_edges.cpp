// Material and object lines: an id change between 4-neighbours (ids are labels, so
// they are compared, never filtered); the nearer pixel of the pair carries the line.
#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"
#include "vector_isa_dispatch.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace inkwell::filters::detail {

namespace {

// One row of id lines. Pair (i, j), j the right or lower neighbour, marks i when depth[i] <=
// depth[j] (or without depth), else j; each pixel gathers its four pairs. A neighbour outside the
// image is the pixel itself, whose id equals its own: no pair. Branch-free, so that it vectorises.
// `up`/`down` (ids, validity, depth) are the rows above and below, or this row at the image edge.
// Validity comes as int32 lanes: GCC 12 does not vectorise byte lanes mixed with float compares.
struct IdRows {
  const float* id;
  const std::int32_t* valid;
  const float* depth;  // nullptr: no depth, the first pixel of a pair is taken as nearer
};

template <bool kDepth>
INKWELL_ALWAYS_INLINE void id_row(IdRows up, IdRows mid, IdRows down, int w, std::int32_t* out) {
  // int, not bool, throughout: byte-sized bools keep GCC 12 from vectorising the float compares.
  auto nearer = [](const IdRows& a, int i, const IdRows& b, int j) -> int {
    return kDepth ? rules::ink_first_is_nearer(a.depth[i], b.depth[j]) : 1;
  };
  auto differ = [](const IdRows& a, int i, const IdRows& b, int j) -> int {
    return rules::ink_ids_differ(a.valid[i], b.valid[j], a.id[i], b.id[j]);
  };
  auto at = [&](int x, int left, int right) {
    const int line = (differ(mid, x, mid, right) & nearer(mid, x, mid, right)) |
                     (differ(mid, left, mid, x) & (nearer(mid, left, mid, x) ^ 1)) |
                     (differ(mid, x, down, x) & nearer(mid, x, down, x)) |
                     (differ(up, x, mid, x) & (nearer(up, x, mid, x) ^ 1));
    return line;
  };
  if (w == 1) {
    out[0] = at(0, 0, 0);
    return;
  }
  out[0] = at(0, 0, 1);
  for (int x = 1; x < w - 1; ++x) out[x] = at(x, x - 1, x + 1);
  out[w - 1] = at(w - 1, w - 2, w - 1);
}

// One row of id lines as bytes, through int32 lanes (line: w of scratch).
INKWELL_ALWAYS_INLINE void id_row_bytes(IdRows up, IdRows mid, IdRows down, int w, std::int32_t* line,
                                        std::uint8_t* out) {
  if (mid.depth) id_row<true>(up, mid, down, w, line);
  else id_row<false>(up, mid, down, w, line);
  for (int x = 0; x < w; ++x) out[x] = static_cast<std::uint8_t>(line[x]);
}
INKWELL_VECTOR_DISPATCH(void, id_row_on_isa, id_row_bytes,
                        (IdRows up, IdRows mid, IdRows down, int w, std::int32_t* line, std::uint8_t* out),
                        (up, mid, down, w, line, out))

// o[x] = v[x] != 0 (a plain function: the stores could alias a width read through a closure).
void to_lanes(const std::uint8_t* v, int w, std::int32_t* o) {
  for (int x = 0; x < w; ++x) o[x] = v[x] != 0 ? 1 : 0;
}

}  // namespace

Mask id_changes(const PlaneF& ids, const PlaneF* depth, const Mask& valid) {
  const int w = ids.width, h = ids.height;
  Mask out(w, h, 1);
  for_each_band(h, kBandRows, [&](int, int y0, int y1) {
    // Validity of rows [y0 - 1, y1 + 1) as int32, clamped to the image.
    const int v0 = std::max(0, y0 - 1), v1 = std::min(h, y1 + 1);
    std::int32_t* lanes = scratch<std::int32_t>(0, static_cast<size_t>(v1 - v0) * w);
    std::int32_t* line = scratch<std::int32_t>(1, static_cast<size_t>(w));
    for (int y = v0; y < v1; ++y) to_lanes(valid.row(y), w, &lanes[static_cast<size_t>(y - v0) * w]);
    auto rows = [&](int yy) {
      return IdRows{ids.row(yy), &lanes[static_cast<size_t>(yy - v0) * w], depth ? depth->row(yy) : nullptr};
    };
    for (int y = y0; y < y1; ++y) {
      const IdRows up = rows(y > 0 ? y - 1 : y), mid = rows(y), down = rows(y + 1 < h ? y + 1 : y);
      id_row_on_isa(up, mid, down, w, line, out.row(y));
    }
  });
  return out;
}

}  // namespace inkwell::filters::detail
