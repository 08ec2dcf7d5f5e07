// Borders of open surfaces: a silhouette pixel whose object continues beyond the
// jump (same object id on a 4-neighbour across a jump, not merely farther along a receding
// face: ink_continues_behind) while the nearer surface faces the camera. A smooth object
// turning away has N.V -> 0 at its contour; a surface that simply ends (a tube's rim) does not.
// Or, next to the background, a plane that ends: flat depth and normal up to the pixel, seen at
// a grazing angle (ink_rim_depth_flat, ink_rim_normal_flat: a ground plane's far rim).
#include "band_filter.h"
#include "ink_internal.h"
#include "ink_rules.h"

#include <algorithm>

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
      const float* n = &normal.data[i * 3];
      const double vx = rules::ink_view_ray_x(x, k.cx, k.fx), vy = rules::ink_view_ray_y(y, k.cy, k.fy);
      bool is_border = same_object_behind && rules::ink_faces_camera(n[0], n[1], n[2], vx, vy, -1.0, facing);
      // A plane's rim: a background 4-neighbour, three same-object pixels inward, flat.
      for (int d = 0; d < 4 && !same_object_behind && !is_border; ++d) {
        const int qx = x + dx[d], qy = y + dy[d];
        if (qx < 0 || qy < 0 || qx >= w || qy >= h || valid.data[static_cast<size_t>(qy) * w + qx] != 0) continue;
        size_t a = 0, b = 0, c = 0;
        if (!same_object(x - dx[d], y - dy[d], a) || !same_object(x - 2 * dx[d], y - 2 * dy[d], b) ||
            !same_object(x - 3 * dx[d], y - 3 * dy[d], c))
          continue;
        const float* nc = &normal.data[c * 3];
        is_border = rules::ink_rim_depth_flat(depth.data[i], depth.data[a], depth.data[b], depth.data[c]) &&
                    rules::ink_rim_normal_flat(n[0], n[1], n[2], nc[0], nc[1], nc[2]) &&
                    !rules::ink_faces_camera(n[0], n[1], n[2], vx, vy, -1.0, rules::kInkRimMaxFacing);
      }
      if (is_border) {
        border.data[i] = 1;
        silhouette.data[i] = 0;
      }
    });
  });
  return border;
}

void vote_borders(Mask& silhouette, Mask& border) {
  if (silhouette.empty() || border.empty()) return;
  const int w = silhouette.width, h = silhouette.height, r = rules::kInkVoteRadius;
  const Mask sil0 = silhouette, bor0 = border;  // the votes, as cast before any pixel changed
  for_each_row(h, [&](int y) {
    const std::uint8_t* s_row = sil0.row(y);
    const std::uint8_t* b_row = bor0.row(y);
    for (int x = 0; x < w; ++x) {
      if (!s_row[x] && !b_row[x]) continue;
      int ns = 0, nb = 0;
      for (int qy = std::max(0, y - r); qy <= std::min(h - 1, y + r); ++qy) {
        const std::uint8_t* sq = sil0.row(qy);
        const std::uint8_t* bq = bor0.row(qy);
        for (int qx = std::max(0, x - r); qx <= std::min(w - 1, x + r); ++qx) {
          ns += sq[qx];
          nb += bq[qx];
        }
      }
      const bool is_border = rules::ink_vote_border(ns, nb);
      const size_t i = static_cast<size_t>(y) * w + x;
      border.data[i] = is_border ? 1 : 0;
      silhouette.data[i] = is_border ? 0 : 1;
    }
  });
}

}  // namespace inkwell::filters::detail
