// Bad input fails with the expected kind and message (STYLE.md §4, §7 "error").
#include <inkwell/filters/ink.h>
#include <inkwell/filters/sobel.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <limits>
#include <string>
#include <vector>

#include <inkwell/test/filters_test_util.h>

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

namespace {

inkwell::gbuffer::GBuffer good_gbuffer(int w = 4, int h = 4) {
  return make_gbuffer(w, h, PlaneF(w, h, 1, 1.f), inkwell::test::constant_normals(w, h, 0, 0, 1));
}

InkParams types(bool silhouette, bool border, bool crease) {
  InkParams p;
  p.silhouette = silhouette;
  p.border = border;
  p.crease = crease;
  return p;
}

}  // namespace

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
  for (const InkParams& p : {InkParams{}, types(true, false, false), types(false, true, false)}) {
    const auto s = inkwell::filters::detect_ink(gb, m, p);
    EXPECT_EQ(s.kind(), ErrorKind::Input);
    EXPECT_EQ(s.message(), "ink: needs the depth plane (silhouette or border is on)");
  }
  // Crease alone needs no depth.
  EXPECT_TRUE(inkwell::filters::detect_ink(gb, m, types(false, false, true)).ok());
}

TEST(InkError, MisSizedPlanesAreInputErrors) {
  InkMasks m;
  auto gb = make_gbuffer(4, 4, PlaneF(4, 3, 1, 1.f), inkwell::test::constant_normals(4, 4, 0, 0, 1));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the depth plane is 4x3x1, expected 4x4x1");
  gb = make_gbuffer(4, 4, PlaneF(4, 4, 2, 1.f), inkwell::test::constant_normals(4, 4, 0, 0, 1));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the depth plane is 4x4x2, expected 4x4x1");
  gb = make_gbuffer(4, 4, PlaneF(4, 4, 1, 1.f), PlaneF(4, 4, 4, 0.f));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the normal plane is 4x4x4, expected 4x4x3");
  gb = make_gbuffer(4, 4, PlaneF(4, 4, 1, 1.f), PlaneF(5, 4, 3, 0.f));
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the normal plane is 5x4x3, expected 4x4x3");
  gb = good_gbuffer();
  gb.planes[inkwell::gbuffer::kMaterialId] = PlaneF(3, 4, 1, 1.f);
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the material_id plane is 3x4x1, expected 4x4x1");
  gb = good_gbuffer();
  gb.planes[inkwell::gbuffer::kObjectId] = PlaneF(4, 4, 3, 1.f);
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the object_id plane is 4x4x3, expected 4x4x1");
  gb = good_gbuffer();
  gb.planes[inkwell::gbuffer::kDepth].data.pop_back();  // 4x4x1 that holds 15 values
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the depth plane is 4x4x1, expected 4x4x1");
  gb = good_gbuffer();
  gb.valid = inkwell::Mask(2, 2, 1, 1);
  EXPECT_EQ(inkwell::filters::detect_ink(gb, m).message(), "ink: the valid mask is 2x2x1, expected 4x4x1");
  gb = inkwell::gbuffer::GBuffer{};
  const auto s = inkwell::filters::detect_ink(gb, m);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "ink: the G-buffer is empty (0x0)");
}

// A plane the params do not read is not checked: a mis-sized material plane with material off is fine.
TEST(InkError, UnreadPlanesAreNotChecked) {
  auto gb = good_gbuffer();
  gb.planes[inkwell::gbuffer::kMaterialId] = PlaneF(3, 4, 1, 1.f);
  InkParams p;
  p.material = false;
  InkMasks m;
  EXPECT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
}

// The reader guarantees finite planes; a NaN normal on a surface is reported by the filter, and out
// stays untouched.
TEST(InkError, NonFiniteNormalOnASurfaceIsAnInputError) {
  auto gb = make_gbuffer(5, 5, PlaneF(5, 5, 1, 1.f), inkwell::test::constant_normals(5, 5, 0, 0, 1));
  gb.planes[inkwell::gbuffer::kNormal].at(1, 3, 0) = kNaN;
  InkMasks m;
  m.coverage = PlaneF(1, 1, 1, 0.5f);
  const auto s = inkwell::filters::detect_ink(gb, m, types(false, false, true));
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "ink: normal: sobel: input value nan at pixel (1, 3) channel 0");
  EXPECT_EQ(m.coverage.data, std::vector<float>{0.5f});  // out untouched
}

