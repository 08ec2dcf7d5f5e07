// render_toon's hard cases and sweeps: N.L at -1, 0, 1 and exactly at the thresholds stays in
// the band colours; no NaN for zero normals, degenerate triangles, an empty scene, a mesh
// outside the frustum; band areas monotone in dark_below; the surface-angle silhouette.
#include <inkwell/gl/toon_pass.h>
#include <inkwell/toon/shading.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/toon_cases.h>
#include "toon_ref.h"

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
namespace toon = inkwell::toon;
using inkwell::test::Vec3d;

namespace {

using inkwell::test::render_toon_here;

size_t non_finite(const gl::ToonResult& r) {
  size_t n = inkwell::test::non_finite_values(r.gbuffer);
  for (float v : r.color.data) n += std::isfinite(v) ? 0 : 1;
  return n;
}

bool same(const float* c, const toon::Rgb& e) {
  return std::abs(c[0] - e[0]) <= 1e-6f && std::abs(c[1] - e[1]) <= 1e-6f && std::abs(c[2] - e[2]) <= 1e-6f;
}

const toon::Rgb kKd{0.5f, 0.5f, 0.5f};

scene::Scene grey(scene::Scene s) {
  s.materials = {{"grey", 1, {kKd[0], kKd[1], kKd[2], 1.f}}};
  return s;
}

// Band of a cel pixel by its colour (-1: none of the three).
int band_of(const float* c, const toon::CelParams& p) {
  if (same(c, {p.dark[0] * kKd[0], p.dark[1] * kKd[1], p.dark[2] * kKd[2]})) return 0;
  if (same(c, {p.light[0] * kKd[0], p.light[1] * kKd[1], p.light[2] * kKd[2]})) return 1;
  if (same(c, p.highlight)) return 2;
  return -1;
}

}  // namespace

TEST(ToonPassStability, NdotLAtExtremesAndThresholdsStaysInBands) {
  // A camera-facing quad: every corner normal is (0, 0, 1), so N.L = L.z everywhere.
  const inkwell::test::NdotLCase c;
  const scene::Scene& s = c.scene;
  const gbuffer::Camera& cam = c.cam;
  gl::ToonPassParams p = c.params;
  for (float lz : c.ndotl) {
    p.light = inkwell::test::light_with_ndotl(lz);
    for (int tones : {1, 2, 3}) {
      p.cel.tones = tones;
      for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch}) {
        p.shading = sh;
        const gl::ToonResult r = render_toon_here(s, cam, p);
        ASSERT_EQ(non_finite(r), 0u);
        ASSERT_EQ(std::count(r.gbuffer.valid.data.begin(), r.gbuffer.valid.data.end(), 1), cam.width * cam.height);
        for (int i = 0; i < cam.width * cam.height; ++i) {
          const float* c = &r.color.data[size_t(i) * 4];
          ASSERT_EQ(c[3], 1.f);
          if (sh == gl::ToonShading::Cel) {
            const int b = band_of(c, p.cel);
            ASSERT_GE(b, tones == 1 ? 1 : 0) << "N.L " << lz << " tones " << tones;
            ASSERT_LE(b, tones == 1 ? 1 : tones - 1) << "N.L " << lz << " tones " << tones;
          } else {
            for (int k = 0; k < 3; ++k) ASSERT_GE(c[k], 0.f);
          }
        }
      }
    }
  }
}

TEST(ToonPassStability, NoNanOnHardGeometry) {
  const gbuffer::Camera cam = inkwell::test::simple_camera(48, 36, 30);
  scene::TriangleMesh zero = inkwell::test::quad(-1, 1, -1, 1, -3);
  zero.corner_normals.assign(18, 0.f);  // smooth mesh whose normals are all zero
  scene::TriangleMesh degenerate;
  degenerate.positions = {0, 0, -2, 0, 0, -2, 0, 0, -2, -1, -1, -2, 1, 1, -2, 2, 2, -2};
  degenerate.indices = {0, 1, 2, 3, 4, 5};  // a point and a collinear sliver: zero face normals
  scene::TriangleMesh behind = inkwell::test::quad(-1, 1, -1, 1, 5);  // behind the camera
  scene::TriangleMesh aside = inkwell::test::quad(50, 60, -1, 1, -3);  // left of the frustum
  const std::vector<std::pair<const char*, scene::Scene>> cases = {
      {"zero normals", inkwell::test::scene_of({zero})},
      {"degenerate", inkwell::test::scene_of({degenerate})},
      {"empty", scene::Scene{}},
      {"outside", inkwell::test::scene_of({behind, aside})}};
  for (const auto& [what, s] : cases) {
    for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch}) {
      gl::ToonPassParams p;
      p.shading = sh;
      p.gooch.highlight = true;
      p.surface_angle = 0.2f;
      const gl::ToonResult r = render_toon_here(s, cam, p);
      ASSERT_EQ(r.color.channels, 4) << what;
      EXPECT_EQ(non_finite(r), 0u) << what << " " << gl::to_string(sh);
      size_t covered = 0;
      for (size_t i = 0; i < r.gbuffer.valid.data.size(); ++i) {
        covered += r.gbuffer.valid.data[i];
        EXPECT_EQ(r.color.data[i * 4 + 3], r.gbuffer.valid.data[i] ? 1.f : 0.f) << what;
      }
      if (std::string(what) != "zero normals") {
        EXPECT_EQ(covered, 0u) << what;
      } else {
        EXPECT_GT(covered, 100u);
      }
    }
  }
}

