// Bad input fails with the expected kind and message (STYLE.md §4, §7 "error").
#include <inkwell/filters/ink.h>
#include <inkwell/filters/sobel.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <limits>

#include "filters_test_util.h"

using inkwell::ErrorKind;
using inkwell::PlaneF;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::test::make_gbuffer;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

TEST(SobelError, NaNInputIsAnInputErrorNamingThePixel) {
  PlaneF src(4, 3, 2, 1.f);
  src.at(2, 1, 1) = kNaN;
  PlaneF gx(1, 1, 1, 7.f), gy;
  const auto s = inkwell::filters::sobel(src, gx, gy);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "sobel: input value nan at pixel (2, 1) channel 1");
  EXPECT_EQ(gx.data, std::vector<float>{7.f});  // outputs untouched
}

TEST(SobelError, InfInputIsAnInputError) {
  PlaneF src(3, 3, 1, 0.f);
  src.at(0, 2) = -kInf;
  PlaneF mag;
  const auto s = inkwell::filters::sobel_magnitude(src, mag);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "sobel: input value -inf at pixel (0, 2) channel 0");
}

TEST(SobelError, OverflowOfAFiniteInputIsReported) {
  PlaneF src(4, 4, 1, -FLT_MAX);
  for (int y = 0; y < 4; ++y) src.at(3, y) = FLT_MAX;
  PlaneF gx, gy;
  const auto s = inkwell::filters::sobel(src, gx, gy);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_NE(s.message().find("overflowed float"), std::string::npos) << s.message();
  EXPECT_TRUE(gx.empty());
}

TEST(SobelError, EmptyOrMalformedPlaneIsRejected) {
  PlaneF gx, gy;
  const auto empty = inkwell::filters::sobel(PlaneF{}, gx, gy);
  EXPECT_EQ(empty.kind(), ErrorKind::Input);
  EXPECT_EQ(empty.message(), "sobel: the input plane is empty (0x0x1)");
  PlaneF short_data(3, 3, 1);
  short_data.data.pop_back();
  EXPECT_EQ(inkwell::filters::sobel(short_data, gx, gy).message(), "sobel: the plane is 3x3x1 but holds 8 values");
  PlaneF no_channels(2, 2, 1);
  no_channels.channels = 0;
  EXPECT_EQ(inkwell::filters::sobel(no_channels, gx, gy).kind(), ErrorKind::Usage);
}

TEST(SobelError, SameOutputPlaneTwiceIsAUsageError) {
  PlaneF src(3, 3, 1, 0.f), g;
  const auto s = inkwell::filters::sobel(src, g, g);
  EXPECT_EQ(s.kind(), ErrorKind::Usage);
  EXPECT_EQ(s.message(), "sobel: gx and gy must be different planes");
}

TEST(InkError, MissingNormalPlaneNamesIt) {
  auto gb = make_gbuffer(4, 4, PlaneF(4, 4, 1, 1.f), {});
  InkMasks m;
  const auto s = inkwell::filters::detect_ink(gb, m);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "ink: needs the normal plane (crease is on)");
}

TEST(InkError, MissingDepthPlaneNamesIt) {
  auto gb = make_gbuffer(4, 4, {}, inkwell::test::constant_normals(4, 4, 0, 0, 1));
  InkMasks m;
  const auto s = inkwell::filters::detect_ink(gb, m);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "ink: needs the depth plane (silhouette is on)");
}

TEST(InkError, MisSizedPlanesAreInputErrors) {
  InkMasks m;
  auto gb = make_gbuffer(4, 4, PlaneF(4, 3, 1, 1.f), inkwell::test::constant_normals(4, 4, 0, 0, 1));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the depth plane is 4x3x1, expected 4x4x1");
  gb = make_gbuffer(4, 4, PlaneF(4, 4, 1, 1.f), PlaneF(4, 4, 4, 0.f));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the normal plane is 4x4x4, expected 4x4x3");
  gb = make_gbuffer(4, 4, PlaneF(4, 4, 1, 1.f), inkwell::test::constant_normals(4, 4, 0, 0, 1));
  gb.valid = inkwell::Mask(2, 2, 1, 1);
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the valid mask is 2x2x1, expected 4x4x1");
  gb = inkwell::gbuffer::GBuffer{};
  const auto s = inkwell::filters::detect_ink(gb, m);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "ink: the G-buffer is empty (0x0)");
}

// The reader guarantees finite planes; a NaN on a surface is reported, not filtered away.
TEST(InkError, NonFiniteDepthOnASurfaceIsAnInputError) {
  PlaneF d(5, 5, 1, 1.f);
  d.at(1, 3) = kNaN;
  InkMasks m;
  m.coverage = PlaneF(1, 1, 1, 0.5f);
  const auto s = inkwell::filters::detect_ink(make_gbuffer(5, 5, d, {}), m, [] {
    InkParams p;
    p.crease = false;
    return p;
  }());
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "ink: depth: sobel: input value nan at pixel (1, 3) channel 0");
  EXPECT_EQ(m.coverage.data, std::vector<float>{0.5f});  // out untouched
}

TEST(InkParamsValidate, DefaultsAreValid) { EXPECT_TRUE(inkwell::filters::validate(InkParams{}).ok()); }

TEST(InkParamsValidate, MessagesNameFieldValueAndRange) {
  auto message = [](auto edit) {
    InkParams p;
    edit(p);
    const auto s = inkwell::filters::validate(p);
    EXPECT_EQ(s.kind(), ErrorKind::Usage);
    return s.message();
  };
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = 200; }), "ink: crease_deg = 200 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = 180; }), "ink: crease_deg = 180 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = 0; }), "ink: crease_deg = 0 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = kNaN; }), "ink: crease_deg = nan is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.depth_threshold = 0; }), "ink: depth_threshold = 0 is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_threshold = 10.5f; }),
            "ink: depth_threshold = 10.5 is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_threshold = -kInf; }),
            "ink: depth_threshold = -inf is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.kernel = static_cast<inkwell::filters::KernelKind>(9); }),
            "ink: kernel = 9 is not one of sobel3, sobel5, scharr3, prewitt3");
  InkParams edge;
  edge.depth_threshold = 10;
  edge.crease_deg = 179.9f;
  EXPECT_TRUE(inkwell::filters::validate(edge).ok());
}

TEST(InkParamsValidate, DetectInkRefusesInvalidParams) {
  InkParams p;
  p.crease_deg = 200;
  InkMasks m;
  auto gb = make_gbuffer(4, 4, PlaneF(4, 4, 1, 1.f), inkwell::test::constant_normals(4, 4, 0, 0, 1));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m, p).message(), "ink: crease_deg = 200 is outside (0, 180)");
}
