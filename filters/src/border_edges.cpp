// Borders of open surfaces: a silhouette pixel whose object continues beyond the
// jump (same object id on a farther 4-neighbour: the surface self-occludes) while
// the nearer surface faces the camera. A smooth object turning away has N.V -> 0 at
// its contour; a surface that simply ends (a tube's rim) does not.
#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"

namespace inkwell::filters::detail {

Mask split_borders(Mask& silhouette, const PlaneF& normal, const PlaneF& object_id, const PlaneF& depth,
                     const gbuffer::Intrinsics& k, float facing) {
  const int w = silhouette.width, h = silhouette.height;
  Mask border(w, h, 1, 0);
  for_each_row(h, [&](int y) {
    // Clearing pixel x (below) does not change what later pixels read: only their own bit.
    for_each_nonzero(silhouette.row(y), w, [&](int x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      bool same_object_behind = false;
      const int nx[4] = {x - 1, x + 1, x, x};
      const int ny[4] = {y, y, y - 1, y + 1};
      for (int n = 0; n < 4 && !same_object_behind; ++n) {
        if (nx[n] < 0 || ny[n] < 0 || nx[n] >= w || ny[n] >= h) continue;
        const size_t j = static_cast<size_t>(ny[n]) * w + nx[n];
        same_object_behind =
            rules::ink_continues_behind(object_id.data[i], depth.data[i], object_id.data[j], depth.data[j]);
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
