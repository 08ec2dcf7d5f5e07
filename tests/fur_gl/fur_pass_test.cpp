// gl::render_fur on a sphere and the sample bunny: the lecture's draw loop as GL reports its
// state, monotone coverage in the shell count, fins only where there are edges, G-buffer of
// the furry silhouette, no NaN on hard meshes.
#include <inkwell/gl/fur_pass.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

#include "fur_test_scene.h"

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
using namespace inkwell::test;

namespace {

scene::Scene sphere() { return fur_sphere(); }
gbuffer::Camera camera() { return fur_camera(); }

gl::FurPassParams params(int shells, bool fins) {
  gl::FurPassParams p;
  p.shells = shells;
  p.fins = fins;
  p.length = 0.15f;
  p.texture_scale = 1.5f;
  return p;
}

gl::FurResult fur(const scene::Scene& s, const gbuffer::Camera& cam, const gl::FurPassParams& p) {
  gl::FurResult r;
  gl::Context* ctx = test_context();
  EXPECT_NE(ctx, nullptr);
  if (!ctx) return r;
  const inkwell::Status st = gl::render_fur(*ctx, s, cam, p, r);
  EXPECT_TRUE(st.ok()) << st.message();
  return r;
}

size_t non_finite(const inkwell::PlaneF& p) {
  size_t n = 0;
  for (float v : p.data) n += !std::isfinite(v);
  return n;
}

double sum(const inkwell::PlaneF& p) {
  double s = 0;
  for (float v : p.data) s += v;
  return s;
}

}  // namespace

// The lecture's loop, checked on the state GL itself reported before each draw call.
TEST(FurPass, DrawLoopStateIsTheLectures) {
  const gl::FurResult r = fur(sphere(), camera(), params(6, true));
  // skin, 6 shells, fins; then the same 8 layers for the G-buffer.
  ASSERT_EQ(r.draws.size(), 16u);
  EXPECT_EQ(r.draws[0].what, "skin");
  EXPECT_EQ(r.draws[0].level, 0);
  EXPECT_FALSE(r.draws[0].blend);
  EXPECT_TRUE(r.draws[0].depth_test);
  EXPECT_TRUE(r.draws[0].depth_write);
  for (int i = 1; i <= 6; ++i) {
    EXPECT_EQ(r.draws[i].what, "shell");
    EXPECT_EQ(r.draws[i].level, i);
    EXPECT_TRUE(r.draws[i].blend) << i;
    EXPECT_TRUE(r.draws[i].depth_test) << i;
    EXPECT_FALSE(r.draws[i].depth_write) << i;
  }
  EXPECT_EQ(r.draws[7].what, "fin");
  EXPECT_TRUE(r.draws[7].blend);
  EXPECT_TRUE(r.draws[7].depth_test);
  EXPECT_FALSE(r.draws[7].depth_write);
  EXPECT_GT(r.draws[7].vertices, 0);
  EXPECT_EQ(r.draws[7].vertices % 6, 0) << "two triangles per fin";
  for (size_t i = 8; i < r.draws.size(); ++i) {
    EXPECT_EQ(r.draws[i].what, "gbuffer");
    EXPECT_FALSE(r.draws[i].blend);
    EXPECT_TRUE(r.draws[i].depth_write) << "the G-buffer keeps the nearest alpha-tested texel";
  }
}

TEST(FurPass, NoGBufferWhenNotAskedFor) {
  gl::FurPassParams p = params(4, false);
  p.gbuffer = false;
  const gl::FurResult r = fur(sphere(), camera(), p);
  EXPECT_EQ(r.draws.size(), 5u);  // skin + 4 shells, no fins, no G-buffer layers
  EXPECT_TRUE(r.gbuffer.planes.empty());
}

