// sobel_magnitude (Sobel3, not normalised) against Blender's compositor Sobel node
// (sobel_normal.exr, sobel_depth.exr) on every public scene.
//
// Tolerances:
// - Normal: values in [-1, 1], responses up to 8; float32 rounding of a 3x3 sum is a
//   few ulps of 8 (1e-6). Bound 1e-5 (shared/data/scenes/README.md measured 1.5e-6 for numpy).
// - Depth: both sides sum six products in float32 (in different orders), so the error
//   scales with the size of the terms, not of the result: a small gradient between
//   large depths loses digits to cancellation (scenes/README.md: ~0.5 % relative on small
//   values). The terms are bounded by sum|w| * M = 8M, M = max |d| over the 3x3
//   neighbourhood (replicated at the border). Allow 32 float roundings of that:
//   |diff| <= 32 * 2^-24 * 8M = 1.5e-5 * M. The same bound holds next to the 1e10
//   background (M = 1e10: 1.5e5 vs scenes/README.md's few-ulp 8e3), so it is checked on
//   every pixel; the maximum is also reported separately for pixels whose
//   neighbourhood holds no background, which is the figure that matters.
#include <inkwell/filters/sobel.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <inkwell/test/exr_test_read.h>
#include <inkwell/test/shared_data.h>

using inkwell::PlaneF;

namespace {

constexpr double kNormalTol = 1e-5;
constexpr double kDepthTolPerM = 32.0 * 8.0 / 16777216.0;  // 32 roundings of 8M at u = 2^-24

double neighbourhood_max_abs(const PlaneF& d, int x, int y) {
  double m = 0;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      const int sx = std::clamp(x + i, 0, d.width - 1), sy = std::clamp(y + j, 0, d.height - 1);
      m = std::max(m, static_cast<double>(std::abs(d.at(sx, sy))));
    }
  return m;
}

class GoldenSobel : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(GoldenSobel, NormalMagnitudeMatchesBlender) {
  INKWELL_REQUIRE_SHARED(gbuffer_path, "scenes/" + GetParam() + "/gbuffer.exr");
  INKWELL_REQUIRE_SHARED(ref_path, "scenes/" + GetParam() + "/sobel_normal.exr");
  std::string error;
  const PlaneF normal =
      inkwell::test::read_exr_channels(gbuffer_path, {"ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"}, error);
  const PlaneF ref = inkwell::test::read_exr_channels(ref_path, {"R", "G", "B"}, error);
  ASSERT_FALSE(normal.empty() || ref.empty()) << error;
  ASSERT_TRUE(ref.same_size(normal.width, normal.height));
  PlaneF mag;
  ASSERT_TRUE(inkwell::filters::sobel_magnitude(normal, mag).ok());
  double worst = 0;
  size_t worst_at = 0;
  for (size_t i = 0; i < mag.data.size(); ++i) {
    const double diff = std::abs(static_cast<double>(mag.data[i]) - ref.data[i]);
    if (diff > worst) worst = diff, worst_at = i;
  }
  const size_t pixel = worst_at / 3;
  RecordProperty("normal_max_abs_diff", std::to_string(worst));
  std::printf("[golden] %s normal: max |diff| = %.3g at (%zu, %zu) channel %zu\n", GetParam().c_str(), worst,
              pixel % mag.width, pixel / mag.width, worst_at % 3);
  EXPECT_LE(worst, kNormalTol);
}

TEST_P(GoldenSobel, DepthMagnitudeMatchesBlender) {
  INKWELL_REQUIRE_SHARED(gbuffer_path, "scenes/" + GetParam() + "/gbuffer.exr");
  INKWELL_REQUIRE_SHARED(ref_path, "scenes/" + GetParam() + "/sobel_depth.exr");
  std::string error;
  const PlaneF depth = inkwell::test::read_exr_channels(gbuffer_path, {"ViewLayer.Depth.Z"}, error);
  const PlaneF ref = inkwell::test::read_exr_channels(ref_path, {"R"}, error);
  ASSERT_FALSE(depth.empty() || ref.empty()) << error;
  ASSERT_TRUE(ref.same_size(depth.width, depth.height));
  PlaneF mag;
  ASSERT_TRUE(inkwell::filters::sobel_magnitude(depth, mag).ok());
  double worst_surface = 0, worst_ratio = 0, worst_near_bg = 0;
  size_t failures = 0;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const double m = neighbourhood_max_abs(depth, x, y);
      const double diff = std::abs(static_cast<double>(mag.at(x, y)) - ref.at(x, y));
      const bool has_background = m >= 1e9;
      double& worst = has_background ? worst_near_bg : worst_surface;
      worst = std::max(worst, diff);
      if (m > 0) worst_ratio = std::max(worst_ratio, diff / (m * kDepthTolPerM));
      if (diff > kDepthTolPerM * m) {
        if (failures++ < 5)
          ADD_FAILURE() << "depth Sobel at (" << x << ", " << y << "): ours " << mag.at(x, y) << ", Blender "
                        << ref.at(x, y) << ", neighbourhood max " << m;
      }
    }
  std::printf("[golden] %s depth: max |diff| = %.3g (no background in 3x3), %.3g (next to background); "
              "worst diff / tolerance = %.3g\n",
              GetParam().c_str(), worst_surface, worst_near_bg, worst_ratio);
  EXPECT_EQ(failures, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenSobel, ::testing::ValuesIn(inkwell::test::public_scenes()),
                         [](const auto& info) { return info.param; });
