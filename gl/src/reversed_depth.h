// Reversed float depth for the passes that let the rasteriser compute window depth (silhouettes,
// fur), private to inkwell_gl: window depth = n / d for planar depth d, GL_GREATER wins, clear 0.
#pragma once

#include "gbuffer_pass_internal.h"

#include <inkwell/scene/scene.h>

namespace inkwell::gl::detail {

// The projection's near plane: the camera's, or half the nearest corner's depth when every
// corner is farther than twice that. Window depth is n / d, and GL computes it as
// (z_ndc + 1) / 2 with an absolute float error ~3e-8: a larger n keeps far scenes (the `far`
// scene sits 2000-60000 units out with near 0.1) well above that error. Nothing is clipped
// that the camera would draw, since no corner lies in front of 2 n.
inline double depth_near(const gbuffer::Camera& cam, double min_depth) {
  return min_depth > 2 * cam.near_clip && min_depth < 1e300 ? 0.5 * min_depth : cam.near_clip;
}

// detail::projection's x and y (row 0 on top) with a reversed depth row: z_clip = 2n - d, so
// window depth = n / d (1 at the near plane, toward 0 far away) and no far plane. Row-major.
inline void reversed_projection(const gbuffer::Camera& cam, double n, GLfloat out[16]) {
  Mat4 p = projection(cam);
  p[2] = {0, 0, 1, 2 * n};
  for (int i = 0; i < 16; ++i) out[i] = static_cast<GLfloat>(p[i / 4][i % 4]);
}

}  // namespace inkwell::gl::detail
