// sobel() and sobel_magnitude(): exact values on constants and ramps (derived by
// hand), a double-precision reference elsewhere, signs, tiny sizes.
#include <inkwell/filters/sobel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <inkwell/test/filters_test_util.h>

using inkwell::PlaneF;
using inkwell::filters::KernelKind;
using inkwell::filters::SobelParams;

namespace {

SobelParams params(KernelKind kind, bool normalize) {
  SobelParams p;
  p.kind = kind;
  p.normalize = normalize;
  return p;
}

PlaneF random_plane(int w, int h, int c, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  PlaneF p(w, h, c);
  for (float& v : p.data) v = u(rng);
  return p;
}

// gx, gy against the double reference, for every channel; tolerance relative to the
// largest intermediate (sum |w| * max |I|), a few float roundings.
void expect_matches_reference(const PlaneF& src, KernelKind kind, bool normalize) {
  const auto t = inkwell::test::published_taps(kind);
  PlaneF gx, gy;
  ASSERT_TRUE(inkwell::filters::sobel(src, gx, gy, params(kind, normalize)).ok());
  ASSERT_TRUE(gx.same_size(src.width, src.height));
  ASSERT_EQ(gx.channels, src.channels);
  double abs_sum = 0, peak = 0, step = 0;
  for (double d : t.derivative) abs_sum += std::abs(d), step += d > 0 ? d : 0;
  double smooth = 0;
  for (double s : t.smoothing) smooth += s;
  for (float v : src.data) peak = std::max(peak, static_cast<double>(std::abs(v)));
  const double scale = normalize ? 1.0 / (step * smooth) : 1.0;
  const double tol = 8 * 6e-8 * abs_sum * smooth * peak * scale;
  for (int c = 0; c < src.channels; ++c) {
    const auto rx = inkwell::test::correlate_ref(src, c, t.derivative, t.smoothing);
    const auto ry = inkwell::test::correlate_ref(src, c, t.smoothing, t.derivative);
    for (int y = 0; y < src.height; ++y)
      for (int x = 0; x < src.width; ++x) {
        const size_t i = static_cast<size_t>(y) * src.width + x;
        ASSERT_NEAR(gx.at(x, y, c), rx[i] * scale, tol) << "gx at " << x << "," << y << " c" << c;
        ASSERT_NEAR(gy.at(x, y, c), ry[i] * scale, tol) << "gy at " << x << "," << y << " c" << c;
      }
  }
}

}  // namespace

TEST(Sobel, ConstantImageGivesExactZero) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    for (bool normalize : {false, true}) {
      SCOPED_TRACE(inkwell::filters::to_string(kind));
      PlaneF src(9, 7, 3, 0.7f);
      PlaneF gx, gy;
      ASSERT_TRUE(inkwell::filters::sobel(src, gx, gy, params(kind, normalize)).ok());
      for (size_t i = 0; i < gx.data.size(); ++i) {
        ASSERT_EQ(gx.data[i], 0.f);
        ASSERT_EQ(gy.data[i], 0.f);
      }
    }
  }
}

// I(x, y) = s * x with s = 0.25 (every value and sum exact in float). Normalised Sobel3
// away from the border: (I(x+1) - I(x-1)) * (1+2+1) / 4 = 2s. At x = 0 the replicated
// I(-1) = I(0): (I(1) - I(0)) * 4 / 4 = s; likewise s at x = W-1. gy is 0 everywhere.
TEST(Sobel, LinearRampGivesExactSlopeAwayFromAndAtBorders) {
  const float s = 0.25f;
  const int w = 8, h = 5;
  for (bool along_x : {true, false}) {
    PlaneF ramp(along_x ? w : h, along_x ? h : w, 1);
    for (int y = 0; y < ramp.height; ++y)
      for (int x = 0; x < ramp.width; ++x) ramp.at(x, y) = s * static_cast<float>(along_x ? x : y);
    PlaneF gx, gy;
    ASSERT_TRUE(inkwell::filters::sobel(ramp, gx, gy, params(KernelKind::Sobel3, true)).ok());
    const PlaneF& along = along_x ? gx : gy;
    const PlaneF& across = along_x ? gy : gx;
    for (int y = 0; y < ramp.height; ++y)
      for (int x = 0; x < ramp.width; ++x) {
        const int pos = along_x ? x : y, last = (along_x ? ramp.width : ramp.height) - 1;
        const float expected = (pos == 0 || pos == last) ? s : 2 * s;
        EXPECT_EQ(along.at(x, y), expected) << x << "," << y;
        EXPECT_EQ(across.at(x, y), 0.f) << x << "," << y;
      }
  }
}

// Same ramp, the other kernels, by hand. 3-tap kernels: 2s inside, s at the border
// (the derivative taps see the same two pixels as Sobel3). Sobel5 (taps -1 -2 0 2 1,
// smoothing sum 16, step_response 48), positions 0, 1, inside:
//   x=0: -1*I0 -2*I0 + 2*I1 + 1*I2 = 4s -> 4s*16/48 = 4s/3
//   x=1: -1*I0 -2*I0 + 2*I2 + 1*I3 = 7s -> 7s/3
//   x>=2 (inside): 8s -> 8s/3
TEST(Sobel, LinearRampSlopeForEveryKernel) {
  const float s = 0.25f;
  const int w = 9;
  PlaneF ramp(w, 3, 1);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < w; ++x) ramp.at(x, y) = s * static_cast<float>(x);
  for (KernelKind kind : {KernelKind::Scharr3, KernelKind::Prewitt3}) {
    PlaneF gx, gy;
    ASSERT_TRUE(inkwell::filters::sobel(ramp, gx, gy, params(kind, true)).ok());
    for (int x = 0; x < w; ++x) EXPECT_FLOAT_EQ(gx.at(x, 1), (x == 0 || x == w - 1) ? s : 2 * s) << x;
  }
  PlaneF gx, gy;
  ASSERT_TRUE(inkwell::filters::sobel(ramp, gx, gy, params(KernelKind::Sobel5, true)).ok());
  const double inside = 8.0 * s / 3;
  const double expected[w] = {4.0 * s / 3, 7.0 * s / 3, inside, inside, inside, inside, inside, 7.0 * s / 3, 4.0 * s / 3};
  for (int x = 0; x < w; ++x) EXPECT_FLOAT_EQ(gx.at(x, 1), static_cast<float>(expected[x])) << x;
}

