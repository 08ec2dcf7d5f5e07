#include <inkwell/compositor/blend.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <vector>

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

// In place gives over's values bit for bit, huge values saturating alike, and the same error.
TEST(Over, InPlaceEqualsOverBitForBit) {
  PlaneF fg(37, 5, 4), bg(37, 5, 4);
  for (size_t i = 0; i < fg.data.size(); ++i) {
    fg.data[i] = static_cast<float>((i * 7919) % 1000) / 997.0f;
    bg.data[i] = static_cast<float>((i * 104729) % 1000) / 991.0f;
  }
  fg.data[0] = 3e38f;  // saturates at FLT_MAX in both
  bg.data[0] = 3e38f;
  fg.data[3] = -1.0f;
  PlaneF expected;
  ASSERT_TRUE(over(fg, bg, expected).ok());
  PlaneF in_place = fg;
  ASSERT_TRUE(over_in_place(in_place, bg).ok());
  EXPECT_EQ(in_place.data, expected.data);
  EXPECT_NE(in_place.data, fg.data);  // it did change fg
  // Both against the formula, worked out here per pixel: saturate(f + b (1 - f.a)).
  for (size_t p = 0; p < fg.pixel_count(); ++p)
    for (int c = 0; c < 4; ++c) {
      const float want = std::clamp(fg.data[p * 4 + c] + bg.data[p * 4 + c] * (1.0f - fg.data[p * 4 + 3]),
                                    -FLT_MAX, FLT_MAX);
      ASSERT_EQ(in_place.data[p * 4 + c], want) << "pixel " << p << " channel " << c;
    }
  PlaneF small(2, 2, 4);
  const auto a = over_in_place(small, bg), b = over(small, bg, expected);
  EXPECT_FALSE(a.ok());
  EXPECT_EQ(a.message(), b.message());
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

// colorize_stack is successive colorize_over calls in one pass: bit for bit the same image, on
// layers with zero, partial, full and out-of-range coverage, over a non-trivial start image
// (overlapping coloured layers, and the zero-coverage skip next to non-zero pixels).
TEST(ColorizeStack, EqualsSuccessiveColorizeOverBitForBit) {
  const int w = 37, h = 23;
  PlaneF start(w, h, 4);
  for (size_t i = 0; i < start.data.size(); ++i) start.data[i] = static_cast<float>((i * 7919) % 1000) / 1000.f;
  std::vector<PlaneF> masks;
  for (int t = 0; t < 4; ++t) {
    PlaneF m(w, h, 1, 0.f);
    for (size_t i = 0; i < m.data.size(); ++i) {
      const size_t k = (i * (3 + t) + static_cast<size_t>(t)) % 11;
      m.data[i] = k < 5 ? 0.f : k == 10 ? 1.5f : static_cast<float>(k) / 9.f;  // 0, (0, 1], > 1
    }
    masks.push_back(m);
  }
  const float rgb[4][3] = {{0, 0, 0}, {1, 1, 1}, {0.2f, 0.5f, 0.9f}, {3, -1, 0.5f}};
  PlaneF expected = start, stacked = start;
  std::vector<ColorLayer> layers;
  for (int t = 0; t < 4; ++t) {
    ASSERT_TRUE(colorize_over(masks[static_cast<size_t>(t)], rgb[t], expected).ok());
    ColorLayer l;
    l.coverage = &masks[static_cast<size_t>(t)];
    for (int c = 0; c < 3; ++c) l.rgb[c] = rgb[t][c];
    layers.push_back(l);
  }
  ASSERT_TRUE(colorize_stack(layers, stacked).ok());
  EXPECT_EQ(stacked.data, expected.data);
  EXPECT_NE(stacked.data, start.data);
  ASSERT_TRUE(colorize_stack({}, stacked).ok());  // no layer: unchanged
  EXPECT_EQ(stacked.data, expected.data);
  PlaneF small(3, 3, 1, 0.f);
  EXPECT_FALSE(colorize_stack({{&small, {0, 0, 0}}}, stacked).ok());  // wrong size: refused
}

// colorize_rect is colorize_over of a coverage that is zero outside the rectangle, bit for bit,
// with the rectangle's rows `stride` apart (wider than the rectangle here); rectangles outside
// the image are refused with their size and place named.
TEST(ColorizeRect, EqualsColorizeOverOfTheZeroPaddedCoverage) {
  const int w = 300, h = 9, x0 = 17, y0 = 2, rw = 270, rh = 5;  // wider than one 256-pixel span
  const size_t stride = rw + 3;
  PlaneF start(w, h, 4);
  for (size_t i = 0; i < start.data.size(); ++i) start.data[i] = static_cast<float>((i * 7919) % 1000) / 1000.f;
  std::vector<float> rect(stride * rh, -7.f);  // the padding beyond each row must not be read
  PlaneF full(w, h, 1, 0.f);
  for (int y = 0; y < rh; ++y)
    for (int x = 0; x < rw; ++x) {
      const size_t k = static_cast<size_t>(x * 13 + y * 7) % 11;
      const float c = k < 6 ? 0.f : k == 10 ? 1.5f : static_cast<float>(k) / 9.f;
      rect[static_cast<size_t>(y) * stride + x] = c;
      full.at(x0 + x, y0 + y) = c;
    }
  const float rgb[3] = {0.2f, 0.5f, 0.9f};
  PlaneF expected = start, painted = start;
  ASSERT_TRUE(colorize_over(full, rgb, expected).ok());
  ASSERT_TRUE(colorize_rect({rect.data(), stride, x0, y0, rw, rh}, rgb, painted).ok());
  EXPECT_EQ(painted.data, expected.data);
  EXPECT_NE(painted.data, start.data);
  const Status s = colorize_rect({rect.data(), stride, x0 + 20, y0, rw, rh}, rgb, painted);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("270x5 at (37, 2)"), std::string::npos) << s.message();
  EXPECT_EQ(painted.data, expected.data);  // refused: untouched
}
