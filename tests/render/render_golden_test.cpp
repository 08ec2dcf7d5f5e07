// Golden: every ../shared/data/scenes/<name>/scene.json rendered at its camera.json, against
// the Cycles G-buffer next to it (gbuffer.exr). Depth is compared where both hit the same
// object (IndexOB equal and non-zero); Cycles takes its first AA sample near, not at, the
// pixel centre, so edges may differ, and the figures are medians and fractions, not maxima.
// Bounds, from the measurements printed here (llvmpipe; softpipe on mechanical agrees):
//  - median relative depth difference <= 1e-5. Measured: 2.5e-6 (suzanne_trio), 1.3e-6 (1080p),
//    1.4e-6 (bunny), 7.8e-7 (mechanical), 9.3e-7 (open), 1.8e-7 (far): 4x margin over the worst.
//    A convention error is far larger (ray length instead of planar depth: 5 % on the ground
//    plane; a window-depth reconstruction in float: ~1e-3 at 60000 units in `far`).
//  - hit/miss agreement >= 99.9 % of pixels and same-object agreement >= 99.9 % of the pixels
//    both hit (measured >= 99.9994 %: the few differences are silhouette pixels whose centre
//    lies within Cycles' sample jitter of an edge).
//  - normals, where Cycles' 16-sample average is unit length (interior): 99th percentile angle
//    <= 0.5 deg (measured <= 0.072 deg; the OBJ carries 6-decimal normals, and Cycles
//    averages samples spread over the pixel, we take the centre).
#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/shared_data.h>

namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;

namespace {

constexpr double kMedianDepthBound = 1e-5;
constexpr double kHitAgreement = 0.999;
constexpr double kObjectAgreement = 0.999;
constexpr double kNormalP99Deg = 0.5;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

class RenderGolden : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(RenderGolden, DepthMatchesCyclesWhereTheSameObjectIsHit) {
  const std::string name = GetParam();
  INKWELL_REQUIRE_SHARED(scene_json, "scenes/" + name + "/scene.json");
  INKWELL_REQUIRE_SHARED(camera_json, "scenes/" + name + "/camera.json");
  INKWELL_REQUIRE_SHARED(exr, "scenes/" + name + "/gbuffer.exr");
  auto sc = scene::load_scene(scene_json);
  ASSERT_TRUE(sc.ok()) << sc.status().message();
  auto cam = gbuffer::load_camera_json(camera_json, gbuffer::CameraUse::Render);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  inkwell::gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  gbuffer::GBuffer ours;
  inkwell::gl::GBufferPassTimings t;
  const inkwell::Status st = inkwell::gl::render_gbuffer(*ctx, *sc, *cam, {}, ours, &t);
  ASSERT_TRUE(st.ok()) << st.message();

  gbuffer::ReadParams rp;
  rp.preset = "blender";
  rp.semantics = {gbuffer::kDepth, gbuffer::kObjectId, gbuffer::kNormal};
  auto ref = gbuffer::read_gbuffer(exr, rp);
  ASSERT_TRUE(ref.ok()) << ref.status().message();
  ASSERT_EQ(ref->width, ours.width);
  ASSERT_EQ(ref->height, ours.height);

  const auto& d0 = ours.planes.at(gbuffer::kDepth);
  const auto& d1 = ref->planes.at(gbuffer::kDepth);
  const auto& o0 = ours.planes.at(gbuffer::kObjectId);
  const auto& o1 = ref->planes.at(gbuffer::kObjectId);
  const auto& n0 = ours.planes.at(gbuffer::kNormal);
  const auto& n1 = ref->planes.at(gbuffer::kNormal);
  size_t agree = 0, both = 0, same_object = 0;
  std::vector<double> rel, angle;
  for (size_t i = 0; i < ours.valid.data.size(); ++i) {
    const bool a = ours.valid.data[i] != 0, b = o1.data[i] != 0;  // Cycles: IndexOB 0 = first sample missed
    agree += a == b;
    if (!a || !b) continue;
    ++both;
    if (o0.data[i] != o1.data[i]) continue;
    ++same_object;
    rel.push_back(std::abs(double(d0.data[i]) - d1.data[i]) / d1.data[i]);
    // Normals: Cycles averages 16 samples, so only unit-length reference normals (interior) count.
    double dot = 0, len = 0;
    for (int k = 0; k < 3; ++k) dot += double(n0.data[i * 3 + k]) * n1.data[i * 3 + k], len += double(n1.data[i * 3 + k]) * n1.data[i * 3 + k];
    if (std::abs(len - 1) < 1e-4) angle.push_back(std::acos(std::clamp(dot / std::sqrt(len), -1.0, 1.0)) * 57.29577951308232);
  }
  const double hit_agreement = double(agree) / ours.valid.data.size();
  const double object_agreement = both ? double(same_object) / both : 1;
  const double median = quantile(rel, 0.5);
  std::printf("[golden %-18s] %zu triangles; hit/miss agree %.4f %%; same object %.4f %% of %zu both-hit px; depth rel "
              "diff median %.3g, p90 %.3g, p99 %.3g; normal angle median %.3g deg, p99 %.3g deg (%zu interior px)\n",
              name.c_str(), t.triangles, 100 * hit_agreement, 100 * object_agreement, both, median,
              quantile(rel, 0.9), quantile(rel, 0.99), quantile(angle, 0.5), quantile(angle, 0.99), angle.size());
  EXPECT_GT(rel.size(), 1000u);
  EXPECT_LE(median, kMedianDepthBound);
  EXPECT_GE(hit_agreement, kHitAgreement);
  EXPECT_GE(object_agreement, kObjectAgreement);
  EXPECT_LE(quantile(angle, 0.99), kNormalP99Deg);
}

INSTANTIATE_TEST_SUITE_P(Scenes, RenderGolden,
                         ::testing::Values("suzanne_trio", "suzanne_trio_1080p", "bunny", "mechanical", "open", "far"),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });
