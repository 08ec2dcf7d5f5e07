// Borders of open surfaces: a silhouette pixel whose object continues beyond the
// jump (same object id on a farther 4-neighbour: the surface self-occludes) while
// the nearer surface faces the camera. A smooth object turning away has N.V -> 0 at
// its contour; a surface that simply ends (a tube's rim) does not.
#include "band_filter.h"
#include "ink_internal.h"

#include <cmath>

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
        same_object_behind = object_id.data[j] == object_id.data[i] && depth.data[j] > depth.data[i] * 1.0001f;
      }
      if (!same_object_behind) return;
      const double vx = (x + 0.5 - k.cx) / k.fx, vy = -(y + 0.5 - k.cy) / k.fy, vz = -1.0;
      const float* n = &normal.data[i * 3];
      const double len_n = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
      const double len_v = std::sqrt(vx * vx + vy * vy + vz * vz);
      if (!(len_n > 0)) return;
      const double ndotv = std::fabs(n[0] * vx + n[1] * vy + n[2] * vz) / (len_n * len_v);
      if (ndotv >= facing) {
        border.data[i] = 1;
        silhouette.data[i] = 0;
      }
    });
  });
  return border;
}

}  // namespace inkwell::filters::detail
