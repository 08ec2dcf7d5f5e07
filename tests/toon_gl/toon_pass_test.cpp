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
      const double ndl = p.per_vertex_light ? ref.n_dot_l : ref.n_dot_l_fragment;
      if (p.shading == gl::ToonShading::Cel &&
          (std::abs(ndl - p.cel.dark_below) < 1e-5 || (p.cel.tones >= 3 && std::abs(ndl - p.cel.highlight_at) < 1e-5))) {
        ++out.near_threshold;
        continue;
      }
      const auto& m = s.materials[ref.material - 1].base_color;
      const toon::Rgb kd{m[0], m[1], m[2]};
      const toon::Rgb c = p.shading == gl::ToonShading::Cel
                              ? toon::cel_shade(float(ndl), kd, p.cel)
                              : toon::gooch_shade(float(ndl), float(ref.n_dot_h), kd, p.gooch);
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
  for (bool per_vertex : {false, true}) {
    for (int tones : {1, 2, 3}) {
      gl::ToonPassParams p = params(gl::ToonShading::Cel);
      p.cel.tones = tones;
      p.cel.dark_below = 0.25f;
      p.cel.highlight_at = 0.9f;
      p.per_vertex_light = per_vertex;
      const gl::ToonResult r = render(s, cam, p);
      ASSERT_FALSE(r.color.empty());
      report(("cel, " + std::to_string(tones) + " tone(s)" + (per_vertex ? ", per vertex" : "")).c_str(),
             compare(r, s, cam, p), 1e-6);
    }
  }
}

