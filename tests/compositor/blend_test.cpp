#include <inkwell/compositor/blend.h>

#include <gtest/gtest.h>

using namespace inkwell;
using namespace inkwell::compositor;

namespace {

PlaneF pixel(float r, float g, float b, float a) {
  PlaneF p(1, 1, 4);
  p.data = {r, g, b, a};
  return p;
}

}  // namespace

// Expected values worked out by hand from the Porter-Duff formulas on premultiplied data.
TEST(Over, OpaqueForegroundHidesBackground) {
  PlaneF out;
  ASSERT_TRUE(over(pixel(0.1f, 0.2f, 0.3f, 1), pixel(0.9f, 0.9f, 0.9f, 1), out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.1f);
  EXPECT_FLOAT_EQ(out.data[3], 1.0f);
}

TEST(Over, HalfCoverageBlackInkHalvesBackground) {
  PlaneF out;
  // black ink at coverage 0.5 premultiplied = (0,0,0,0.5); bg (0.8,0.6,0.4,1)
  ASSERT_TRUE(over(pixel(0, 0, 0, 0.5f), pixel(0.8f, 0.6f, 0.4f, 1), out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.4f);
  EXPECT_FLOAT_EQ(out.data[1], 0.3f);
  EXPECT_FLOAT_EQ(out.data[2], 0.2f);
  EXPECT_FLOAT_EQ(out.data[3], 1.0f);
}

TEST(Over, TransparentBackgroundKeepsInkAlpha) {
  PlaneF out;
  ASSERT_TRUE(over(pixel(0, 0, 0, 0.25f), pixel(0, 0, 0, 0), out).ok());
  EXPECT_FLOAT_EQ(out.data[3], 0.25f);
}

TEST(Multiply, WhiteIsIdentityOnOpaque) {
  PlaneF out;
  ASSERT_TRUE(multiply(pixel(1, 1, 1, 1), pixel(0.3f, 0.5f, 0.7f, 1), out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.3f);
  EXPECT_FLOAT_EQ(out.data[2], 0.7f);
  EXPECT_FLOAT_EQ(out.data[3], 1.0f);
}

TEST(Multiply, TransparentOperandLeavesOther) {
  PlaneF out;
  ASSERT_TRUE(multiply(pixel(0, 0, 0, 0), pixel(0.3f, 0.5f, 0.7f, 0.5f), out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.3f);
  EXPECT_FLOAT_EQ(out.data[3], 0.5f);
}

TEST(Mix, EndpointsAndMiddle) {
  PlaneF out;
  ASSERT_TRUE(mix(pixel(0, 0, 0, 0), pixel(1, 1, 1, 1), 0.25f, out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.25f);
  EXPECT_FLOAT_EQ(out.data[3], 0.25f);
  ASSERT_TRUE(mix(pixel(0.2f, 0, 0, 1), pixel(1, 1, 1, 1), 0.0f, out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.2f);
}

TEST(Mix, FactorOutOfRangeIsRejected) {
  PlaneF out;
  Status s = mix(pixel(0, 0, 0, 0), pixel(1, 1, 1, 1), 1.5f, out);
  EXPECT_EQ(s.kind(), ErrorKind::Usage);
  EXPECT_NE(s.message().find("factor"), std::string::npos);
}

TEST(Blend, SizeMismatchNamesBothSizes) {
  PlaneF out;
  Status s = over(PlaneF(2, 2, 4), PlaneF(3, 2, 4), out);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_NE(s.message().find("2x2 vs 3x2"), std::string::npos) << s.message();
}

TEST(Colorize, PremultipliesColourByCoverage) {
  PlaneF cov(2, 1, 1);
  cov.data = {0.5f, 1.0f};
  const float red[3] = {1, 0, 0};
  PlaneF out;
  ASSERT_TRUE(colorize(cov, red, out).ok());
  EXPECT_FLOAT_EQ(out.data[0], 0.5f);
  EXPECT_FLOAT_EQ(out.data[3], 0.5f);
  EXPECT_FLOAT_EQ(out.data[4], 1.0f);
  EXPECT_FLOAT_EQ(out.data[7], 1.0f);
}
