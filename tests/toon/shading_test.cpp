// Cel bands and the Gooch ramp against hand-derived values at the hard points.
#include <inkwell/toon/shading.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace inkwell::toon {
namespace {

TEST(CelBand, OneToneIsAlwaysTheLightBand) {
  CelParams p;
  p.tones = 1;
  for (float nl : {-1.f, 0.f, 0.3f, 1.f, std::numeric_limits<float>::quiet_NaN()}) EXPECT_EQ(cel_band(nl, p), 1);
}

TEST(CelBand, TwoTonesSplitAtTheThresholdWhichTakesTheUpperBand) {
  CelParams p;
  p.tones = 2;
  p.dark_below = 0.25f;
  EXPECT_EQ(cel_band(-1.f, p), 0);
  EXPECT_EQ(cel_band(0.f, p), 0);
  EXPECT_EQ(cel_band(std::nextafter(0.25f, 0.f), p), 0);
  EXPECT_EQ(cel_band(0.25f, p), 1);
  EXPECT_EQ(cel_band(1.f, p), 1);
  // Two tones never report the highlight band, even at N.L = 1 >= highlight_at.
  p.highlight_at = 0.5f;
  EXPECT_EQ(cel_band(1.f, p), 1);
}

TEST(CelBand, ThreeTonesAndOutOfRangeInputsStayInRange) {
  CelParams p;
  p.tones = 3;
  p.dark_below = 0.f;
  p.highlight_at = 0.9f;
  EXPECT_EQ(cel_band(-1.f, p), 0);
  EXPECT_EQ(cel_band(0.f, p), 1);
  EXPECT_EQ(cel_band(0.9f, p), 2);
  EXPECT_EQ(cel_band(1.f, p), 2);
  EXPECT_EQ(cel_band(7.f, p), 2);
  EXPECT_EQ(cel_band(-7.f, p), 0);
  EXPECT_EQ(cel_band(std::numeric_limits<float>::quiet_NaN(), p), 0);
  EXPECT_EQ(cel_band(std::numeric_limits<float>::infinity(), p), 2);
}

TEST(CelShade, BandsScaleTheBaseColour) {
  CelParams p;
  p.tones = 3;
  p.dark = {0.5f, 0.25f, 0.f};
  p.light = {1.f, 1.f, 1.f};
  p.highlight = {0.9f, 0.8f, 0.7f};
  const Rgb kd{0.2f, 0.4f, 0.8f};
  const Rgb d = cel_shade(-0.5f, kd, p), l = cel_shade(0.5f, kd, p), h = cel_shade(1.f, kd, p);
  EXPECT_FLOAT_EQ(d[0], 0.1f);
  EXPECT_FLOAT_EQ(d[1], 0.1f);
  EXPECT_FLOAT_EQ(d[2], 0.f);
  EXPECT_FLOAT_EQ(l[2], 0.8f);
  EXPECT_FLOAT_EQ(h[0], 0.9f);
  EXPECT_FLOAT_EQ(h[2], 0.7f);
}

TEST(CelBand, RaisingTheDarkThresholdNeverShrinksTheDarkSet) {
  // Sweep: on a dense set of N.L values the dark count is monotone in dark_below.
  CelParams p;
  p.tones = 2;
  int previous = -1;
  for (int t = -10; t <= 10; ++t) {
    p.dark_below = t / 10.f;
    int dark = 0;
    for (int i = 0; i <= 2000; ++i) dark += cel_band(-1.f + i / 1000.f, p) == 0;
    EXPECT_GE(dark, previous) << "dark_below " << p.dark_below;
    previous = dark;
  }
  EXPECT_EQ(previous, 2000);  // dark_below = 1: all but N.L = 1 are dark
}

TEST(Gooch, EndsOfTheRampAreThePapersCoolAndWarmColours) {
  const GoochParams p;  // b = y = 0.4, alpha 0.2, beta 0.6
  const Rgb kd{0.5f, 0.25f, 1.f};
  // N.L = -1: k_cool = (0, 0, 0.4) + 0.2 kd = (0.1, 0.05, 0.6).
  const Rgb cool = gooch_shade(-1.f, 0.f, kd, p);
  EXPECT_NEAR(cool[0], 0.1f, 1e-6f);
  EXPECT_NEAR(cool[1], 0.05f, 1e-6f);
  EXPECT_NEAR(cool[2], 0.6f, 1e-6f);
  // N.L = 1: k_warm = (0.4, 0.4, 0) + 0.6 kd = (0.7, 0.55, 0.6).
  const Rgb warm = gooch_shade(1.f, 0.f, kd, p);
  EXPECT_NEAR(warm[0], 0.7f, 1e-6f);
  EXPECT_NEAR(warm[1], 0.55f, 1e-6f);
  EXPECT_NEAR(warm[2], 0.6f, 1e-6f);
  // N.L = 0: the midpoint (0.4, 0.3, 0.6).
  const Rgb mid = gooch_shade(0.f, 0.f, kd, p);
  EXPECT_NEAR(mid[0], 0.4f, 1e-6f);
  EXPECT_NEAR(mid[1], 0.3f, 1e-6f);
  EXPECT_NEAR(mid[2], 0.6f, 1e-6f);
}

TEST(Gooch, NanAndOutOfRangeReadTheEnds) {
  EXPECT_EQ(gooch_t(std::numeric_limits<float>::quiet_NaN()), 0.f);
  EXPECT_EQ(gooch_t(-3.f), 0.f);
  EXPECT_EQ(gooch_t(3.f), 1.f);
  EXPECT_EQ(gooch_t(0.f), 0.5f);
}

TEST(Gooch, RampTexelsSampleTheSameLine) {
  GoochParams p;
  p.ramp_size = 5;
  const auto t = gooch_ramp_texels(p);
  ASSERT_EQ(t.size(), 20u);
  // Texel 0 = t 0: tint (0, 0, b), weight alpha; texel 4 = t 1: (y, y, 0), beta; texel 2 = midpoint.
  EXPECT_FLOAT_EQ(t[2], 0.4f);
  EXPECT_FLOAT_EQ(t[3], 0.2f);
  EXPECT_FLOAT_EQ(t[16], 0.4f);
  EXPECT_FLOAT_EQ(t[18], 0.f);
  EXPECT_FLOAT_EQ(t[19], 0.6f);
  EXPECT_FLOAT_EQ(t[8], 0.2f);
  EXPECT_FLOAT_EQ(t[11], 0.4f);
}

TEST(Gooch, HighlightHandlesZeroShininessAndBackFacingHalfVectors) {
  GoochParams p;
  p.highlight = true;
  p.shininess = 0;
  const Rgb kd{0, 0, 0};
  // N.L = 1 with kd 0: warm tint (0.4, 0.4, 0); shininess 0 adds exactly 1 where N.H > 0.
  EXPECT_NEAR(gooch_shade(1.f, 0.5f, kd, p)[0], 1.4f, 1e-6f);
  EXPECT_NEAR(gooch_shade(1.f, 0.f, kd, p)[0], 0.4f, 1e-6f);
  EXPECT_NEAR(gooch_shade(1.f, -1.f, kd, p)[0], 0.4f, 1e-6f);
  p.shininess = 2;
  EXPECT_NEAR(gooch_shade(1.f, 0.5f, kd, p)[0], 0.4f + 0.25f, 1e-6f);
  EXPECT_NEAR(gooch_shade(1.f, 1.5f, kd, p)[0], 1.4f, 1e-6f);  // N.H clamped to 1
}

TEST(ShadingParams, ValidateNamesTheField) {
  CelParams c;
  c.tones = 4;
  EXPECT_NE(validate(c).message().find("tones = 4"), std::string::npos);
  c = {};
  c.highlight_at = 0.1f;  // below dark_below 0.3
  EXPECT_NE(validate(c).message().find("highlight_at"), std::string::npos);
  GoochParams g;
  g.b = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(validate(g).message().find("gooch: b"), std::string::npos);
  EXPECT_TRUE(validate(GoochParams{}).ok());
  EXPECT_TRUE(validate(CelParams{}).ok());
}

TEST(ShadingParams, MessagesNameFieldValueAndRange) {
  CelParams c;
  c.tones = 4;
  EXPECT_EQ(validate(c).message(), "cel: tones = 4 is outside [1, 3]");
  c = {};
  c.highlight_at = 0.1f;
  EXPECT_EQ(validate(c).message(), "cel: highlight_at = 0.1 is below dark_below = 0.3");
  c = {};
  c.dark = {0.4f, -1.f, 0.45f};
  EXPECT_EQ(validate(c).message(), "cel: dark = (0.4, -1, 0.45) has a component outside [0, 65504]");
  GoochParams g;
  g.ramp_size = 1;
  EXPECT_EQ(validate(g).message(), "gooch: ramp_size = 1 is outside [2, 4096]");
}

TEST(ShadingGlsl, TheSharedTextIsTheOneCompiledHere) {
  const std::string text = shading_glsl();
  EXPECT_NE(text.find("int cel_band(float n_dot_l"), std::string::npos);
  EXPECT_NE(text.find("vec4 gooch_ramp("), std::string::npos);
}

}  // namespace
}  // namespace inkwell::toon
