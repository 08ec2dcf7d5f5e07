// detect_ink on synthetic G-buffers whose answer is known by construction.
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "filters_test_util.h"

using inkwell::Mask;
using inkwell::PlaneF;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::filters::KernelKind;
using inkwell::test::constant_normals;
using inkwell::test::make_gbuffer;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kW = 16, kH = 10;

InkParams only(bool silhouette, bool crease) {
  InkParams p;
  p.silhouette = silhouette;
  p.crease = crease;
  return p;
}

// Depth `near` for x < 8 (or y < 5), `far` beyond.
PlaneF depth_step(double near, double far, bool along_x) {
  PlaneF d(kW, kH, 1);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) d.at(x, y) = static_cast<float>((along_x ? x < kW / 2 : y < kH / 2) ? near : far);
  return d;
}

// (0,0,1) on one side, the same rotated by `deg` about y on the other.
PlaneF normal_step(double deg, bool along_x) {
  PlaneF n = constant_normals(kW, kH, 0, 0, 1);
  const double t = deg * kPi / 180;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (along_x ? x >= kW / 2 : y >= kH / 2) {
        n.at(x, y, 0) = static_cast<float>(std::sin(t));
        n.at(x, y, 2) = static_cast<float>(std::cos(t));
      }
  return n;
}

// 1 on the two pixel lines either side of the step, 0 elsewhere.
bool on_step(int x, int y, bool along_x) {
  const int pos = along_x ? x : y, mid = along_x ? kW / 2 : kH / 2;
  return pos == mid - 1 || pos == mid;
}

void expect_step_line(const PlaneF& m, bool along_x, bool line) {
  ASSERT_TRUE(m.same_size(kW, kH));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) EXPECT_EQ(m.at(x, y), (line && on_step(x, y, along_x)) ? 1.f : 0.f) << x << "," << y;
}

// A 4x4 valid square at [3, 6]^2 in a 10x10 buffer; background depth `bg`.
inkwell::gbuffer::GBuffer square_on_background(float bg) {
  const int n = 10;
  Mask valid(n, n, 1, 0);
  PlaneF depth(n, n, 1, bg);
  PlaneF normal(n, n, 3, 0.f);  // background normals are (0,0,0), as Blender writes them
  for (int y = 3; y <= 6; ++y)
    for (int x = 3; x <= 6; ++x) {
      valid.at(x, y) = 1;
      depth.at(x, y) = 5.f;
      normal.at(x, y, 2) = 1.f;
    }
  return make_gbuffer(n, n, depth, normal, valid);
}

}  // namespace

TEST(InkCrease, TwoPlaneNormalFieldAgainstSixtyDegrees) {
  for (bool along_x : {true, false})
    for (double deg : {30.0, 59.0, 61.0, 90.0}) {
      SCOPED_TRACE(std::to_string(deg) + (along_x ? " deg, step along x" : " deg, step along y"));
      auto gb = make_gbuffer(kW, kH, {}, normal_step(deg, along_x));
      InkMasks m;
      ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, only(false, true)).ok());
      EXPECT_TRUE(m.silhouette.empty());
      expect_step_line(m.crease, along_x, deg > 60);
      EXPECT_EQ(m.coverage.data, m.crease.data);
    }
}

// The step normalisation makes the threshold mean the same angle for every kernel.
TEST(InkCrease, ThresholdMeansTheSameAngleForEveryKernel) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    InkParams p = only(false, true);
    p.kernel = kind;
    for (double deg : {59.0, 61.0}) {
      auto gb = make_gbuffer(kW, kH, {}, normal_step(deg, true));
      InkMasks m;
      ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
      expect_step_line(m.crease, true, deg > 60);
    }
  }
}