TEST(Sobel, NormalizedUnitStepReadsOneForEveryKernel) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    PlaneF step(10, 6, 1, 0.f);
    for (int y = 0; y < 6; ++y)
      for (int x = 5; x < 10; ++x) step.at(x, y) = 1.f;
    PlaneF gx, gy;
    ASSERT_TRUE(inkwell::filters::sobel(step, gx, gy, params(kind, true)).ok());
    EXPECT_FLOAT_EQ(gx.at(4, 3), 1.f);  // both pixels next to the step read the full height
    EXPECT_FLOAT_EQ(gx.at(5, 3), 1.f);
    EXPECT_EQ(gx.at(0, 3), 0.f);
    EXPECT_EQ(gy.at(4, 3), 0.f);
  }
}

TEST(Sobel, SignsFollowIncreasingXAndY) {
  PlaneF right(5, 5, 1), down(5, 5, 1);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) {
      right.at(x, y) = static_cast<float>(x);
      down.at(x, y) = static_cast<float>(y);
    }
  PlaneF gx, gy;
  ASSERT_TRUE(inkwell::filters::sobel(right, gx, gy).ok());
  EXPECT_GT(gx.at(2, 2), 0.f);
  EXPECT_EQ(gy.at(2, 2), 0.f);
  ASSERT_TRUE(inkwell::filters::sobel(down, gx, gy).ok());
  EXPECT_EQ(gx.at(2, 2), 0.f);
  EXPECT_GT(gy.at(2, 2), 0.f);  // row 0 is the top: values grow downward
}

TEST(Sobel, MatchesDoubleReferenceOnRandomImage) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    expect_matches_reference(random_plane(13, 7, 3, 1), kind, false);
    expect_matches_reference(random_plane(13, 7, 3, 2), kind, true);
  }
}

TEST(Sobel, TinySizesUseTheReplicatedBorder) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 6}, std::pair{6, 1}, std::pair{2, 1}, std::pair{1, 2},
                        std::pair{3, 2}}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
      expect_matches_reference(random_plane(w, h, 2, static_cast<unsigned>(w * 10 + h)), kind, false);
    }
  }
}

// A single row: every replicated row is the same, so the vertical derivative is 0;
// a single pixel has no gradient at all.
TEST(Sobel, SingleRowAndSinglePixelHaveNoVerticalGradient) {
  PlaneF row = random_plane(7, 1, 1, 3);
  PlaneF gx, gy;
  ASSERT_TRUE(inkwell::filters::sobel(row, gx, gy).ok());
  for (float v : gy.data) EXPECT_EQ(v, 0.f);
  PlaneF one(1, 1, 4, 3.f);
  ASSERT_TRUE(inkwell::filters::sobel(one, gx, gy).ok());
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(gx.data[i], 0.f);
    EXPECT_EQ(gy.data[i], 0.f);
  }
}

TEST(Sobel, OutputMayAliasInput) {
  const PlaneF src = random_plane(6, 5, 2, 4);
  PlaneF gx, gy;
  ASSERT_TRUE(inkwell::filters::sobel(src, gx, gy).ok());
  PlaneF in_place = src;
  PlaneF other;
  ASSERT_TRUE(inkwell::filters::sobel(in_place, in_place, other).ok());
  EXPECT_EQ(in_place.data, gx.data);
  EXPECT_EQ(other.data, gy.data);
}

TEST(SobelMagnitude, IsPerChannelLengthOfTheGradient) {
  const PlaneF src = random_plane(8, 6, 3, 5);
  PlaneF gx, gy, mag;
  ASSERT_TRUE(inkwell::filters::sobel(src, gx, gy).ok());
  ASSERT_TRUE(inkwell::filters::sobel_magnitude(src, mag).ok());
  ASSERT_EQ(mag.channels, 3);
  for (size_t i = 0; i < mag.data.size(); ++i)
    EXPECT_FLOAT_EQ(mag.data[i], static_cast<float>(std::hypot(double{gx.data[i]}, double{gy.data[i]})));
}

// Blender's node, by hand: a unit step gives 4 (unnormalised Sobel3), a component flipping -1 -> +1 gives 8.
TEST(SobelMagnitude, UnnormalisedSobel3StepsReadLikeBlender) {
  PlaneF step(6, 4, 1, -1.f);
  for (int y = 0; y < 4; ++y)
    for (int x = 3; x < 6; ++x) step.at(x, y) = 1.f;
  PlaneF mag;
  ASSERT_TRUE(inkwell::filters::sobel_magnitude(step, mag).ok());
  EXPECT_EQ(mag.at(2, 1), 8.f);
  EXPECT_EQ(mag.at(3, 1), 8.f);
  EXPECT_EQ(mag.at(0, 1), 0.f);
}