// Shell heights are i / N, so N shells' layers are among 2N's: per pixel, blending more layers
// "over" can only raise alpha (a + d (1 - a) >= d).
TEST(FurPass, MoreShellsNeverLowerCoverage) {
  std::vector<float> last;
  double last_sum = -1;
  for (int n : {4, 8, 16, 32, 64}) {
    gl::FurPassParams p = params(n, false);
    p.gbuffer = false;
    p.skin = false;  // the skin's alpha 1 would hide the shells' own coverage
    const gl::FurResult r = fur(sphere(), camera(), p);
    const double s = sum(r.coverage);
    EXPECT_GE(s, last_sum) << n << " shells";
    if (!last.empty()) {
      size_t lower = 0;
      for (size_t i = 0; i < last.size(); ++i) lower += r.coverage.data[i] < last[i] - 1e-6f;
      EXPECT_EQ(lower, 0u) << n << " shells: pixels whose coverage dropped";
    }
    last = r.coverage.data;
    last_sum = s;
  }
}

TEST(FurPass, FurReachesBeyondTheSkinsSilhouette) {
  gl::Context* ctx = test_context();
  ASSERT_NE(ctx, nullptr);
  inkwell::gbuffer::GBuffer base;
  ASSERT_TRUE(gl::render_gbuffer(*ctx, sphere(), camera(), {}, base).ok());
  const gl::FurResult r = fur(sphere(), camera(), params(16, true));
  size_t outside = 0, gb_outside = 0;
  for (size_t i = 0; i < r.coverage.data.size(); ++i) {
    const bool on_skin = base.valid.data[i] > 0;
    outside += !on_skin && r.coverage.data[i] > 0.05f;
    gb_outside += !on_skin && r.gbuffer.valid.data[i] > 0;
    if (on_skin) {
      EXPECT_EQ(r.coverage.data[i], 1.f) << "the skin is opaque";
    }
  }
  EXPECT_GT(outside, 100u) << "fur past the outline (length 0.15 ~ 3 px at this distance)";
  EXPECT_GT(gb_outside, 20u) << "the G-buffer holds the furry silhouette";
  EXPECT_EQ(non_finite(r.color) + non_finite(r.coverage), 0u);
  EXPECT_EQ(non_finite(r.gbuffer.planes.at(inkwell::gbuffer::kNormal)), 0u);
}

TEST(FurPass, FinsFadeAwayFromTheSilhouette) {
  // Fins alone (shells 1, skin depth-only, no shell texture at h = 1): the fin coverage
  // sits near the outline; the sphere's middle, where V || N, gets none.
  gl::FurPassParams p = params(1, true);
  p.skin = false;
  p.gbuffer = false;
  const gl::FurResult r = fur(sphere(), camera(), p);
  const gbuffer::Camera cam = camera();
  const double outline = 110 * 1.2 / std::sqrt(25 - 1.44);
  double near_rim = 0, centre = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double d = std::hypot(x + 0.5 - cam.cx, y + 0.5 - cam.cy);
      const float a = r.coverage.at(x, y);
      if (d < 0.4 * outline) centre += a;  // |sin(V, N)| < ~0.4 there: 2|sin| - 1 < 0
      if (d > 0.85 * outline && d < 1.2 * outline) near_rim += a;
    }
  EXPECT_EQ(centre, 0.0);
  EXPECT_GT(near_rim, 10.0);
}

