// Depth conventions (depth_convention.h): each conversion against the planar depth it was made
// from, the guess from the values, and the errors that name what is missing.
#include <inkwell/gbuffer/depth_convention.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace inkwell;
using namespace inkwell::gbuffer;

namespace {

constexpr int kW = 7, kH = 5;
const Intrinsics kCam{6.0, 5.0, 3.2, 2.4};

// Planar depths in [2, 30], one background pixel (+Inf) in the corner.
PlaneF planar() {
  PlaneF z(kW, kH, 1, 0.0f);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) z.at(x, y) = 2.0f + 0.8f * x * y + 0.3f * x;
  z.at(kW - 1, kH - 1) = std::numeric_limits<float>::infinity();
  return z;
}

double ray_length(int x, int y) {
  const double a = (x + 0.5 - kCam.cx) / kCam.fx, b = (y + 0.5 - kCam.cy) / kCam.fy;
  return std::sqrt(a * a + b * b + 1.0);
}

void expect_planar(const PlaneF& got, float rel) {
  const PlaneF want = planar();
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (std::isinf(want.at(x, y))) {
        EXPECT_TRUE(std::isinf(got.at(x, y))) << x << "," << y << ": " << got.at(x, y);
      } else {
        EXPECT_NEAR(got.at(x, y), want.at(x, y), rel * want.at(x, y)) << x << "," << y;
      }
    }
  }
}

}  // namespace

TEST(DepthConvention, InverseRoundTripsAndZeroIsBackground) {
  PlaneF d = planar();
  for (float& v : d.data) v = std::isinf(v) ? 0.0f : 1.0f / v;
  ASSERT_TRUE(to_planar_depth(d, DepthConvention::Inverse, {}, {}).ok());
  expect_planar(d, 1e-6f);
}

TEST(DepthConvention, RayDistanceIsDividedByTheRayLength) {
  PlaneF d = planar();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) d.at(x, y) = static_cast<float>(d.at(x, y) * ray_length(x, y));
  // Off the optical axis the distance is longer than the planar depth.
  EXPECT_GT(d.at(0, 0), planar().at(0, 0) * 1.1f);
  ASSERT_TRUE(to_planar_depth(d, DepthConvention::RayDistance, {}, kCam).ok());
  expect_planar(d, 1e-6f);
}

TEST(DepthConvention, NormalizedRampEitherWayAndTheFarEndIsBackground) {
  for (const auto& [at_0, at_1] : {std::pair{40.0, 1.0}, std::pair{1.0, 40.0}}) {
    PlaneF d = planar();
    const float far_value = at_0 > at_1 ? 0.0f : 1.0f;
    for (float& v : d.data) v = std::isinf(v) ? far_value : static_cast<float>((v - at_0) / (at_1 - at_0));
    DepthParams p;
    p.at_0 = at_0;
    p.at_1 = at_1;
    ASSERT_TRUE(to_planar_depth(d, DepthConvention::Normalized, p, {}).ok());
    expect_planar(d, 1e-5f);
  }
}

TEST(DepthConventionError, MissingCameraOrRampDepthsAreNamed) {
  PlaneF d = planar();
  Status st = to_planar_depth(d, DepthConvention::RayDistance, {}, {});
  EXPECT_EQ(st.kind(), ErrorKind::Usage);
  EXPECT_NE(st.message().find("ray_distance needs the camera's intrinsics"), std::string::npos) << st.message();
  st = to_planar_depth(d, DepthConvention::Normalized, {}, {});
  EXPECT_NE(st.message().find("read.depth_at_0 and read.depth_at_1"), std::string::npos) << st.message();
  DepthParams bad;
  bad.at_0 = -1;
  EXPECT_NE(validate(bad).message().find("depth_at_0"), std::string::npos) << validate(bad).message();
}

TEST(DepthConvention, ValuesThatCannotBePlanarAreGuessedInverseAndSaid) {
  PlaneF d = planar();
  for (float& v : d.data) v = std::isinf(v) ? 0.0f : 1.0f / v;
  std::string guess;
  EXPECT_EQ(resolve_depth_convention(d, DepthConvention::Planar, 1e9, &guess), DepthConvention::Inverse);
  EXPECT_NE(guess.find("read as inverse depth 1/z"), std::string::npos) << guess;
  // Planar depth with Blender's background, or values above 1, stay planar without a word.
  for (PlaneF plain : {planar(), [] {
                         PlaneF p = planar();
                         p.at(kW - 1, kH - 1) = 0.0f;
                         return p;
                       }()}) {
    guess.clear();
    EXPECT_EQ(resolve_depth_convention(plain, DepthConvention::Planar, 1e9, &guess), DepthConvention::Planar);
    EXPECT_EQ(guess, "");
  }
  // A convention the pass name gives is kept whatever the values.
  guess.clear();
  EXPECT_EQ(resolve_depth_convention(planar(), DepthConvention::Normalized, 1e9, &guess), DepthConvention::Normalized);
  EXPECT_EQ(guess, "");
}

TEST(DepthConvention, PositionsGiveMinusTheirCameraSpaceZ) {
  PlaneF p(2, 1, 3, 0.0f);  // pixel 1 stays (0, 0, 0): background
  const float world[3] = {1.0f, 2.0f, -3.0f};
  std::copy(world, world + 3, p.data.begin());
  Mat4 view = identity();
  view[2][3] = -4.0;  // the camera 4 units along +Z of the world: camera z = world z - 4
  Expected<PlaneF> d = depth_from_position(p, DepthConvention::Position, &view);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_FLOAT_EQ(d->at(0, 0), 7.0f);
  EXPECT_TRUE(std::isinf(d->at(1, 0)));
  Expected<PlaneF> c = depth_from_position(p, DepthConvention::CameraPosition, nullptr);
  ASSERT_TRUE(c.ok());
  EXPECT_FLOAT_EQ(c->at(0, 0), 3.0f);
  Expected<PlaneF> none = depth_from_position(p, DepthConvention::Position, nullptr);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("read.depth=position needs the camera"), std::string::npos);
}
