// The 17x9 hard G-buffer that whole graphs run on (tests/stability: the compositor cases and the
// graph fuzz): a raised square (depth 2, +z normals, object 2, material 3) on a wall at depth 4
// whose right half turns to +x, a background column (depth 1e10), and NaN and Inf in every
// plane, as a renderer might write them: not finalized.
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/plane.h>

#include <limits>

namespace inkwell::test {

/// The hard G-buffer with `color` (17x9x4, the caller's beauty) as its colour plane, poisoned too.
inline gbuffer::GBuffer hard_wall_gbuffer(PlaneF color) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const int w = 17, h = 9;
  gbuffer::GBuffer gb;
  gb.width = w, gb.height = h;
  PlaneF normal(w, h, 3, 0.f), depth(w, h, 1, 4.f), obj(w, h, 1, 1.f), mat(w, h, 1, 1.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      normal.at(x, y, x < w / 2 ? 2 : 0) = 1.f;
      if (x >= 4 && x < 12 && y >= 2 && y < 7) {
        depth.at(x, y) = 2.f, obj.at(x, y) = 2.f, mat.at(x, y) = 3.f;
        normal.at(x, y, 0) = 0.f, normal.at(x, y, 2) = 1.f;
      }
    }
  for (int y = 0; y < h; ++y) depth.at(w - 1, y) = 1e10f;  // background column
  depth.at(0, 0) = kNaN, depth.at(1, 0) = kInf, depth.at(2, 0) = -kInf;
  normal.at(5, 3, 1) = kNaN, normal.at(6, 3, 0) = kInf;
  color.at(7, 4, 2) = kNaN, color.at(8, 4, 3) = kInf;
  obj.at(3, 8) = kNaN, mat.at(4, 8) = kInf;
  gb.planes[gbuffer::kColor] = std::move(color);
  gb.planes[gbuffer::kNormal] = std::move(normal);
  gb.planes[gbuffer::kDepth] = std::move(depth);
  gb.planes[gbuffer::kObjectId] = std::move(obj);
  gb.planes[gbuffer::kMaterialId] = std::move(mat);
  return gb;
}

}  // namespace inkwell::test