TEST(FurPass, MeshWithoutEdgesGetsNoFinsWithoutError) {
  scene::TriangleMesh empty;
  const gl::FurResult r = fur(scene_of({empty}), camera(), params(4, true));
  EXPECT_EQ(r.fin_edges, 0u);
  for (const auto& d : r.draws) EXPECT_NE(d.what, "fin");
  EXPECT_EQ(sum(r.coverage), 0.0);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("no edges") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(FurPass, DegenerateAndZeroNormalMeshesStayFinite) {
  const scene::TriangleMesh m = quad_with_degenerates();
  const gl::FurResult r = fur(scene_of({m}), simple_camera(64, 48, 50), params(8, true));
  EXPECT_EQ(non_finite(r.color) + non_finite(r.coverage), 0u);
  EXPECT_GT(sum(r.coverage), 0.0);
}

TEST(FurPass, BadParamsNameTheField) {
  gl::FurPassParams p;
  p.shells = 0;
  EXPECT_NE(gl::validate(p).message().find("FurPassParams.shells = 0"), std::string::npos);
  p = {};
  p.length = -1;
  EXPECT_NE(gl::validate(p).message().find("length"), std::string::npos);
  p = {};
  p.strands.density = 0;
  EXPECT_NE(gl::validate(p).message().find("density"), std::string::npos) << gl::validate(p).message();
}

// The textures of a call with the same strands, shells and fins are the ones already on the
// GPU: not made or uploaded again, the same pixels; another seed makes new ones, and going
// back makes the first again. Printed: the texture time of a fresh and of a reused call.
TEST(FurPass, SameTexturesAreReusedAndOthersRemade) {
  gl::Context* ctx = test_context();
  ASSERT_NE(ctx, nullptr);
  const scene::Scene s = sphere();
  const gbuffer::Camera cam = camera();
  auto run = [&](std::uint64_t seed, gl::FurTimings& t) {
    gl::FurPassParams p = params(16, true);
    p.strands.texture_size = 256;
    p.strands.seed = seed;
    gl::FurResult r;
    const inkwell::Status st = gl::render_fur(*ctx, s, cam, p, r, &t);
    EXPECT_TRUE(st.ok()) << st.message();
    return r;
  };
  auto reused = [](const gl::FurResult& r) {
    for (const std::string& n : r.notes)
      if (n.find("textures reused") != std::string::npos) return true;
    return false;
  };
  gl::FurTimings fresh, again, other, back;
  const gl::FurResult a = run(7, fresh);  // seed 7 has not been drawn on this context before
  const gl::FurResult a2 = run(7, again);
  const gl::FurResult b = run(8, other);
  const gl::FurResult a3 = run(7, back);
  std::printf("fur textures: %.1f ms made, %.2f ms reused (256^2, 16 shells + fins)\n", fresh.textures_ms,
              again.textures_ms);
  EXPECT_FALSE(reused(a));
  EXPECT_TRUE(reused(a2));
  EXPECT_FALSE(reused(b));
  EXPECT_FALSE(reused(a3));
  EXPECT_EQ(a2.color.data, a.color.data);
  EXPECT_NE(b.color.data, a.color.data);
  EXPECT_EQ(a3.color.data, a.color.data);
  EXPECT_LT(again.textures_ms, fresh.textures_ms);
}

// Fins only near the silhouette: the edges seen face-on get none, and the image is the one with
// every edge's fin (a fin there has zero alpha everywhere). Printed: fins drawn and the largest
// difference, colour and G-buffer.
TEST(FurPass, FinsSeenFaceOnAreLeftOutWithoutChangingThePicture) {
  const scene::Scene s = sphere();
  const gbuffer::Camera cam = camera();
  gl::FurPassParams p = params(16, true);
  p.cull_fins = false;
  const gl::FurResult all = fur(s, cam, p);
  p.cull_fins = true;
  const gl::FurResult near = fur(s, cam, p);
  ASSERT_EQ(all.color.data.size(), near.color.data.size());
  double color_diff = 0, depth_diff = 0;
  for (size_t i = 0; i < all.color.data.size(); ++i)
    color_diff = std::max(color_diff, double(std::abs(all.color.data[i] - near.color.data[i])));
  const auto& da = all.gbuffer.planes.at("depth").data;
  const auto& dn = near.gbuffer.planes.at("depth").data;
  for (size_t i = 0; i < da.size(); ++i) depth_diff = std::max(depth_diff, double(std::abs(da[i] - dn[i])));
  std::printf("fins: %zu of %zu edges near the silhouette; max |colour difference| %.3g, max |depth difference| %.3g\n",
              near.fin_edges, all.fin_edges, color_diff, depth_diff);
  // The fade is zero only within 30 deg of face-on: on a sphere, two caps of about a tenth of its
  // surface (front and back) lose their fins.
  EXPECT_LT(near.fin_edges, all.fin_edges);
  EXPECT_GT(near.fin_edges, all.fin_edges / 2);
  EXPECT_EQ(color_diff, 0.0);
  EXPECT_EQ(depth_diff, 0.0);
}

// Fur fixed to the surface: moving the object, the camera and the light by one rigid transform
// leaves what the camera sees the same, so the picture must stay the same; with texture
// coordinates from world positions the strands would change. Printed: pixels that differ by more
// than 1/255, and the largest difference. The tolerance is the rounding of the moved matrices.
TEST(FurPass, MovingObjectCameraAndLightTogetherChangesNoPixel) {
  scene::Scene s = scene_of({uv_sphere({0, 0, 0}, 1.2, 48, 24, true)});
  s.meshes[0].model = rigid({0, 1, 0}, 20, {0.2, 0.1, -5});
  const gbuffer::Camera cam = camera();
  gl::FurPassParams p = params(16, true);
  const Vec3d light = unit({0.3, 0.5, 0.8});
  p.light = std::array<double, 3>{light[0], light[1], light[2]};
  const gl::FurResult a = fur(s, cam, p);

  const scene::Mat4 m = rigid({0.2, 1, 0.3}, 40, {0.5, -0.3, 1.0});
  scene::Scene moved = s;
  moved.meshes[0].model = multiply(m, s.meshes[0].model);
  gbuffer::Camera moved_cam = cam;
  moved_cam.view = multiply(cam.view, rigid_inverse(m));
  gl::FurPassParams moved_p = p;
  moved_p.light = std::array<double, 3>{m[0][0] * light[0] + m[0][1] * light[1] + m[0][2] * light[2],
                                        m[1][0] * light[0] + m[1][1] * light[1] + m[1][2] * light[2],
                                        m[2][0] * light[0] + m[2][1] * light[1] + m[2][2] * light[2]};
  const gl::FurResult b = fur(moved, moved_cam, moved_p);
  ASSERT_EQ(a.color.data.size(), b.color.data.size());
  size_t differ = 0;
  double largest = 0;
  for (size_t i = 0; i < a.color.pixel_count(); ++i) {
    double d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(a.color.data[i * 4 + c] - b.color.data[i * 4 + c])));
    differ += d > 1.0 / 255;
    largest = std::max(largest, d);
  }
  std::printf("moved together: %zu of %zu pixels differ by more than 1/255 (largest %.4f)\n", differ,
              a.color.pixel_count(), largest);
  EXPECT_LE(differ, a.color.pixel_count() / 1000);
}