// 10 % at depth 1 and at depth 1000 draw the same two lines: |grad| / d is 0.1 on the
// near side and 0.1 / 1.1 = 0.091 on the far side, both above 0.05; 1 % reads 0.01.
TEST(InkSilhouette, RelativeDepthStepIsScaleInvariant) {
  for (bool along_x : {true, false})
    for (KernelKind kind : inkwell::test::all_kinds()) {
      SCOPED_TRACE(inkwell::filters::to_string(kind));
      InkParams p = only(true, false);
      p.kernel = kind;
      for (double base : {1.0, 1000.0}) {
        InkMasks ten, one;
        ASSERT_TRUE(inkwell::filters::detect_ink(make_gbuffer(kW, kH, depth_step(base, 1.1 * base, along_x), {}), ten, p).ok());
        ASSERT_TRUE(inkwell::filters::detect_ink(make_gbuffer(kW, kH, depth_step(base, 1.01 * base, along_x), {}), one, p).ok());
        expect_step_line(ten.silhouette, along_x, true);
        expect_step_line(one.silhouette, along_x, false);
        EXPECT_TRUE(ten.crease.empty());
      }
    }
}

// Valid [3, 6]^2: the line is every pixel with an 8-neighbour on the other side,
// i.e. [2, 7]^2 minus [4, 5]^2 (one ring outside, one ring inside).
TEST(InkSilhouette, BackgroundBoundaryIsTwoPixelsCentredOnTheEdge) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    InkParams p;
    p.kernel = kind;
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(square_on_background(1e10f), m, p).ok());
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        const bool ring = x >= 2 && x <= 7 && y >= 2 && y <= 7 && !(x >= 4 && x <= 5 && y >= 4 && y <= 5);
        EXPECT_EQ(m.silhouette.at(x, y), ring ? 1.f : 0.f) << x << "," << y;
        EXPECT_EQ(m.crease.at(x, y), 0.f) << x << "," << y;
      }
  }
}

// Background depth is garbage: FLT_MAX (Inf after one float sum) and 0 give 1e10's answer.
TEST(InkSilhouette, BackgroundDepthNeverEntersTheGradient) {
  InkMasks ref;
  ASSERT_TRUE(inkwell::filters::detect_ink(square_on_background(1e10f), ref).ok());
  for (float bg : {FLT_MAX, -FLT_MAX, 0.f, 1e30f}) {
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(square_on_background(bg), m).ok());
    EXPECT_EQ(m.silhouette.data, ref.silhouette.data) << bg;
    EXPECT_EQ(m.coverage.data, ref.coverage.data) << bg;
  }
}

TEST(InkSilhouette, NonPositiveDepthOnSurfaceGivesNoDepthEdge) {
  // A jump from -1 to 1 and from 0 to 1: no relative scale on the <= 0 side.
  for (double near : {-1.0, 0.0}) {
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(make_gbuffer(kW, kH, depth_step(near, 1.0, true), {}), m,
                                             only(true, false)).ok());
    for (int y = 0; y < kH; ++y) {
      EXPECT_EQ(m.silhouette.at(kW / 2 - 1, y), 0.f);  // the <= 0 side
      EXPECT_EQ(m.silhouette.at(kW / 2, y), 1.f);      // |grad| / 1 is 2 or 1
    }
  }
}

TEST(InkCrease, BackgroundNormalsNeverProduceCrease) {
  auto gb = square_on_background(1e10f);
  InkMasks m;
  ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, only(false, true)).ok());
  EXPECT_EQ(inkwell::test::count_ones(m.crease), 0u);
  EXPECT_EQ(inkwell::test::count_ones(m.coverage), 0u);
}

TEST(InkCrease, SilhouettePixelsAreNotCrease) {
  auto gb = make_gbuffer(kW, kH, depth_step(1, 2, true), normal_step(90, true));
  InkMasks m;
  ASSERT_TRUE(inkwell::filters::detect_ink(gb, m).ok());
  expect_step_line(m.silhouette, true, true);
  expect_step_line(m.crease, true, false);
  EXPECT_EQ(m.coverage.data, m.silhouette.data);
}