TEST(ToonPass, GoochMatchesCpuAtPixelCentres) {
  const scene::Scene s = test_scene();
  const gbuffer::Camera cam = inkwell::test::simple_camera(96, 72, 60);
  for (bool per_vertex : {false, true}) {
    for (bool highlight : {false, true}) {
      gl::ToonPassParams p = params(gl::ToonShading::Gooch);
      p.gooch.highlight = highlight;
      p.gooch.shininess = 16;
      p.per_vertex_light = per_vertex;
      const gl::ToonResult r = render(s, cam, p);
      ASSERT_FALSE(r.color.empty());
      // The ramp lookup is exact linear interpolation only to the texture unit's filtering
      // precision; the highlight's pow amplifies float rounding of N.H (16 x rel. error).
      report((std::string(highlight ? "gooch + highlight" : "gooch") + (per_vertex ? ", per vertex" : "")).c_str(),
             compare(r, s, cam, p), highlight ? 2e-4 : 2e-5);
    }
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

// Per-fragment N.L against the lecture's per-vertex N.L on a coarse smooth sphere (12 x 6
// quads), 2-tone cel, against the exact bands of the true sphere it stands for (the analytic
// normal where the pixel's ray meets the sphere of the same centre and radius). Printed: the
// share of sphere pixels in the wrong band, how far (px) the farthest wrong pixel is from the
// exact band edge, and the draw time of each. The mesh's own facets put both a little off; the
// per-vertex bands also follow the triangles.
TEST(ToonPass, PerFragmentBandEdgesFollowTheLight) {
  const Vec3d c{0.0, 0.0, -5.0};
  const double radius = 1.4;
  const scene::Scene s = [&] {
    scene::Scene sc = inkwell::test::scene_of({inkwell::test::uv_sphere(c, radius, 12, 6, true, 1, 1)});
    sc.materials = {{"sphere", 1, {0.8f, 0.3f, 0.2f, 1.f}}};
    return sc;
  }();
  const gbuffer::Camera cam = inkwell::test::simple_camera(320, 240, 400);
  const float dark_below = 0.5f;
  // Exact band per pixel: 1 light, 0 dark; -1 where the ray misses the true sphere or meets it
  // within 75 deg of grazing (|N.V| < 0.26), where the 12-sided outline of the mesh, not its
  // shading, decides what is drawn.
  std::vector<int> exact(size_t(cam.width) * cam.height, -1);
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const Vec3d d = inkwell::test::unit(inkwell::test::pixel_ray(cam, x, y));
      const double b = inkwell::test::dot(d, c), disc = b * b - inkwell::test::dot(c, c) + radius * radius;
      if (disc < 0) continue;
      const double t = b - std::sqrt(disc);
      const Vec3d n = inkwell::test::unit({d[0] * t - c[0], d[1] * t - c[1], d[2] * t - c[2]});
      if (-inkwell::test::dot(n, d) < 0.26) continue;
      exact[size_t(y) * cam.width + x] = inkwell::test::dot(n, kLight) >= dark_below ? 1 : 0;
    }
  }
  // The exact band edge: pixels whose exact band differs from a 4-neighbour's.
  std::vector<std::pair<int, int>> edge;
  for (int y = 1; y + 1 < cam.height; ++y) {
    for (int x = 1; x + 1 < cam.width; ++x) {
      const int e = exact[size_t(y) * cam.width + x];
      if (e < 0) continue;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
        const int f = exact[size_t(y + dy) * cam.width + x + dx];
        if (f >= 0 && f != e) edge.emplace_back(x, y);
      }
    }
  }
  ASSERT_GT(edge.size(), 50u);
  double wrong_share[2] = {}, farthest[2] = {};
  for (bool per_vertex : {false, true}) {
    gl::ToonPassParams p = params(gl::ToonShading::Cel);
    p.cel.tones = 2;
    p.cel.dark_below = dark_below;
    p.per_vertex_light = per_vertex;
    gl::ToonResult r;
    gl::ToonPassTimings t;
    gl::Context* ctx = inkwell::test::test_context();
    if (!ctx) GTEST_SKIP() << "no OpenGL context";
    ASSERT_TRUE(gl::render_toon(*ctx, s, cam, p, r).ok());  // warm-up: programs, targets
    std::vector<double> draws;  // median of 5 draws: llvmpipe's time is noisy
    for (int k = 0; k < 5; ++k) {
      ASSERT_TRUE(gl::render_toon(*ctx, s, cam, p, r, &t).ok());
      draws.push_back(t.draw_ms);
    }
    std::sort(draws.begin(), draws.end());
    const toon::Rgb kd{0.8f, 0.3f, 0.2f};
    const toon::Rgb light = toon::cel_shade(1.0f, kd, p.cel);
    size_t sphere = 0, wrong = 0;
    for (int y = 0; y < cam.height; ++y) {
      for (int x = 0; x < cam.width; ++x) {
        const int e = exact[size_t(y) * cam.width + x];
        if (e < 0 || !r.gbuffer.valid.at(x, y)) continue;
        ++sphere;
        const int band = std::abs(r.color.at(x, y, 0) - light[0]) < 1e-4f ? 1 : 0;
        if (band == e) continue;
        ++wrong;
        double best = 1e300;
        for (const auto& [ex, ey] : edge) best = std::min(best, std::hypot(double(ex - x), double(ey - y)));
        farthest[per_vertex] = std::max(farthest[per_vertex], best);
      }
    }
    wrong_share[per_vertex] = double(wrong) / double(sphere);
    std::printf("[toon bands] %-10s %zu of %zu sphere px in the wrong band (%.2f %%), farthest %.1f px from the "
                "exact edge; draw %.2f ms\n",
                per_vertex ? "per vertex" : "per pixel", wrong, sphere, 100 * wrong_share[per_vertex],
                farthest[per_vertex], draws[2]);
  }
  // Measured: per pixel 1.47 % and 14.9 px, per vertex 3.76 % and 17.0 px. The interpolated
  // normal of 12 x 6 quads is itself off the true normal, so per pixel is not exact either.
  EXPECT_LT(wrong_share[0], 0.6 * wrong_share[1]);
  EXPECT_LE(farthest[0], farthest[1]);
}
