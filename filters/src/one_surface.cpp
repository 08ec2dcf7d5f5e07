// Lines that belong to one surface or one object (ink_rules.glsl: "on one surface"): a crease
// within the crease footprint of a depth jump or beside another object, and a material line
// beside another object, are dropped.
#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"

#include <cstdint>

namespace inkwell::filters::detail {

namespace {
// o[x] = !m[x], a plain function (vectorises; see valid_masks.cpp).
void invert_row(const std::uint8_t* m, int n, std::uint8_t* o) {
  for (int x = 0; x < n; ++x) o[x] = m[x] == 0;
}

// A valid 4-neighbour (inside the image) of (x, y) has another object id.
bool beside_other_object(const PlaneF& object_id, const Mask& valid, int x, int y) {
  const int w = object_id.width, h = object_id.height;
  const size_t i = static_cast<size_t>(y) * w + x;
  const int nx[4] = {x - 1, x + 1, x, x};
  const int ny[4] = {y, y, y - 1, y + 1};
  int other = 0;
  for (int n = 0; n < 4; ++n) {
    if (nx[n] < 0 || ny[n] < 0 || nx[n] >= w || ny[n] >= h) continue;
    const size_t j = static_cast<size_t>(ny[n]) * w + nx[n];
    other |= rules::ink_ids_differ(1, valid.data[j] != 0, object_id.data[i], object_id.data[j]);
  }
  return other != 0;
}
}  // namespace

void keep_creases_on_one_surface(Mask& crease, const Mask* jumps, const PlaneF* object_id, const Mask& valid,
                                 int footprint_px) {
  const int w = crease.width, h = crease.height;
  // Near a jump: the dilation of the jump lines by the footprint, as the erosion of the rest.
  Mask far_from_jumps;
  if (jumps) {
    Mask no_jump(w, h);
    for_each_row(h, [&](int y) { invert_row(jumps->row(y), w, no_jump.row(y)); });
    far_from_jumps = erode_box(no_jump, footprint_px);
  }
  for_each_row(h, [&](int y) {
    for_each_nonzero(crease.row(y), w, [&](int x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const bool jump = jumps && far_from_jumps.data[i] == 0;
      const bool other_object = object_id && beside_other_object(*object_id, valid, x, y);
      if (!rules::ink_crease_on_one_surface(jump, other_object)) crease.data[i] = 0;
    });
  });
}

void keep_materials_within_objects(Mask& material, const PlaneF& object_id, const Mask& valid) {
  for_each_row(material.height, [&](int y) {
    for_each_nonzero(material.row(y), material.width, [&](int x) {
      if (!rules::ink_material_within_object(beside_other_object(object_id, valid, x, y)))
        material.data[static_cast<size_t>(y) * material.width + x] = 0;
    });
  });
}

}  // namespace inkwell::filters::detail