TEST(Ink, CoverageIsTheUnionOfTheEnabledMasks) {
  // Depth step along x, 90 deg normal step along y: two crossing lines.
  auto gb = make_gbuffer(kW, kH, depth_step(1, 2, true), normal_step(90, false));
  InkMasks m;
  ASSERT_TRUE(inkwell::filters::detect_ink(gb, m).ok());
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool sil = on_step(x, y, true), cre = on_step(x, y, false) && !sil;
      EXPECT_EQ(m.silhouette.at(x, y), sil ? 1.f : 0.f);
      EXPECT_EQ(m.crease.at(x, y), cre ? 1.f : 0.f);
      EXPECT_EQ(m.coverage.at(x, y), (sil || cre) ? 1.f : 0.f);
    }
}

TEST(Ink, BothTypesOffGiveEmptyCoverage) {
  InkMasks m;
  ASSERT_TRUE(inkwell::filters::detect_ink(make_gbuffer(3, 2, {}, {}), m, only(false, false)).ok());
  EXPECT_TRUE(m.silhouette.empty());
  EXPECT_TRUE(m.crease.empty());
  ASSERT_TRUE(m.coverage.same_size(3, 2));
  EXPECT_EQ(inkwell::test::count_ones(m.coverage), 0u);
}

TEST(Ink, EmptyValidMaskMeansEverythingIsSurface) {
  auto gb = make_gbuffer(kW, kH, depth_step(1, 2, true), {});
  gb.valid = {};
  InkMasks m;
  ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, only(true, false)).ok());
  expect_step_line(m.silhouette, true, true);
}

// Planes the params do not need are never read: poison them with NaN.
TEST(Ink, UnneededPlanesAreNotRead) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  InkMasks m;
  auto crease_only = make_gbuffer(kW, kH, PlaneF(kW, kH, 1, nan), normal_step(90, true));
  ASSERT_TRUE(inkwell::filters::detect_ink(crease_only, m, only(false, true)).ok());
  expect_step_line(m.crease, true, true);
  auto silhouette_only = make_gbuffer(kW, kH, depth_step(1, 2, true), PlaneF(kW, kH, 3, nan));
  ASSERT_TRUE(inkwell::filters::detect_ink(silhouette_only, m, only(true, false)).ok());
  expect_step_line(m.silhouette, true, true);
}

TEST(Ink, SemanticsFollowTheParams) {
  using V = std::vector<std::string>;
  EXPECT_EQ(inkwell::filters::ink_semantics(only(true, true)), (V{"depth", "normal"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(only(true, false)), (V{"depth"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(only(false, true)), (V{"normal"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(only(false, false)), V{});
}

TEST(Ink, TinyBuffersWorkAndStayFinite) {
  for (KernelKind kind : inkwell::test::all_kinds())
    for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 7}, std::pair{7, 1}, std::pair{2, 1}}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " " + inkwell::filters::to_string(kind));
      // Depth steps 10 % along the long axis (Sobel5's outer taps read 1/3 of it: no line); normals turn 90 deg across the same place.
      PlaneF d(w, h, 1, 1.f);
      PlaneF n = constant_normals(w, h, 0, 0, 1);
      const int len = std::max(w, h);
      for (int i = len / 2; i < len && len > 1; ++i) {
        const int x = w > 1 ? i : 0, y = w > 1 ? 0 : i;
        d.at(x, y) = 1.1f;
        n.at(x, y, 0) = 1.f;
        n.at(x, y, 2) = 0.f;
      }
      InkParams p;
      p.kernel = kind;
      InkMasks m;
      ASSERT_TRUE(inkwell::filters::detect_ink(make_gbuffer(w, h, d, n), m, p).ok());
      for (const PlaneF* plane : {&m.silhouette, &m.crease, &m.coverage}) {
        ASSERT_TRUE(plane->same_size(w, h));
        EXPECT_TRUE(inkwell::test::is_binary(*plane));
      }
      // The two pixels either side of the step are silhouette; nothing else is.
      for (int i = 0; i < len; ++i) {
        const int x = w > 1 ? i : 0, y = w > 1 ? 0 : i;
        const bool line = len > 1 && (i == len / 2 - 1 || i == len / 2);
        EXPECT_EQ(m.silhouette.at(x, y), line ? 1.f : 0.f) << i;
        EXPECT_EQ(m.crease.at(x, y), 0.f) << i;
      }
    }
}