// detect_ink's filters run fused, in bands of rows (filters/src/band_filter.h), and fold the finite
// check into the same pass. The first non-finite value (row-major) must still be the one the
// plain separable_filter reports on the same plane, whichever band finds it first: the bad
// pixels below sit in different bands, the later row in the earlier-scheduled band.
namespace {
std::string separable_message(const PlaneF& src, const std::vector<float>& ax, const std::vector<float>& ay) {
  PlaneF out;
  return inkwell::filters::separable_filter(src, ax, ay, out).message();
}
}  // namespace

TEST(InkError, DepthFilterInputAndOverflowAreReportedAtTheFirstPixel) {
  const int w = 24, h = 70;
  for (const float tiny : {1e-39f, 3e-39f}) {  // 1/z is inf; 1/z is finite and its 2nd difference overflows
    PlaneF depth(w, h, 1, 1.f);
    depth.at(20, 50) = tiny;
    depth.at(3, 21) = tiny;
    depth.at(9, 66) = tiny;
    auto gb = make_gbuffer(w, h, depth, {});
    InkMasks m;
    const auto s = inkwell::filters::detect_ink(gb, m, types(true, false, false));
    ASSERT_EQ(s.kind(), ErrorKind::Input) << s.message();
    PlaneF inv(w, h, 1);
    for (size_t i = 0; i < inv.data.size(); ++i) inv.data[i] = 1.0f / depth.data[i];
    const auto k = inkwell::filters::kernel_weights(inkwell::filters::KernelKind::Sobel3);
    const std::vector<float> smooth = {0.25f, 0.5f, 0.25f};  // k.smoothing / its sum
    const std::string expected = separable_message(inv, k.second, smooth);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(s.message(), "ink: depth: " + expected) << "depth " << tiny;
  }
}

TEST(InkError, NormalFilterOverflowIsReportedAtTheFirstPixel) {
  const int w = 30, h = 70;
  auto normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
  normal.at(7, 52, 1) = 2e38f;  // finite, but twice it is not: the smoothing overflows
  normal.at(12, 40, 0) = 2e38f;
  auto gb = make_gbuffer(w, h, PlaneF(w, h, 1, 1.f), normal);
  InkMasks m;
  const auto s = inkwell::filters::detect_ink(gb, m, types(false, false, true));
  ASSERT_EQ(s.kind(), ErrorKind::Input) << s.message();
  // The first check detect_ink makes on normals: the + half along x (spread 2 px), smoothed along y.
  const auto k = inkwell::filters::kernel_weights(inkwell::filters::KernelKind::Sobel3);
  const auto halves = inkwell::filters::derivative_halves(k, InkParams{}.crease_span_px);
  EXPECT_EQ(s.message(), "ink: normal: " + separable_message(normal, halves.plus, k.smoothing));
  EXPECT_NE(s.message().find("overflowed float"), std::string::npos) << s.message();
}

// Packed formats refuse what they cannot encode, with the format named.
TEST(InkError, PackedFormatRefusesNonPositiveDepth) {
  auto gb = good_gbuffer();
  gb.planes[inkwell::gbuffer::kDepth].at(2, 1) = -1.f;
  InkParams p;
  p.format = inkwell::filters::GBufferFormat::Rgba16;
  InkMasks m;
  const auto s = inkwell::filters::detect_ink(gb, m, p);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message().rfind("ink: format rgba16", 0), 0u) << s.message();
}

TEST(InkParamsValidate, DefaultsAreValid) { EXPECT_TRUE(inkwell::filters::validate(InkParams{}).ok()); }

TEST(InkParamsValidate, BoundaryValuesAreValid) {
  auto ok = [](auto edit) {
    InkParams p;
    edit(p);
    return inkwell::filters::validate(p).ok();
  };
  EXPECT_TRUE(ok([](InkParams& p) { p.depth_rel = 10; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.depth_rel = 1e-7f; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.crease_deg = 179.9f; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.crease_deg = 0.01f; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.crease_span_px = 1; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.crease_span_px = 8; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.border_facing = 0; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.border_facing = 1; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.width_px = 0.5f; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.width_px = 64; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.width_ref_depth = 0; }));
  EXPECT_TRUE(ok([](InkParams& p) { p.width_ref_depth = 1e29f; }));
  for (auto k : inkwell::test::all_kinds()) EXPECT_TRUE(ok([k](InkParams& p) { p.kernel = k; }));
}

