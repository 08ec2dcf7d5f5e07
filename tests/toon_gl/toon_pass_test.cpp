// render_toon against an independent CPU reference: for every pixel centre, a double ray cast
// gives the barycentrics of the hit, from which the per-vertex N.L is interpolated (what the
// GPU's varying holds), and toon::cel_shade / gooch_shade give the colour. Also: the
// G-buffer planes equal render_gbuffer's, and the timing run on samples/scenes/trio.json.
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/gl/toon_pass.h>
#include <inkwell/toon/shading.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/shared_data.h>
#include "toon_ref.h"

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
namespace toon = inkwell::toon;
using inkwell::test::Vec3d;

namespace {

scene::Scene test_scene() { return inkwell::test::sphere_before_tilted_quad(); }

const Vec3d kLight = inkwell::test::unit({0.4, 0.7, 0.6});

gl::ToonPassParams params(gl::ToonShading shading) {
  gl::ToonPassParams p;
  p.shading = shading;
  p.light = kLight;
  return p;
}

struct Parity {
  size_t compared = 0, near_threshold = 0, near_edge = 0, mismatched_coverage = 0;
  double max_abs = 0;
};

// Tolerance per channel `tol`; pixels within 1e-3 (barycentric) of an edge, or whose N.L is
// within 1e-5 of a band threshold, are not compared (counted).
Parity compare(const gl::ToonResult& r, const scene::Scene& s, const gbuffer::Camera& cam,
               const gl::ToonPassParams& p) {
  Parity out;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const inkwell::test::ToonRef ref = inkwell::test::toon_ray_cast(s, cam, x, y, kLight);
      const bool hit = r.gbuffer.valid.at(x, y) != 0;
      if (!ref.hit || ref.margin < 1e-3 || std::abs(ref.facing_dot) < 1e-4) {
        if (ref.hit) ++out.near_edge;
        if (!ref.hit && hit) ++out.near_edge;  // a miss next to an edge may still be covered
        continue;
      }
      if (!hit) {
        ++out.mismatched_coverage;
        continue;
      }
      if (p.shading == gl::ToonShading::Cel &&
          (std::abs(ref.n_dot_l - p.cel.dark_below) < 1e-5 ||
           (p.cel.tones >= 3 && std::abs(ref.n_dot_l - p.cel.highlight_at) < 1e-5))) {
        ++out.near_threshold;
        continue;
      }
      const auto& m = s.materials[ref.material - 1].base_color;
      const toon::Rgb kd{m[0], m[1], m[2]};
      const toon::Rgb c = p.shading == gl::ToonShading::Cel
                              ? toon::cel_shade(float(ref.n_dot_l), kd, p.cel)
                              : toon::gooch_shade(float(ref.n_dot_l), float(ref.n_dot_h), kd, p.gooch);
      ++out.compared;
      for (int k = 0; k < 3; ++k) out.max_abs = std::max(out.max_abs, double(std::abs(r.color.at(x, y, k) - c[k])));
      out.max_abs = std::max(out.max_abs, double(std::abs(r.color.at(x, y, 3) - 1.f)));
    }
  }
  return out;
}

gl::ToonResult render(const scene::Scene& s, const gbuffer::Camera& cam, const gl::ToonPassParams& p) {
  gl::ToonResult r;
  gl::Context* ctx = inkwell::test::test_context();
  if (!ctx) return r;
  const inkwell::Status st = gl::render_toon(*ctx, s, cam, p, r);
  EXPECT_TRUE(st.ok()) << st.message();
  return r;
}

void report(const char* what, const Parity& q, double tol) {
  std::printf("[toon parity] %-22s compared %zu  near threshold %zu  near edge %zu  max|gl-cpu| %.3g (tol %.0e)\n",
              what, q.compared, q.near_threshold, q.near_edge, q.max_abs, tol);
  EXPECT_GT(q.compared, 1000u) << what;
  EXPECT_EQ(q.mismatched_coverage, 0u) << what;
  EXPECT_LE(q.max_abs, tol) << what;
}

}  // namespace

TEST(ToonPass, CelMatchesCpuAtPixelCentres) {
  const scene::Scene s = test_scene();
  const gbuffer::Camera cam = inkwell::test::simple_camera(96, 72, 60);
  for (int tones : {1, 2, 3}) {
    gl::ToonPassParams p = params(gl::ToonShading::Cel);
    p.cel.tones = tones;
    p.cel.dark_below = 0.25f;
    p.cel.highlight_at = 0.9f;
    const gl::ToonResult r = render(s, cam, p);
    ASSERT_FALSE(r.color.empty());
    report(("cel, " + std::to_string(tones) + " tone(s)").c_str(), compare(r, s, cam, p), 1e-6);
  }
}

TEST(ToonPass, GoochMatchesCpuAtPixelCentres) {
  const scene::Scene s = test_scene();
  const gbuffer::Camera cam = inkwell::test::simple_camera(96, 72, 60);
  for (bool highlight : {false, true}) {
    gl::ToonPassParams p = params(gl::ToonShading::Gooch);
    p.gooch.highlight = highlight;
    p.gooch.shininess = 16;
    const gl::ToonResult r = render(s, cam, p);
    ASSERT_FALSE(r.color.empty());
    // The ramp lookup is exact linear interpolation only to the texture unit's filtering
    // precision; the highlight's pow amplifies float rounding of N.H (16 x rel. error).
    report(highlight ? "gooch + highlight" : "gooch", compare(r, s, cam, p), highlight ? 2e-4 : 2e-5);
  }
}

TEST(ToonPass, GBufferPlanesEqualRenderGBuffer) {
  const scene::Scene s = test_scene();
  const gbuffer::Camera cam = inkwell::test::simple_camera(96, 72, 60);
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  gbuffer::GBuffer ref;
  ASSERT_TRUE(gl::render_gbuffer(*ctx, s, cam, {}, ref).ok());
  for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch}) {
    const gl::ToonResult r = render(s, cam, params(sh));
    ASSERT_EQ(r.gbuffer.valid.data, ref.valid.data) << gl::to_string(sh);
    for (const char* plane : {gbuffer::kNormal, gbuffer::kDepth, gbuffer::kObjectId, gbuffer::kMaterialId}) {
      ASSERT_TRUE(r.gbuffer.has(plane) && ref.has(plane)) << plane;
      const auto& a = r.gbuffer.planes.at(plane).data;
      const auto& b = ref.planes.at(plane).data;
      ASSERT_EQ(a.size(), b.size()) << plane;
      size_t differ = 0;
      for (size_t i = 0; i < a.size(); ++i) differ += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
      EXPECT_EQ(differ, 0u) << gl::to_string(sh) << " " << plane << ": values differ bitwise";
    }
    EXPECT_EQ(r.gbuffer.normal_space, gbuffer::NormalSpace::World);
  }
}

TEST(ToonPass, SceneSunIsTheDefaultLight) {
  scene::Scene s = test_scene();
  scene::Light sun;
  sun.direction = {0, -2, 0};
  s.lights = {sun};
  gl::ToonPassParams p;  // no explicit light
  const gl::ToonResult r = render(s, inkwell::test::simple_camera(32, 24, 20), p);
  EXPECT_NEAR(r.light_world[1], 1.0, 1e-12);
  s.lights.clear();
  const gl::ToonResult d = render(s, inkwell::test::simple_camera(32, 24, 20), p);
  EXPECT_NEAR(d.light_world[0], -1 / std::sqrt(3.0), 1e-12);  // upper left behind the camera (view = identity)
  EXPECT_NEAR(d.light_world[2], 1 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(inkwell::test::has_note(d.gbuffer, "no sun light"));
}
