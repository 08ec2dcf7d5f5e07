// Borders of open surfaces: a silhouette pixel whose object continues beyond the
// jump (same object id on a 4-neighbour across a jump, not merely farther along a receding
// face: ink_continues_behind) while the nearer surface faces the camera. A smooth object
// turning away has N.V -> 0 at its contour; a surface that simply ends (a tube's rim) does not.
#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"

namespace inkwell::filters::detail {

Mask split_borders(Mask& silhouette, const PlaneF& normal, const PlaneF& object_id, const PlaneF& depth,
                   const Mask& valid, const gbuffer::Intrinsics& k, float facing) {
  const int w = silhouette.width, h = silhouette.height;
  Mask border(w, h, 1, 0);
  for_each_row(h, [&](int y) {
    // Clearing pixel x (below) does not change what later pixels read: only their own bit.
    for_each_nonzero(silhouette.row(y), w, [&](int x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      bool same_object_behind = false;
      const int dx[4] = {-1, 1, 0, 0};
      const int dy[4] = {0, 0, -1, 1};
      // A pixel that is on the image, valid and of this pixel's object.
      auto same_object = [&](int qx, int qy, size_t& q) {
        if (qx < 0 || qy < 0 || qx >= w || qy >= h) return false;
        q = static_cast<size_t>(qy) * w + qx;
        return valid.data[q] != 0 && object_id.data[q] == object_id.data[i];
      };
      for (int n = 0; n < 4 && !same_object_behind; ++n) {
        size_t j = 0, before = 0, beyond = 0;
        if (!same_object(x + dx[n], y + dy[n], j)) continue;
        const bool before_same = same_object(x - dx[n], y - dy[n], before);
        const bool beyond_same = same_object(x + 2 * dx[n], y + 2 * dy[n], beyond);
        same_object_behind = rules::ink_continues_behind(
            object_id.data[i], depth.data[i], object_id.data[j], depth.data[j], before_same,
            before_same ? depth.data[before] : 0.0f, beyond_same, beyond_same ? depth.data[beyond] : 0.0f);
      }
      if (!same_object_behind) return;
      const float* n = &normal.data[i * 3];
      if (rules::ink_faces_camera(n[0], n[1], n[2], rules::ink_view_ray_x(x, k.cx, k.fx),
                                  rules::ink_view_ray_y(y, k.cy, k.fy), -1.0, facing)) {
        border.data[i] = 1;
        silhouette.data[i] = 0;
      }
    });
  });
  return border;
}

}  // namespace inkwell::filters::detail