// A mesh's own texture coordinates drive the fur: UVs equal to the planar mapping's coordinates
// (a quad facing the camera, projected along z: u = x, v = y) give the planar picture bit for
// bit; the same UVs turned by 90 degrees turn the strands' pattern (the picture changes).
TEST(FurPass, MeshTextureCoordinatesAreUsed) {
  gl::Context* ctx = test_context();
  if (!ctx) GTEST_SKIP() << "no OpenGL context";
  scene::TriangleMesh planar = quad(-1.5, 1.5, -1.2, 1.2, -5);
  scene::TriangleMesh same = planar, turned = planar;
  for (size_t t = 0; t < planar.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const float* p = &planar.positions[planar.indices[t * 3 + k] * 3];
      same.corner_uvs.insert(same.corner_uvs.end(), {p[0], p[1]});
      turned.corner_uvs.insert(turned.corner_uvs.end(), {p[1], -p[0]});
    }
  gl::FurPassParams p = params(8, false);
  p.gbuffer = false;
  const gl::FurResult a = fur(scene_of({planar}), camera(), p);
  const gl::FurResult b = fur(scene_of({same}), camera(), p);
  const gl::FurResult c = fur(scene_of({turned}), camera(), p);
  ASSERT_FALSE(a.color.data.empty());
  EXPECT_EQ(a.color.data, b.color.data);
  size_t differ = 0;
  for (size_t i = 0; i < a.color.data.size(); ++i) differ += std::abs(a.color.data[i] - c.color.data[i]) > 1.f / 255;
  EXPECT_GT(differ, 1000u) << "turned UVs turn the pattern";
  bool noted = false;
  for (const std::string& n : b.notes) noted = noted || n.find("texture coordinates from the mesh's own") != std::string::npos;
  EXPECT_TRUE(noted);
}