// Every field out of range: Usage error, "ink: <field> = <value> is outside <range>" (value as
// ostream prints the float widened to double, 6 significant digits; NaN fails every range).
TEST(InkParamsValidate, MessagesNameFieldValueAndRange) {
  auto message = [](auto edit) {
    InkParams p;
    edit(p);
    const auto s = inkwell::filters::validate(p);
    EXPECT_EQ(s.kind(), ErrorKind::Usage);
    return s.message();
  };
  EXPECT_EQ(message([](InkParams& p) { p.kernel = static_cast<inkwell::filters::KernelKind>(9); }),
            "ink: kernel = 9 is not one of sobel3, sobel5, scharr3, prewitt3");
  EXPECT_EQ(message([](InkParams& p) { p.kernel = static_cast<inkwell::filters::KernelKind>(-1); }),
            "ink: kernel = -1 is not one of sobel3, sobel5, scharr3, prewitt3");

  EXPECT_EQ(message([](InkParams& p) { p.depth_rel = 0; }), "ink: depth_rel = 0 is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_rel = -0.5f; }), "ink: depth_rel = -0.5 is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_rel = 10.5f; }), "ink: depth_rel = 10.5 is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_rel = -kInf; }), "ink: depth_rel = -inf is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_rel = kInf; }), "ink: depth_rel = inf is outside (0, 10]");
  EXPECT_EQ(message([](InkParams& p) { p.depth_rel = kNaN; }), "ink: depth_rel = nan is outside (0, 10]");

  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = 0; }), "ink: crease_deg = 0 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = 180; }), "ink: crease_deg = 180 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = 200; }), "ink: crease_deg = 200 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = -30; }), "ink: crease_deg = -30 is outside (0, 180)");
  EXPECT_EQ(message([](InkParams& p) { p.crease_deg = kNaN; }), "ink: crease_deg = nan is outside (0, 180)");

  EXPECT_EQ(message([](InkParams& p) { p.crease_span_px = 0; }), "ink: crease_span_px = 0 is outside [1, 8]");
  EXPECT_EQ(message([](InkParams& p) { p.crease_span_px = 9; }), "ink: crease_span_px = 9 is outside [1, 8]");
  EXPECT_EQ(message([](InkParams& p) { p.crease_span_px = -3; }), "ink: crease_span_px = -3 is outside [1, 8]");

  EXPECT_EQ(message([](InkParams& p) { p.border_facing = -0.25f; }),
            "ink: border_facing = -0.25 is outside [0, 1]");
  EXPECT_EQ(message([](InkParams& p) { p.border_facing = 1.5f; }), "ink: border_facing = 1.5 is outside [0, 1]");
  EXPECT_EQ(message([](InkParams& p) { p.border_facing = kNaN; }), "ink: border_facing = nan is outside [0, 1]");

  EXPECT_EQ(message([](InkParams& p) { p.width_px = 0.25f; }), "ink: width_px = 0.25 is outside [0.5, 64]");
  EXPECT_EQ(message([](InkParams& p) { p.width_px = 0; }), "ink: width_px = 0 is outside [0.5, 64]");
  EXPECT_EQ(message([](InkParams& p) { p.width_px = 65; }), "ink: width_px = 65 is outside [0.5, 64]");
  EXPECT_EQ(message([](InkParams& p) { p.width_px = kInf; }), "ink: width_px = inf is outside [0.5, 64]");
  EXPECT_EQ(message([](InkParams& p) { p.width_px = kNaN; }), "ink: width_px = nan is outside [0.5, 64]");

  EXPECT_EQ(message([](InkParams& p) { p.width_ref_depth = -1; }),
            "ink: width_ref_depth = -1 is outside [0, 1e30)");
  EXPECT_EQ(message([](InkParams& p) { p.width_ref_depth = 1e30f; }),
            "ink: width_ref_depth = 1e+30 is outside [0, 1e30)");
  EXPECT_EQ(message([](InkParams& p) { p.width_ref_depth = kInf; }),
            "ink: width_ref_depth = inf is outside [0, 1e30)");
  EXPECT_EQ(message([](InkParams& p) { p.width_ref_depth = kNaN; }),
            "ink: width_ref_depth = nan is outside [0, 1e30)");
}

// The first bad field in declaration order is the one reported.
TEST(InkParamsValidate, FirstBadFieldIsReported) {
  InkParams p;
  p.crease_deg = 200;
  p.width_px = 0;
  EXPECT_EQ(inkwell::filters::validate(p).message(), "ink: crease_deg = 200 is outside (0, 180)");
}

TEST(InkParamsValidate, DetectInkRefusesInvalidParams) {
  InkParams p;
  p.crease_span_px = 0;
  InkMasks m;
  m.coverage = PlaneF(1, 1, 1, 0.25f);
  const auto s = inkwell::filters::detect_ink(good_gbuffer(), m, p);
  EXPECT_EQ(s.kind(), ErrorKind::Usage);
  EXPECT_EQ(s.message(), "ink: crease_span_px = 0 is outside [1, 8]");
  EXPECT_EQ(m.coverage.data, std::vector<float>{0.25f});
}
