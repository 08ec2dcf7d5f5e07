// Toon pass cases that more than one test folder runs (tests/toon_gl, tests/stability). Needs
// inkwell::gl: only GL test targets include it.
#pragma once

#include <inkwell/gl/toon_pass.h>
#include <inkwell/toon/shading.h>
#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace inkwell::test {

/// render_toon on the test context, which must succeed; an empty result without a context
/// (test_context reports that as a failure).
inline gl::ToonResult render_toon_here(const scene::Scene& s, const gbuffer::Camera& cam, const gl::ToonPassParams& p) {
  gl::ToonResult r;
  gl::Context* ctx = test_context();
  if (!ctx) return r;
  const Status st = gl::render_toon(*ctx, s, cam, p, r);
  EXPECT_TRUE(st.ok()) << st.message();
  return r;
}

/// N.L at its extremes and at the cel thresholds: a grey quad facing the camera fills a 16x12
/// image; every corner normal is (0, 0, 1), so N.L = L.z for light_with_ndotl(lz).
struct NdotLCase {
  toon::Rgb kd{0.5f, 0.5f, 0.5f};
  scene::Scene scene;
  gbuffer::Camera cam = simple_camera(16, 12, 10);
  gl::ToonPassParams params;  // cel: dark_below 0.3, highlight_at 0.8, a coloured highlight
  std::vector<float> ndotl;   // -1, 0, 1, dark_below, highlight_at
  NdotLCase() : scene(scene_of({quad(-20, 20, -20, 20, -4)})) {
    scene.materials = {{"grey", 1, {kd[0], kd[1], kd[2], 1.f}}};
    params.cel.dark_below = 0.3f;
    params.cel.highlight_at = 0.8f;
    params.cel.highlight = {1.f, 0.9f, 0.7f};
    ndotl = {-1.f, 0.f, 1.f, params.cel.dark_below, params.cel.highlight_at};
  }
};

/// The unit light (sqrt(1 - lz^2), 0, lz): N.L = lz on a normal (0, 0, 1).
inline std::array<double, 3> light_with_ndotl(float lz) {
  return {std::sqrt(std::max(0.0, 1.0 - double(lz) * lz)), 0, double(lz)};
}

}  // namespace inkwell::test