TEST(ToonPassStability, BandAreasMonotoneInDarkBelow) {
  const scene::Scene s = grey(inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, -5}, 1.5, 32, 24, true)}));
  const gbuffer::Camera cam = inkwell::test::simple_camera(64, 64, 60);
  for (int tones : {1, 2, 3}) {
    long prev_dark = -1, prev_lit = 1L << 40;
    for (float d : {-0.6f, -0.3f, 0.f, 0.2f, 0.5f, 0.8f}) {
      gl::ToonPassParams p;
      p.light = std::array<double, 3>{-0.5, 0.6, 0.62};
      p.cel.tones = tones;
      p.cel.dark_below = d;
      p.cel.highlight_at = 0.9f;
      const gl::ToonResult r = render_toon_here(s, cam, p);
      long count[3] = {0, 0, 0};
      for (size_t i = 0; i < r.gbuffer.valid.data.size(); ++i) {
        if (!r.gbuffer.valid.data[i]) continue;
        const int b = band_of(&r.color.data[i * 4], p.cel);
        ASSERT_GE(b, 0);
        ++count[b];
      }
      std::printf("[toon sweep] tones %d dark_below %5.2f: dark %ld light %ld highlight %ld\n", tones, d, count[0],
                  count[1], count[2]);
      if (tones == 1) {
        EXPECT_EQ(count[0] + count[2], 0);
      }
      EXPECT_GE(count[0], prev_dark) << "tones " << tones << " dark_below " << d;
      EXPECT_LE(count[1] + count[2], prev_lit) << "tones " << tones << " dark_below " << d;
      prev_dark = count[0], prev_lit = count[1] + count[2];
    }
    if (tones > 1) {
      EXPECT_GT(prev_dark, 0);
    }
  }
}

TEST(ToonPassStability, SurfaceAngleMarksRimAndGrazingFaces) {
  // A smooth sphere and, to its left, a flat 6 x 3 quad turned 80 degrees about y: seen edge-on
  // enough that |V.N| lies in ~[0.06, 0.17] over the whole face (below the threshold 0.3).
  scene::Scene s = grey(inkwell::test::scene_of({inkwell::test::uv_sphere({0.8, 0, -5}, 1.2, 48, 32, true),
                                                 inkwell::test::quad(-3, 3, -1.5, 1.5, 0, 2, 1)}));
  s.meshes[1].model = inkwell::test::rigid({0, 1, 0}, -80, {-1.6, 0, -6});
  const gbuffer::Camera cam = inkwell::test::simple_camera(96, 64, 60);
  gl::ToonPassParams p;
  p.light = std::array<double, 3>{0, 0, 1};
  p.surface_angle = 0.3f;
  p.silhouette_color = {0.f, 0.f, 0.f};
  const gl::ToonResult r = render_toon_here(s, cam, p);
  const Vec3d light{0, 0, 1};
  size_t rim = 0, rim_marked = 0, inner = 0, inner_marked = 0, quad = 0, quad_marked = 0, mismatch = 0;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const inkwell::test::ToonRef ref = inkwell::test::toon_ray_cast(s, cam, x, y, light);
      if (!ref.hit || ref.margin < 1e-3 || !r.gbuffer.valid.at(x, y)) continue;
      const float* c = &r.color.data[(size_t(y) * cam.width + x) * 4];
      const bool marked = c[0] == 0 && c[1] == 0 && c[2] == 0;
      const bool on_quad = r.gbuffer.planes.at("object_id").at(x, y) == 2.f;
      if (on_quad) {
        ++quad, quad_marked += marked;
        continue;
      }
      if (std::abs(ref.v_dot_n - p.surface_angle) < 1e-4) continue;
      const bool expect = ref.v_dot_n < p.surface_angle;
      mismatch += marked != expect;
      if (expect) {
        ++rim, rim_marked += marked;
      } else {
        ++inner, inner_marked += marked;
      }
    }
  }
  std::printf("[toon silhouette] sphere rim %zu/%zu marked, interior %zu/%zu marked, grazing quad %zu/%zu marked\n",
              rim_marked, rim, inner_marked, inner, quad_marked, quad);
  EXPECT_GT(rim, 50u);
  EXPECT_EQ(mismatch, 0u);
  EXPECT_EQ(inner_marked, 0u);
  EXPECT_GT(quad, 50u);
  EXPECT_EQ(quad_marked, quad);  // the whole grazing face, not just its outline
}

TEST(ToonPassStability, BadParamsNameTheField) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  gl::ToonResult r;
  gl::ToonPassParams p;
  p.surface_angle = 1;
  inkwell::Status st = gl::render_toon(*ctx, scene::Scene{}, inkwell::test::simple_camera(8, 8, 8), p, r);
  EXPECT_NE(st.message().find("surface_angle = 1"), std::string::npos) << st.message();
  p = {};
  p.light = std::array<double, 3>{0, 0, 0};
  st = gl::render_toon(*ctx, scene::Scene{}, inkwell::test::simple_camera(8, 8, 8), p, r);
  EXPECT_NE(st.message().find("ToonPassParams.light"), std::string::npos) << st.message();
  p = {};
  p.cel.tones = 4;
  st = gl::render_toon(*ctx, scene::Scene{}, inkwell::test::simple_camera(8, 8, 8), p, r);
  EXPECT_NE(st.message().find("tones = 4"), std::string::npos) << st.message();
}
