// detect_ink on synthetic G-buffers whose answer is derived by hand (in the comments)
// or by the double-precision reference in filters_test_util.h, never from the code's output.
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <inkwell/test/filters_test_util.h>

using inkwell::Mask;
using inkwell::PlaneF;
using inkwell::filters::detect_ink;
using inkwell::filters::detect_ink_in_bands;
using inkwell::filters::EdgeType;
using inkwell::filters::GBufferFormat;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::filters::KernelKind;
using inkwell::gbuffer::GBuffer;
using inkwell::test::check_masks;
using inkwell::test::constant_normals;
using inkwell::test::count_ones;
using inkwell::test::ink_only;
using inkwell::test::lines_of;
using inkwell::test::make_gbuffer;
using inkwell::test::styled_of;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kW = 16, kH = 10;  // steps sit between x = 7 | 8 (along x) or y = 4 | 5 (along y)

const std::vector<KernelKind> kThreeTap = {KernelKind::Sobel3, KernelKind::Scharr3, KernelKind::Prewitt3};

// Depth `first` for x < 8 (or y < 5), `second` beyond.
PlaneF depth_step(double first, double second, bool along_x) {
  PlaneF d(kW, kH, 1);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) d.at(x, y) = static_cast<float>((along_x ? x < kW / 2 : y < kH / 2) ? first : second);
  return d;
}

// Flat-shaded step: (0,0,1) before the step, the same rotated by `deg` about y (or x) beyond it.
PlaneF normal_step(double deg, bool along_x) {
  PlaneF n = constant_normals(kW, kH, 0, 0, 1);
  const double t = deg * kPi / 180;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (along_x ? x >= kW / 2 : y >= kH / 2) {
        n.at(x, y, along_x ? 0 : 1) = static_cast<float>(std::sin(t));
        n.at(x, y, 2) = static_cast<float>(std::cos(t));
      }
  return n;
}

// A plane of ids: `first` before the step, `second` beyond it.
PlaneF id_step(float first, float second, bool along_x) {
  PlaneF p(kW, kH, 1);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) p.at(x, y) = (along_x ? x < kW / 2 : y < kH / 2) ? first : second;
  return p;
}

// Expect `m` to be 1 exactly on the pixels whose coordinate along the step axis is in [lo, hi].
void expect_band(const PlaneF& m, bool along_x, int lo, int hi) {
  ASSERT_TRUE(m.same_size(kW, kH));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int pos = along_x ? x : y;
      EXPECT_EQ(m.at(x, y), (pos >= lo && pos <= hi) ? 1.f : 0.f) << "pixel " << x << "," << y;
    }
}
void expect_none(const PlaneF& m) { expect_band(m, true, 1, 0); }

InkMasks run(const GBuffer& gb, const InkParams& p) {
  InkMasks m;
  const auto s = detect_ink(gb, m, p);
  EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(check_masks(m, gb.width, gb.height), "");
  return m;
}

// A pinhole for the synthetic buffers: fx = fy = 16 px, centred.
inkwell::gbuffer::Intrinsics camera(int w, int h) { return {16.0, 16.0, w / 2.0, h / 2.0}; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Silhouette: depth jumps
// ---------------------------------------------------------------------------------------------

// 1/z steps from a = 1/z0 (x <= 7) to b = a / 1.1 (x >= 8). With [1, -2, 1] along the step and
// normalised smoothing across (constant across): D2(7) = a - 2a + b = b - a = -a / 11, so
// -D2 / (1/z) = 1/11 = 0.0909 > 0.01 on column 7, the nearer one; D2(8) = a - b > 0 on the far
// column (not a line). Scale-free: z0 = 1 and z0 = 1000 give the same ratio.
TEST(InkSilhouette, TenPercentStepMarksTheNearerColumnAtAnyDepth) {
  for (bool along_x : {true, false})
    for (KernelKind kind : kThreeTap)
      for (double z0 : {1.0, 1000.0})
        for (bool near_first : {true, false}) {
          SCOPED_TRACE(std::string(inkwell::filters::to_string(kind)) + " z0 " + std::to_string(z0) +
                       (along_x ? " along x" : " along y") + (near_first ? " near first" : " near second"));
          InkParams p = ink_only({EdgeType::Silhouette});
          p.kernel = kind;
          const double nz = z0, fz = 1.1 * z0;
          const InkMasks m = run(make_gbuffer(kW, kH, near_first ? depth_step(nz, fz, along_x)
                                                                 : depth_step(fz, nz, along_x), {}), p);
          const int nearer = near_first ? (along_x ? kW / 2 - 1 : kH / 2 - 1) : (along_x ? kW / 2 : kH / 2);
          expect_band(lines_of(m, EdgeType::Silhouette), along_x, nearer, nearer);
          for (EdgeType t : {EdgeType::Border, EdgeType::Crease, EdgeType::Material, EdgeType::Object})
            EXPECT_TRUE(lines_of(m, t).empty()) << inkwell::filters::to_string(t);
        }
}

// The threshold is the ratio itself: 1/11 = 0.090909 fires at depth_rel 0.0905 and not at 0.0913.
// A 0.5 % step reads 1 - 1/1.005 = 0.004975 < 0.01: no line at the default threshold.
TEST(InkSilhouette, ThresholdComparesTheRelativeSecondDifference) {
  for (double z0 : {1.0, 1000.0}) {
    InkParams p = ink_only({EdgeType::Silhouette});
    p.depth_rel = 0.0905f;
    expect_band(lines_of(run(make_gbuffer(kW, kH, depth_step(z0, 1.1 * z0, true), {}), p), EdgeType::Silhouette),
                true, 7, 7);
    p.depth_rel = 0.0913f;
    expect_none(lines_of(run(make_gbuffer(kW, kH, depth_step(z0, 1.1 * z0, true), {}), p), EdgeType::Silhouette));
    for (KernelKind kind : inkwell::test::all_kinds()) {
      p.depth_rel = 0.01f;
      p.kernel = kind;
      expect_none(lines_of(run(make_gbuffer(kW, kH, depth_step(z0, 1.005 * z0, true), {}), p),
                           EdgeType::Silhouette));
    }
  }
}

// Centre lines are 1 px for every kernel (ink.h). Sobel5's second difference [1, 0, -2, 0, 1]
// reads a - 2a + b = -a/11 on column 6 as well as on column 7 (its taps at x-2, x, x+2 straddle
// the step from both), so a 10 % step would give a 2 px line without the thinning.
TEST(InkSilhouette, Sobel5StepLineIsOnePixelWide) {
  InkParams p = ink_only({EdgeType::Silhouette});
  p.kernel = KernelKind::Sobel5;
  const InkMasks m = run(make_gbuffer(kW, kH, depth_step(1.0, 1.1, true), {}), p);
  expect_band(lines_of(m, EdgeType::Silhouette), true, 7, 7);
}

// The line stays 1 px in `lines`; styled = clamp(w/2 + 1/2 - |x - 7|, 0, 1) per column
// (the distance to the line column is |x - 7|), and coverage is that union.
TEST(InkSilhouette, LineIsOnePixelAndStyledWidthFollowsWidthPx) {
  for (float w : {0.5f, 1.f, 2.f, 3.f, 4.f, 5.5f}) {
    SCOPED_TRACE("width " + std::to_string(w));
    InkParams p = ink_only({EdgeType::Silhouette});
    p.width_px = w;
    const InkMasks m = run(make_gbuffer(kW, kH, depth_step(1.0, 1.1, true), {}), p);
    expect_band(lines_of(m, EdgeType::Silhouette), true, 7, 7);
    const PlaneF& s = styled_of(m, EdgeType::Silhouette);
    ASSERT_TRUE(s.same_size(kW, kH));
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const double want = std::clamp(w / 2.0 + 0.5 - std::abs(x - 7), 0.0, 1.0);
        EXPECT_NEAR(s.at(x, y), want, 1e-6) << x << "," << y;
        EXPECT_EQ(m.coverage.at(x, y), s.at(x, y));
      }
  }
}

// A plane, built as an exact perspective plane (1/z affine in x, y), has D2 = 0 at every pixel
// whose footprint lies inside the image, whatever its tilt: no ink. Here: a near-frontal plane and
// a grazing ground plane whose horizon (1/z = 0) lies 2.5 rows above row 0 (rolled: 0.1 per column),
// relative slope of 1/z 1 / (y + 2.5 + 0.1 (x - 16)) per row: 0.04 at the bottom, 1.1 at the top-left.
// (Any 1/z affine in the pixel position is a plane: the view ray is affine in x, y, and 1/t = n.r / dist.)
GBuffer tilted_plane(bool grazing, int w = 32, int h = 24) {
  const auto k = camera(w, h);
  GBuffer gb;
  if (grazing) {
    gb = make_gbuffer(w, h, inkwell::test::depth_from_inverse(w, h, [](int x, int y) {
                        return ((y + 2.5) + 0.1 * (x - 16)) / 12.8;
                      }), constant_normals(w, h, 0, 0.995, 0.0998));
  } else {
    gb = make_gbuffer(w, h, inkwell::test::perspective_plane_depth(w, h, k, 0.05, 0.08, -1.0, 4.0),
                      constant_normals(w, h, 0.05, 0.08, 1.0));
  }
  gb.intrinsics = k;
  gb.normal_space = inkwell::gbuffer::NormalSpace::View;
  gb.planes[inkwell::gbuffer::kObjectId] = PlaneF(w, h, 1, 3.f);
  gb.planes[inkwell::gbuffer::kMaterialId] = PlaneF(w, h, 1, 1.f);
  return gb;
}

TEST(InkSilhouette, TiltedPlaneInteriorGetsNoInk) {
  for (bool grazing : {false, true})
    for (KernelKind kind : inkwell::test::all_kinds()) {
      SCOPED_TRACE(std::string(grazing ? "grazing " : "frontal ") + inkwell::filters::to_string(kind));
      InkParams p;
      p.kernel = kind;
      const GBuffer gb = tilted_plane(grazing);
      const InkMasks m = run(gb, p);
      const int r = kind == KernelKind::Sobel5 ? 2 : 1;
      for (EdgeType t : inkwell::test::all_edge_types())
        for (int y = r; y < gb.height - r; ++y)
          for (int x = r; x < gb.width - r; ++x)
            ASSERT_EQ(lines_of(m, t).at(x, y), 0.f) << inkwell::filters::to_string(t) << " " << x << "," << y;
    }
}

// The whole image, border rows included: "the grazing ground planes get no lines" (ink.h).
// With the replicated border, D2 on the last row is inv[H-2] - 2 inv[H-1] + inv[H-1] =
// -(slope of 1/z), relative 1 / (23 + 2.5 + 0.1 (x - 16)) ~ 0.04 > 0.01: a detector that tested
// D2 within r of the image edge would draw a false silhouette along the bottom image edge (and
// along the right edge near the top, where inv[W-2] - inv[W-1] reads 0.1 / (y + 4) > 0.01 for
// y <= 5); Sobel5's taps reach the border from two rows and two columns.
TEST(InkSilhouette, GrazingPlaneGetsNoInkAtTheImageBorder) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    InkParams p = ink_only({EdgeType::Silhouette});
    p.kernel = kind;
    const InkMasks m = run(tilted_plane(true), p);
    EXPECT_EQ(count_ones(lines_of(m, EdgeType::Silhouette)), 0u);
    EXPECT_EQ(lines_of(m, EdgeType::Silhouette).at(10, 23), 0.f);  // bottom row
  }
}

TEST(InkSilhouette, ConstantImageGetsNoInk) {
  GBuffer gb = make_gbuffer(kW, kH, PlaneF(kW, kH, 1, 7.f), constant_normals(kW, kH, 0, 0, 1));
  gb.planes[inkwell::gbuffer::kObjectId] = PlaneF(kW, kH, 1, 2.f);
  gb.planes[inkwell::gbuffer::kMaterialId] = PlaneF(kW, kH, 1, 2.f);
  gb.intrinsics = camera(kW, kH);
  gb.normal_space = inkwell::gbuffer::NormalSpace::View;
  for (KernelKind kind : inkwell::test::all_kinds()) {
    InkParams p;
    p.kernel = kind;
    const InkMasks m = run(gb, p);
    EXPECT_EQ(inkwell::test::count_nonzero(m.coverage), 0u) << inkwell::filters::to_string(kind);
    EXPECT_TRUE(m.notes.empty());
  }
}

// Valid [3, 6]^2 in 10x10: the silhouette is the valid pixels with an invalid 8-neighbour, the ring
// [3, 6]^2 minus [4, 5]^2 (one ring, inside the surface). Background depth never enters a filter,
// so 1e10, FLT_MAX, +inf, 0 and -1 as background depth all give the same lines.
TEST(InkSilhouette, BackgroundBoundaryIsTheSurfaceRing) {
  for (float bg : {1e10f, std::numeric_limits<float>::max(), std::numeric_limits<float>::infinity(), 0.f, -1.f})
    for (KernelKind kind : inkwell::test::all_kinds()) {
      SCOPED_TRACE(std::to_string(bg) + " " + inkwell::filters::to_string(kind));
      Mask valid(10, 10, 1, 0);
      PlaneF depth(10, 10, 1, bg), normal(10, 10, 3, 0.f);
      for (int y = 3; y <= 6; ++y)
        for (int x = 3; x <= 6; ++x) {
          valid.at(x, y) = 1;
          depth.at(x, y) = 5.f;
          normal.at(x, y, 2) = 1.f;
        }
      InkParams p;
      p.kernel = kind;
      const InkMasks m = run(make_gbuffer(10, 10, depth, normal, valid), p);
      for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
          const bool ring = x >= 3 && x <= 6 && y >= 3 && y <= 6 && !(x >= 4 && x <= 5 && y >= 4 && y <= 5);
          EXPECT_EQ(lines_of(m, EdgeType::Silhouette).at(x, y), ring ? 1.f : 0.f) << x << "," << y;
        }
      EXPECT_EQ(count_ones(lines_of(m, EdgeType::Crease)), 0u);
    }
}

// ---------------------------------------------------------------------------------------------
// Crease
// ---------------------------------------------------------------------------------------------

// Flat-shaded step between n0 = (0,0,1) (x <= 7) and n1 at `deg` from it (x >= 8). The 3-tap
// derivative halves sample one pixel each, at x + s and x - s (smoothing across a constant column
// changes nothing), so A = n1 and B = n0 exactly where x - s <= 7 < x + s, i.e. x in [8 - s, 7 + s],
// and A = B elsewhere. cos(angle) = cos(deg): 30 and 59 deg read 0.866, 0.515 >= cos 60 = 0.5 (no
// crease); 61 and 90 read 0.485, 0 < 0.5 (crease on those 2s columns).
TEST(InkCrease, FlatShadedStepAgainstSixtyDegrees) {
  for (bool along_x : {true, false})
    for (int span : {1, 2})
      for (KernelKind kind : kThreeTap)
        for (double deg : {30.0, 59.0, 61.0, 90.0}) {
          SCOPED_TRACE(std::to_string(deg) + " deg, span " + std::to_string(span) + " " +
                       inkwell::filters::to_string(kind) + (along_x ? " along x" : " along y"));
          InkParams p = ink_only({EdgeType::Crease});
          p.kernel = kind;
          p.crease_span_px = span;
          const InkMasks m = run(make_gbuffer(kW, kH, {}, normal_step(deg, along_x)), p);
          const int mid = along_x ? kW / 2 : kH / 2;
          if (deg > 60) {
            // The band [mid - span, mid - 1 + span] thins to the pair either side of the step.
            expect_band(lines_of(m, EdgeType::Crease), along_x, mid - 1, mid);
          } else {
            expect_none(lines_of(m, EdgeType::Crease));
          }
          EXPECT_TRUE(lines_of(m, EdgeType::Silhouette).empty());
          EXPECT_EQ(m.coverage.data, styled_of(m, EdgeType::Crease).data);
        }
}

// Sobel5 against the double-precision reference (its halves mix n0 and n1 with weights 2 and 1).
TEST(InkCrease, Sobel5MatchesTheDoubleReference) {
  for (int span : {1, 2})
    for (double deg : {30.0, 59.0, 61.0, 90.0}) {
      SCOPED_TRACE(std::to_string(deg) + " deg, span " + std::to_string(span));
      InkParams p = ink_only({EdgeType::Crease});
      p.kernel = KernelKind::Sobel5;
      p.crease_span_px = span;
      const PlaneF n = normal_step(deg, true);
      const InkMasks m = run(make_gbuffer(kW, kH, {}, n), p);
      const auto ref = inkwell::test::crease_margin_ref(n, Mask(kW, kH, 1, 1), KernelKind::Sobel5, span, 60.0);
      const auto lines = inkwell::test::crease_lines_ref(n, Mask(kW, kH, 1, 1), KernelKind::Sobel5, span, 60.0);
      for (size_t i = 0; i < ref.size(); ++i) {
        ASSERT_GT(std::abs(ref[i]), 1e-3) << "borderline pixel " << i;  // the test has margin
        EXPECT_EQ(lines_of(m, EdgeType::Crease).data[i], lines[i]) << "pixel " << i;
      }
    }
}

// Angles within 1e-6 deg of the threshold: the band test's float pass cannot decide them (its
// margin is 1e-4 of |A|^2 |B|^2, ~0.007 deg), so they are decided in double and must match the
// double reference. The normals are integer vectors (a, 0, b) with a / b close to tan 60 deg
// beside (0, 0, 1): the integer kernel weights then sum them exactly in float, so the filter's A
// and B are the reference's, and cos(A, B) - cos 60 = b / |(a, b)| - 1/2 is known in double
// (5e-10 .. 2e-8 here, both signs). With the double step removed, these pixels misdraw.
TEST(InkCrease, AnglesAtTheThresholdAreDecidedInDouble) {
  struct Pair {
    int a, b;
  };
  std::vector<Pair> pairs;
  for (int b = 100; b < 12000; ++b)
    for (int a : {static_cast<int>(std::floor(b * std::sqrt(3.0))), static_cast<int>(std::ceil(b * std::sqrt(3.0)))}) {
      const double margin = std::abs(b / std::hypot(double(a), double(b)) - 0.5);
      if (margin < 2e-8 && margin > 1e-12) pairs.push_back({a, b});
    }
  ASSERT_GE(pairs.size(), 8u);
  for (KernelKind kind : inkwell::test::all_kinds()) {
    int with_lines = 0, without = 0;
    for (const Pair& pr : pairs) {
      SCOPED_TRACE("(" + std::to_string(pr.a) + ", 0, " + std::to_string(pr.b) + ") " +
                   inkwell::filters::to_string(kind));
      PlaneF n = constant_normals(kW, kH, 0, 0, 1);
      for (int y = 0; y < kH; ++y)
        for (int x = kW / 2; x < kW; ++x) {
          n.at(x, y, 0) = static_cast<float>(pr.a);
          n.at(x, y, 2) = static_cast<float>(pr.b);
        }
      InkParams p = ink_only({EdgeType::Crease});
      p.kernel = kind;
      const InkMasks m = run(make_gbuffer(kW, kH, {}, n), p);
      const Mask all(kW, kH, 1, 1);
      const auto lines = inkwell::test::crease_lines_ref(n, all, kind, p.crease_span_px, 60.0);
      size_t drawn = 0;
      for (size_t i = 0; i < lines.size(); ++i) {
        EXPECT_EQ(lines_of(m, EdgeType::Crease).data[i], lines[i]) << "pixel " << i;
        drawn += lines[i] > 0;
      }
      ++(drawn > 0 ? with_lines : without);
    }
    EXPECT_GT(with_lines, 2);  // angles on both sides of the threshold
    EXPECT_GT(without, 2);
  }
}

// The crease lies between two pixels: the span-wide band is thinned to exactly that pair (2 px,
// so the line is symmetric under mirroring), whatever the span.
TEST(InkCrease, FlatShadedCreaseLineIsThePairAtTheStep) {
  for (int span : {1, 2}) {
    InkParams p = ink_only({EdgeType::Crease});
    p.crease_span_px = span;
    const InkMasks m = run(make_gbuffer(kW, kH, {}, normal_step(90, true)), p);
    size_t per_row = 0;
    for (int x = 0; x < kW; ++x) per_row += lines_of(m, EdgeType::Crease).at(x, 3) > 0;
    EXPECT_EQ(per_row, 2u) << "span " << span;
    EXPECT_EQ(lines_of(m, EdgeType::Crease).at(kW / 2 - 1, 3), 1.f);
    EXPECT_EQ(lines_of(m, EdgeType::Crease).at(kW / 2, 3), 1.f);
  }
}

// Background normals (0,0,0) and garbage alike never enter the filter: a constant-normal square on
// background has no crease, and the background values do not change anything.
TEST(InkCrease, BackgroundNormalsNeverCrease) {
  for (int span : {1, 2})
    for (float bg : {0.f, 1.f, -1.f}) {
      const int n = 24;
      Mask valid(n, n, 1, 0);
      PlaneF depth(n, n, 1, 1e10f), normal(n, n, 3, bg);
      for (int y = 6; y < 18; ++y)
        for (int x = 6; x < 18; ++x) {
          valid.at(x, y) = 1;
          depth.at(x, y) = 3.f;
          normal.at(x, y, 0) = 0.f;
          normal.at(x, y, 1) = 0.f;
          normal.at(x, y, 2) = 1.f;
        }
      InkParams p = ink_only({EdgeType::Crease});
      p.crease_span_px = span;
      p.crease_deg = 1.f;
      const InkMasks m = run(make_gbuffer(n, n, depth, normal, valid), p);
      EXPECT_EQ(count_ones(lines_of(m, EdgeType::Crease)), 0u) << span << " " << bg;
      EXPECT_EQ(inkwell::test::count_nonzero(m.coverage), 0u);
    }
}

// Priority: a depth step and a 90 deg normal step at the same place (span 1). Silhouette is column
// 7 (the nearer side, derived above); crease is columns 7 and 8; 7 goes to silhouette, only 8 stays crease.
// A depth step and a 90 deg normal step in the same place: an occlusion, not a crease. The
// normals either side belong to the near and the far surface, so the turn within the crease
// footprint (radius 1 x span 1 = 1 px) of the jump line is dropped: silhouette only.
TEST(InkPriority, ATurnAtADepthJumpIsNoCrease) {
  InkParams p = ink_only({EdgeType::Silhouette, EdgeType::Crease});
  p.crease_span_px = 1;
  const InkMasks m = run(make_gbuffer(kW, kH, depth_step(1, 2, true), normal_step(90, true)), p);
  expect_band(lines_of(m, EdgeType::Silhouette), true, 7, 7);
  expect_none(lines_of(m, EdgeType::Crease));
  // Without the silhouette asked for, the jump still keeps the crease off (it is found anyway).
  const InkMasks c = run(make_gbuffer(kW, kH, depth_step(1, 2, true), normal_step(90, true)),
                         ink_only({EdgeType::Crease}));
  expect_none(lines_of(c, EdgeType::Crease));
}

// Depth step along x (line at x = 7) and 90 deg normal step along y (rows 4 and 5): the crease
// runs where the footprint (1 px) holds no jump pixel, |x - 7| > 1; no pixel carries two types.
TEST(InkPriority, OneTypePerPixel) {
  InkParams p = ink_only({EdgeType::Silhouette, EdgeType::Crease});
  p.crease_span_px = 1;
  const InkMasks m = run(make_gbuffer(kW, kH, depth_step(1, 2, true), normal_step(90, false)), p);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool sil = x == 7, cre = (y == 4 || y == 5) && std::abs(x - 7) > 1;
      EXPECT_EQ(lines_of(m, EdgeType::Silhouette).at(x, y), sil ? 1.f : 0.f) << x << "," << y;
      EXPECT_EQ(lines_of(m, EdgeType::Crease).at(x, y), cre ? 1.f : 0.f) << x << "," << y;
    }
}

// A 90 deg turn where two objects meet without a depth jump (0.1 % apart: a contact): the
// object line, never a crease; with ids off (nothing tells the objects apart) it is a crease.
TEST(InkPriority, ATurnWhereTwoObjectsMeetIsTheirLine) {
  for (bool along_x : {true, false}) {
    SCOPED_TRACE(along_x ? "along x" : "along y");
    GBuffer gb = make_gbuffer(kW, kH, depth_step(1.0, 1.001, along_x), normal_step(90, along_x));
    gb.planes[inkwell::gbuffer::kObjectId] = id_step(1.f, 2.f, along_x);
    InkParams p = ink_only({EdgeType::Silhouette, EdgeType::Crease, EdgeType::Object});
    p.crease_span_px = 1;
    const InkMasks m = run(gb, p);
    const int mid = along_x ? kW / 2 : kH / 2;
    expect_none(lines_of(m, EdgeType::Crease));
    expect_band(lines_of(m, EdgeType::Object), along_x, mid - 1, mid - 1);
    p.ids = false;
    const InkMasks no_ids = run(gb, p);
    expect_band(lines_of(no_ids, EdgeType::Crease), along_x, mid - 1, mid);
    EXPECT_TRUE(lines_of(no_ids, EdgeType::Object).empty());
  }
}

// ---------------------------------------------------------------------------------------------
// Material and object ids
// ---------------------------------------------------------------------------------------------

// Id step at 7 | 8 (or 4 | 5) on a surface whose two sides differ by 0.1 % in depth (relative
// second difference 1 - 1/1.001 = 0.001 < 0.01: no silhouette): the nearer pixel of the pair is
// the line, column 7 when the first side is nearer, column 8 otherwise.
TEST(InkIds, MaterialAndObjectChangesMarkTheNearerPixel) {
  for (EdgeType type : {EdgeType::Material, EdgeType::Object})
    for (bool along_x : {true, false})
      for (bool first_nearer : {true, false}) {
        SCOPED_TRACE(std::string(inkwell::filters::to_string(type)) + (along_x ? " along x" : " along y") +
                     (first_nearer ? " first nearer" : " second nearer"));
        GBuffer gb = make_gbuffer(kW, kH, first_nearer ? depth_step(1.0, 1.001, along_x)
                                                       : depth_step(1.001, 1.0, along_x), {});
        gb.planes[type == EdgeType::Material ? inkwell::gbuffer::kMaterialId : inkwell::gbuffer::kObjectId] =
            id_step(1.f, 2.f, along_x);
        InkParams p = ink_only({EdgeType::Silhouette, type});
        const InkMasks m = run(gb, p);
        const int mid = along_x ? kW / 2 : kH / 2, nearer = first_nearer ? mid - 1 : mid;
        expect_band(lines_of(m, type), along_x, nearer, nearer);
        expect_none(lines_of(m, EdgeType::Silhouette));
      }
}

// Material and object both change at one step: two objects meet, so the line is the object's
// (a material boundary is a change inside one object); a material change inside one object
// beside it stays a material line.
TEST(InkIds, AMaterialChangeWhereObjectsMeetIsTheObjectLine) {
  GBuffer gb = make_gbuffer(kW, kH, depth_step(1.0, 1.001, true), {});
  gb.planes[inkwell::gbuffer::kObjectId] = id_step(1.f, 2.f, true);
  PlaneF material = id_step(1.f, 2.f, true);
  for (int x = 0; x < kW; ++x) material.at(x, kH - 1) = material.at(x, kH - 2) = 3.f;  // a painted strip, both objects
  gb.planes[inkwell::gbuffer::kMaterialId] = material;
  const InkMasks m = run(gb, ink_only({EdgeType::Material, EdgeType::Object}));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      // Material: the strip's upper edge (row kH - 3 is nearer: depth ties mark the first pixel),
      // except beside the object step (columns 7 and 8). Object: column 7, every row.
      const bool obj = x == 7;
      const bool mat = y == kH - 3 && x != 7 && x != 8;
      EXPECT_EQ(lines_of(m, EdgeType::Object).at(x, y), obj ? 1.f : 0.f) << x << "," << y;
      EXPECT_EQ(lines_of(m, EdgeType::Material).at(x, y), mat ? 1.f : 0.f) << x << "," << y;
    }
}

// An id change is ignored where either pixel is background (the background ring is silhouette).
TEST(InkIds, IdChangeNextToBackgroundIsNotAnIdLine) {
  GBuffer gb = make_gbuffer(kW, kH, depth_step(1.0, 1e10, true), {});
  for (int y = 0; y < kH; ++y)
    for (int x = kW / 2; x < kW; ++x) gb.valid.at(x, y) = 0;
  gb.planes[inkwell::gbuffer::kMaterialId] = id_step(1.f, 0.f, true);
  const InkMasks m = run(gb, ink_only({EdgeType::Material}));
  expect_none(lines_of(m, EdgeType::Material));
}

TEST(InkIds, MissingIdPlanesGiveEmptyLinesAndNotes) {
  const InkMasks m = run(make_gbuffer(kW, kH, depth_step(1, 2, true), constant_normals(kW, kH, 0, 0, 1)),
                         ink_only({EdgeType::Silhouette, EdgeType::Crease, EdgeType::Material, EdgeType::Object}));
  EXPECT_TRUE(lines_of(m, EdgeType::Material).empty());
  EXPECT_TRUE(lines_of(m, EdgeType::Object).empty());
  EXPECT_TRUE(styled_of(m, EdgeType::Material).empty());
  EXPECT_TRUE(styled_of(m, EdgeType::Object).empty());
  EXPECT_EQ(m.notes, (std::vector<std::string>{"material: off (no material id plane)",
                                               "object: off (no object id plane)"}));
  expect_band(lines_of(m, EdgeType::Silhouette), true, 7, 7);
}

// ---------------------------------------------------------------------------------------------
// Border
// ---------------------------------------------------------------------------------------------

// The lip of an open tube: near surface at depth 1 (x <= 7) facing the camera (view-space normal
// (0,0,1); the view ray of column 7 is ((7.5 - 8)/16, ~0, -1), |N.V| >= 0.99), the tube's far
// inside at depth 2 (x >= 8), both object 5. Column 7 is the nearer side of the jump (D2 relative
// 0.5), same object behind it, facing the camera: border, not silhouette.
GBuffer tube_lip(float near_object, float far_object, double nx = 0, double nz = 1) {
  GBuffer gb = make_gbuffer(kW, kH, depth_step(1, 2, true), constant_normals(kW, kH, nx, 0, nz));
  gb.planes[inkwell::gbuffer::kObjectId] = id_step(near_object, far_object, true);
  gb.normal_space = inkwell::gbuffer::NormalSpace::View;
  gb.intrinsics = camera(kW, kH);
  return gb;
}

// Column 7 (the outline of the border tests' buffers) is `type` on every row; the other of
// silhouette / border is empty.
void expect_outline_is(const InkMasks& m, EdgeType type) {
  expect_band(lines_of(m, type), true, 7, 7);
  expect_none(lines_of(m, type == EdgeType::Border ? EdgeType::Silhouette : EdgeType::Border));
}

TEST(InkBorder, OpenTubeLipIsBorder) {
  const InkMasks m = run(tube_lip(5, 5), InkParams{});
  expect_outline_is(m, EdgeType::Border);
  expect_none(lines_of(m, EdgeType::Object));
  EXPECT_EQ(m.notes, std::vector<std::string>{"material: off (no material id plane)"});
}

// Different objects: an ordinary occlusion, silhouette; the object line on the same pixel loses
// to the silhouette by priority.
TEST(InkBorder, DifferentObjectsAreSilhouette) {
  const InkMasks m = run(tube_lip(5, 6), InkParams{});
  expect_outline_is(m, EdgeType::Silhouette);
  expect_none(lines_of(m, EdgeType::Object));
}

// A surface turning away (normal (1, 0, 0.1): |N.V| / (|N| |V|) <= |-0.03125 - 0.1| / 1.005 = 0.131
// < border_facing 0.7) stays silhouette although the same object continues behind it.
TEST(InkBorder, SurfaceTurningAwayStaysSilhouette) {
  const InkMasks m = run(tube_lip(5, 5, 1, 0.1), InkParams{});
  expect_outline_is(m, EdgeType::Silhouette);
}

// The neighbours' vote (ink_vote_border, ink_rules.glsl): along the lip, one row in five has the
// other normal (turning away: alone a silhouette, as above; or facing: alone a border). Each
// pixel's own rule gives a dashed type (borders alone, where no vote runs); with silhouettes and
// borders both drawn the whole outline takes the type of most of its 5x5 window: 4 against 1.
TEST(InkBorder, NeighboursVoteTheOutlineToOneType) {
  for (const bool mostly_facing : {true, false}) {
    GBuffer gb = tube_lip(5, 5);
    PlaneF& normal = gb.planes[inkwell::gbuffer::kNormal];
    int facing_rows = 0;
    for (int y = 0; y < kH; ++y) {
      const bool facing = (y % 5 == 2) != mostly_facing;
      facing_rows += facing ? 1 : 0;
      normal.at(7, y, 0) = facing ? 0.0f : 1.0f;
      normal.at(7, y, 2) = facing ? 1.0f : 0.1f;
    }
    const InkMasks alone = run(gb, ink_only({EdgeType::Border}));
    size_t raw_border = 0;
    for (int y = 0; y < kH; ++y) raw_border += lines_of(alone, EdgeType::Border).at(7, y) > 0.5f ? 1 : 0;
    EXPECT_EQ(raw_border, static_cast<size_t>(facing_rows)) << "each pixel's own rule, mostly_facing " << mostly_facing;
    ASSERT_GT(raw_border, 0u);
    ASSERT_LT(raw_border, static_cast<size_t>(kH));
    const InkMasks voted = run(gb, InkParams{});
    expect_outline_is(voted, mostly_facing ? EdgeType::Border : EdgeType::Silhouette);
  }
}

TEST(InkBorder, WithoutCameraOrViewNormalsBorderIsOffWithANote) {
  const std::string note = "border: off (needs view-space normals, camera intrinsics and object ids: pass a camera)";
  for (int variant = 0; variant < 3; ++variant) {
    GBuffer gb = tube_lip(5, 5);
    if (variant == 0) gb.intrinsics = {};
    if (variant == 1) gb.normal_space = inkwell::gbuffer::NormalSpace::World;
    if (variant == 2) gb.planes.erase(inkwell::gbuffer::kObjectId);
    const InkMasks m = run(gb, ink_only({EdgeType::Silhouette, EdgeType::Border}));
    EXPECT_TRUE(lines_of(m, EdgeType::Border).empty()) << variant;
    EXPECT_TRUE(styled_of(m, EdgeType::Border).empty()) << variant;
    expect_band(lines_of(m, EdgeType::Silhouette), true, 7, 7);
    EXPECT_EQ(m.notes, std::vector<std::string>{note}) << variant;
  }
}

// tube_lip whose near face recedes (1/z = 1 - 0.02 y: a plane tilted away down the image).
GBuffer receding_lip(float near_object, float far_object) {
  GBuffer gb = tube_lip(near_object, far_object);
  PlaneF& depth = gb.planes[inkwell::gbuffer::kDepth];
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW / 2; ++x) depth.at(x, y) = static_cast<float>(1.0 / (1.0 - 0.02 * y));
  return gb;
}

// A closed object's receding face beside its outline (another object at depth 2 beyond x = 7),
// facing the camera: the same object's farther 4-neighbour below each outline pixel is the face
// itself going on, one slope step away (the step to the pixel beyond it is ~the same, ratio < 1.1
// against kInkBehindOverSlope 2), not a surface behind a jump: silhouette on every row, no border.
TEST(InkBorder, RecedingFaceBesideAnOutlineStaysSilhouette) {
  const InkMasks m = run(receding_lip(5, 6), InkParams{});
  expect_outline_is(m, EdgeType::Silhouette);
}

// The same face with its own object behind the jump (a tube's inside behind its lip): the step
// across the jump is far above the face's own slope, so the lip is still a border.
TEST(InkBorder, RecedingLipIsStillBorder) {
  const InkMasks m = run(receding_lip(5, 5), InkParams{});
  expect_outline_is(m, EdgeType::Border);
}

// A surface that ends against the background (x >= 8), object 5, view-space normals: 1/z =
// 1 - 0.02 x - curve x^2 (curve 0: a plane), one normal (nx, 0, nz), turned about y by
// turn_deg per pixel toward the rim when turn_deg > 0 (a smooth outline's shading normals).
GBuffer surface_rim(double nx, double nz, double curve = 0, double turn_deg = 0) {
  PlaneF depth(kW, kH, 1);
  PlaneF normal = constant_normals(kW, kH, nx, 0, nz);
  Mask valid(kW, kH, 1, 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (x >= kW / 2) {
        depth.at(x, y) = 1e10f;
        normal.at(x, y, 0) = normal.at(x, y, 2) = 0.f;
        continue;
      }
      depth.at(x, y) = static_cast<float>(1.0 / (1.0 - 0.02 * x - curve * x * x));
      valid.at(x, y) = 1;
      const double t = std::atan2(nx, nz) + turn_deg * x * kPi / 180;
      normal.at(x, y, 0) = static_cast<float>(std::sin(t));
      normal.at(x, y, 2) = static_cast<float>(std::cos(t));
    }
  GBuffer gb = make_gbuffer(kW, kH, depth, normal, valid);
  gb.planes[inkwell::gbuffer::kObjectId] = id_step(5, 5, true);
  gb.normal_space = inkwell::gbuffer::NormalSpace::View;
  gb.intrinsics = camera(kW, kH);
  return gb;
}

// A plane's rim seen at a grazing angle (a ground plane's far edge): normal (0.98, 0, 0.2), at
// column 7 |N.V| / (|N| |V|) = |0.98 x -0.03125 - 0.2| / 1.0005 = 0.23 < kInkRimMaxFacing 0.3;
// 1/z affine and the normal unturned over columns 4-7: border.
TEST(InkBorder, APlaneEndingAgainstTheBackgroundAtAGrazingAngleIsBorder) {
  const InkMasks m = run(surface_rim(0.98, 0.2), InkParams{});
  expect_outline_is(m, EdgeType::Border);
}

// The same plane face-on (|N.V| ~ 1): a closed object's face at its outline, silhouette.
TEST(InkBorder, AFlatFaceSeenFaceOnAtItsOutlineStaysSilhouette) {
  const InkMasks m = run(surface_rim(0, 1), InkParams{});
  expect_outline_is(m, EdgeType::Silhouette);
}

// A smooth outline: the shading normal turns 2 deg per pixel toward the rim (1 - cos 6 deg =
// 5.5e-3 between columns 4 and 7, above kInkRimTurn 1e-5), the depth flat: silhouette.
TEST(InkBorder, ASmoothOutlineWhoseNormalTurnsStaysSilhouette) {
  const InkMasks m = run(surface_rim(0.98, 0.2, 0, 2), InkParams{});
  expect_outline_is(m, EdgeType::Silhouette);
}

// A curved surface with one normal: 1/z = 1 - 0.02 x - 0.002 x^2 bends 0.004 per pixel^2
// (relative 0.005 at column 7: below depth_rel, no depth line), above 5 % of its mean step over
// columns 4-7 (0.042): not a plane, silhouette.
TEST(InkBorder, ACurvedSurfaceAtTheRimStaysSilhouette) {
  const InkMasks m = run(surface_rim(0.98, 0.2, 0.002), InkParams{});
  expect_outline_is(m, EdgeType::Silhouette);
}

// border on, silhouette off: borders are still found, the silhouette mask is empty.
TEST(InkBorder, BorderWithoutSilhouette) {
  const InkMasks m = run(tube_lip(5, 5), ink_only({EdgeType::Border}));
  EXPECT_TRUE(lines_of(m, EdgeType::Silhouette).empty());
  expect_band(lines_of(m, EdgeType::Border), true, 7, 7);
}

// ---------------------------------------------------------------------------------------------
// Stroke
// ---------------------------------------------------------------------------------------------

// One valid pixel at (4, 4) of a 9x9 buffer: it is the only line pixel (background boundary).
// Width 2: coverage clamp(1 + 1/2 - d): centre d = 0 -> 1; 4-neighbours d = 1 -> 0.5 exactly;
// diagonals d = sqrt 2 -> 1.5 - 1.41421356 = 0.08578644; d >= 1.5 (2, sqrt 5, ...) -> 0.
// A chamfer distance would read the diagonals as 0.100006 (d = 1.4): cv::distanceTransform with a
// label output does not support DIST_MASK_PRECISE and silently uses the 5x5 chamfer mask
// (distances 1, 1.4, 2.1969 instead of 1, 1.41421, 2.23607), enough to move coverage by 0.014 at
// width 2; constant widths must use exact distances.
TEST(InkStroke, SinglePixelLineWidthTwo) {
  Mask valid(9, 9, 1, 0);
  valid.at(4, 4) = 1;
  PlaneF depth(9, 9, 1, 1e10f);
  depth.at(4, 4) = 2.f;
  InkParams p = ink_only({EdgeType::Silhouette});
  p.width_px = 2;
  const InkMasks m = run(make_gbuffer(9, 9, depth, {}, valid), p);
  ASSERT_EQ(count_ones(lines_of(m, EdgeType::Silhouette)), 1u);
  const PlaneF& c = m.coverage;
  EXPECT_EQ(c.at(4, 4), 1.f);
  for (auto [x, y] : {std::pair{3, 4}, std::pair{5, 4}, std::pair{4, 3}, std::pair{4, 5}}) EXPECT_EQ(c.at(x, y), 0.5f);
  for (auto [x, y] : {std::pair{3, 3}, std::pair{5, 3}, std::pair{3, 5}, std::pair{5, 5}})
    EXPECT_NEAR(c.at(x, y), 1.5 - std::sqrt(2.0), 1e-6);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x)
      if (std::hypot(x - 4, y - 4) >= 1.5) {
        EXPECT_EQ(c.at(x, y), 0.f) << x << "," << y;
      }
}

// A wider stroke covers a narrower one (clamp(w/2 + 1/2 - d) grows with w), every value in [0, 1].
TEST(InkStroke, WiderCoversNarrower) {
  const GBuffer gb = make_gbuffer(kW, kH, depth_step(1, 2, true), normal_step(90, false));
  InkMasks previous;
  for (float w : {1.f, 2.f, 3.f, 4.f, 5.f}) {
    InkParams p;
    p.width_px = w;
    const InkMasks m = run(gb, p);
    if (!previous.coverage.empty()) {
      for (size_t i = 0; i < m.coverage.data.size(); ++i)
        ASSERT_GE(m.coverage.data[i], previous.coverage.data[i]) << "width " << w << " pixel " << i;
    }
    previous = m;
  }
}

// width_ref_depth: width_px * ref / z at the line pixel. Line at depth 1 (column 7), ref 2, width 2:
// w = 4 there, so column 5 (d = 2) reads clamp(2 + 0.5 - 2) = 0.5.
TEST(InkStroke, DepthScaledWidth) {
  InkParams p = ink_only({EdgeType::Silhouette});
  p.width_px = 2;
  p.width_ref_depth = 2;
  const InkMasks m = run(make_gbuffer(kW, kH, depth_step(1, 2, true), {}), p);
  for (int x = 0; x < kW; ++x)
    EXPECT_NEAR(m.coverage.at(x, 3), std::clamp(2.5 - std::abs(x - 7), 0.0, 1.0), 1e-6) << x;
}

// ---------------------------------------------------------------------------------------------
// Formats
// ---------------------------------------------------------------------------------------------


// The scene itself, against the double reference: float32 lines equal the reference decision on
// every pixel whose reference margin exceeds 1e-4 (float rounding of 1/z and of the normals stays
// far below that), and the scene has lines of every filtered type.
TEST(InkFormat, Float32MatchesTheDoubleReferenceOnASmoothScene) {
  const GBuffer gb = inkwell::test::smooth_scene();
  InkParams p = ink_only({EdgeType::Silhouette, EdgeType::Crease});
  const InkMasks m = run(gb, p);
  std::vector<bool> borderline;
  const auto jumps = inkwell::test::depth_lines_ref(*gb.find("depth"), gb.valid, p.kernel, p.depth_rel, borderline);
  const auto cr = inkwell::test::crease_margin_ref(*gb.find("normal"), gb.valid, p.kernel, p.crease_span_px,
                                                   p.crease_deg);
  const auto creases = inkwell::test::crease_lines_ref(*gb.find("normal"), gb.valid, p.kernel, p.crease_span_px,
                                                       p.crease_deg);
  const int w = gb.width, h = gb.height;
  // Independent silhouette: background ring or reference depth jump; undecided where the
  // reference jump is borderline.
  std::vector<char> want_sil(static_cast<size_t>(w) * h, 0), undecided(want_sil.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      bool ring = false;
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const int sx = x + k, sy = y + j;
          if (sx >= 0 && sy >= 0 && sx < w && sy < h && !gb.valid.at(sx, sy)) ring = true;
        }
      ring = ring && gb.valid.at(x, y);
      undecided[i] = !ring && borderline[i];
      want_sil[i] = ring || jumps[i] > 0;
    }
  // A crease stays off every silhouette pixel within the footprint (kernel radius x span).
  const int clear = inkwell::filters::kernel_weights(p.kernel).radius() * p.crease_span_px;
  auto within_clear = [&](int x, int y, const std::vector<char>& of) {
    for (int j = -clear; j <= clear; ++j)
      for (int k = -clear; k <= clear; ++k) {
        const int sx = x + k, sy = y + j;
        if (sx >= 0 && sy >= 0 && sx < w && sy < h && of[static_cast<size_t>(sy) * w + sx]) return true;
      }
    return false;
  };
  // ... and off the places where two objects meet (a valid 4-neighbour of another object).
  const PlaneF& object = *gb.find("object_id");
  auto beside_other_object = [&](int x, int y) {
    const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
    for (int n = 0; n < 4; ++n) {
      const int sx = x + dx[n], sy = y + dy[n];
      if (sx >= 0 && sy >= 0 && sx < w && sy < h && gb.valid.at(sx, sy) && object.at(sx, sy) != object.at(x, y))
        return true;
    }
    return false;
  };
  size_t checked = 0, sil = 0, cre = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (undecided[i]) continue;
      EXPECT_EQ(lines_of(m, EdgeType::Silhouette).data[i], want_sil[i] ? 1.f : 0.f) << x << "," << y;
      const bool crease_decided = !want_sil[i] && std::abs(cr[i]) > 1e-4 && !within_clear(x, y, undecided);
      const bool want_crease = creases[i] > 0 && !within_clear(x, y, want_sil) && !beside_other_object(x, y);
      if (crease_decided) {
        EXPECT_EQ(lines_of(m, EdgeType::Crease).data[i], want_crease ? 1.f : 0.f) << x << "," << y;
      }
      ++checked;
      sil += want_sil[i];
      cre += crease_decided && want_crease;
    }
  EXPECT_GT(checked, gb.valid.pixel_count() * 99 / 100);
  EXPECT_GT(sil, 100u);
  EXPECT_GT(cre, 20u);
}

// rgba16 against float32: the packed depth holds 1/z on 65535 codes over [near, far] of the valid
// depths (1.92 .. 25 here), error in 1/z <= h_u = (1/near - 1/far) / (2 * 65535) = 3.7e-6; D2 with
// normalised smoothing sums |taps| = 4, so -D2/(1/z) moves by at most 4 h_u z (<= 3.7e-4 at z = 25),
// per pixel. Normal components move by <= 2.73/65535 = 4.2e-5 (packed_format.h): each unit normal
// by <= sqrt 3 * 4.2e-5 = 7.3e-5, the cosine of the crease test to first order by twice that,
// 1.5e-4. So a pixel may only differ where the double reference puts it within 1.1 * 4 h_u z + 1e-5
// (depth) or 1e-3 (crease, ~7x the bound) of its threshold; every other pixel must match. Ids are
// not packed: material and object may differ only through the depth order of a pair, and every id
// pair here differs in depth by far more than the quantization.
TEST(InkFormat, Rgba16MatchesFloat32ExceptAtBorderlinePixels) {
  const GBuffer gb = inkwell::test::smooth_scene();
  InkParams p;
  p.border = false;
  const InkMasks f32 = run(gb, p);
  p.format = GBufferFormat::Rgba16;
  const InkMasks u16 = run(gb, p);
  const auto d2 = inkwell::test::relative_d2_ref(*gb.find("depth"), gb.valid, p.kernel);
  const auto cr = inkwell::test::crease_margin_ref(*gb.find("normal"), gb.valid, p.kernel, p.crease_span_px,
                                                   p.crease_deg);
  const PlaneF& depth = *gb.find("depth");
  float near = 1e30f, far = 0;
  for (size_t i = 0; i < depth.data.size(); ++i)
    if (gb.valid.data[i]) near = std::min(near, depth.data[i]), far = std::max(far, depth.data[i]);
  const double h_u = (1.0 / near - 1.0 / far) / (2 * 65535.0);
  size_t differ = 0, unexplained = 0;
  for (EdgeType t : {EdgeType::Silhouette, EdgeType::Crease, EdgeType::Material, EdgeType::Object}) {
    const PlaneF &a = lines_of(f32, t), &b = lines_of(u16, t);
    ASSERT_EQ(a.data.size(), b.data.size());
    for (size_t i = 0; i < a.data.size(); ++i) {
      if (a.data[i] == b.data[i]) continue;
      ++differ;
      const double d2_tol = 1.1 * 4 * h_u * depth.data[i] + 1e-5;
      const bool borderline = std::abs(d2[i] - p.depth_rel) < d2_tol || std::abs(cr[i]) < 1e-3;
      if (!borderline) {
        ++unexplained;
        ADD_FAILURE() << inkwell::filters::to_string(t) << " differs at pixel " << i % gb.width << ","
                      << i / gb.width << " (reference d2 " << d2[i] << ", crease margin " << cr[i] << ")";
      }
    }
  }
  EXPECT_EQ(unexplained, 0u);
  EXPECT_LE(differ, 8u);  // "a handful": the borderline pixels of this scene
  std::printf("[format] rgba16 vs float32: %zu differing line pixels\n", differ);
}

TEST(InkFormat, Rgba8RunsAndStaysFinite) {
  const GBuffer gb = inkwell::test::smooth_scene();
  for (KernelKind kind : inkwell::test::all_kinds()) {
    InkParams p;
    p.kernel = kind;
    p.format = GBufferFormat::Rgba8;
    const InkMasks m = run(gb, p);
    EXPECT_GT(count_ones(lines_of(m, EdgeType::Silhouette)), 0u);
  }
}

// ---------------------------------------------------------------------------------------------
// Plumbing
// ---------------------------------------------------------------------------------------------

TEST(Ink, NoTypeOnGivesEmptyLinesAndZeroCoverage) {
  const InkMasks m = run(make_gbuffer(3, 2, {}, {}), ink_only({}));
  for (EdgeType t : inkwell::test::all_edge_types()) EXPECT_TRUE(lines_of(m, t).empty());
  ASSERT_TRUE(m.coverage.same_size(3, 2));
  EXPECT_EQ(inkwell::test::count_nonzero(m.coverage), 0u);
}

TEST(Ink, EmptyValidMaskMeansEverythingIsSurface) {
  GBuffer gb = make_gbuffer(kW, kH, depth_step(1, 2, true), {});
  gb.valid = {};
  expect_band(lines_of(run(gb, ink_only({EdgeType::Silhouette})), EdgeType::Silhouette), true, 7, 7);
}

// Planes the params do not need are never read: poison them with NaN.
TEST(Ink, UnneededPlanesAreNotRead) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  InkParams crease = ink_only({EdgeType::Crease});
  crease.crease_span_px = 1;
  const InkMasks a = run(make_gbuffer(kW, kH, PlaneF(kW, kH, 1, nan), normal_step(90, true)), crease);
  expect_band(lines_of(a, EdgeType::Crease), true, 7, 8);
  const InkMasks b = run(make_gbuffer(kW, kH, depth_step(1, 2, true), PlaneF(kW, kH, 3, nan)),
                         ink_only({EdgeType::Silhouette}));
  expect_band(lines_of(b, EdgeType::Silhouette), true, 7, 7);
}

TEST(Ink, EdgeTypeNames) {
  EXPECT_STREQ(inkwell::filters::to_string(EdgeType::Silhouette), "silhouette");
  EXPECT_STREQ(inkwell::filters::to_string(EdgeType::Border), "border");
  EXPECT_STREQ(inkwell::filters::to_string(EdgeType::Crease), "crease");
  EXPECT_STREQ(inkwell::filters::to_string(EdgeType::Material), "material");
  EXPECT_STREQ(inkwell::filters::to_string(EdgeType::Object), "object");
}

// Required planes first, then the optional ones the params use, restricted to `available`.
TEST(Ink, SemanticsFollowTheParams) {
  using V = std::vector<std::string>;
  EXPECT_EQ(inkwell::filters::ink_semantics(InkParams{}), (V{"depth", "normal", "material_id", "object_id"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(InkParams{}, V{"depth", "normal", "color"}), (V{"depth", "normal"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(ink_only({EdgeType::Crease}), V{"normal"}), (V{"normal"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(ink_only({EdgeType::Material}), V{"depth", "material_id"}),
            (V{"depth", "material_id"}));
}

// detect_ink with only silhouette on never reads the normal plane (UnneededPlanesAreNotRead), so
// ink_semantics must not list it either, even when `available` has it (or is empty); the same
// for all types off.
TEST(Ink, SemanticsDoNotListPlanesThatAreNotRead) {
  using V = std::vector<std::string>;
  EXPECT_EQ(inkwell::filters::ink_semantics(ink_only({EdgeType::Silhouette}), V{"depth", "normal"}), (V{"depth"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(ink_only({EdgeType::Silhouette})), (V{"depth"}));
  EXPECT_EQ(inkwell::filters::ink_semantics(ink_only({EdgeType::Material}), V{"depth", "material_id", "normal"}),
            (V{"depth", "material_id"}));
}

// keep_lines / keep_coverage change what is handed back, never the styled masks: the same
// planes bit for bit with constant and depth-scaled widths, centre lines and union left empty.
TEST(InkOutputs, DroppingLinesAndCoverageLeavesTheStyledMasksAlone) {
  const GBuffer gb = inkwell::test::smooth_scene();
  for (const float ref_depth : {0.f, 5.f}) {
    InkParams all;
    all.width_ref_depth = ref_depth;
    InkParams lean = all;
    lean.keep_lines = false;
    lean.keep_coverage = false;
    InkMasks a, b;
    ASSERT_TRUE(detect_ink(gb, a, all).ok());
    ASSERT_TRUE(detect_ink(gb, b, lean).ok());
    int present = 0;
    for (int t = 0; t < inkwell::filters::kEdgeTypeCount; ++t) {
      EXPECT_EQ(a.styled[t].data, b.styled[t].data) << "type " << t << ", ref depth " << ref_depth;
      EXPECT_TRUE(b.lines[t].empty()) << "type " << t;
      present += a.lines[t].empty() ? 0 : 1;
    }
    EXPECT_GE(present, 3);  // silhouette, border, crease, material at least: the test compares something
    EXPECT_TRUE(b.coverage.empty());
    EXPECT_FALSE(a.coverage.empty());
    EXPECT_EQ(a.notes, b.notes);
  }
}

// The sink sees every present type once, lowest priority first, with the plane detect_ink
// returns without one; what it releases is empty afterwards, what it leaves is returned.
TEST(InkOutputs, StyledSinkSeesEachTypeLowestPriorityFirst) {
  const GBuffer gb = inkwell::test::smooth_scene();
  InkMasks plain, sunk;
  ASSERT_TRUE(detect_ink(gb, plain, InkParams{}).ok());
  std::vector<int> order;
  const inkwell::filters::StyledSink sink = [&](EdgeType t, PlaneF& styled) {
    const int i = static_cast<int>(t);
    order.push_back(i);
    EXPECT_EQ(styled.data, plain.styled[i].data) << "type " << i;
    if (t == EdgeType::Crease || t == EdgeType::Material) styled = PlaneF();  // released
    return inkwell::Status{};
  };
  ASSERT_TRUE(detect_ink(gb, sunk, InkParams{}, sink).ok());
  std::vector<int> expected;
  for (int t = inkwell::filters::kEdgeTypeCount - 1; t >= 0; --t)
    if (!plain.styled[t].empty()) expected.push_back(t);
  EXPECT_GE(expected.size(), 3u);  // the scene has silhouette, crease and material at least
  EXPECT_EQ(order, expected);
  for (int t = 0; t < inkwell::filters::kEdgeTypeCount; ++t) {
    const bool released = t == static_cast<int>(EdgeType::Crease) || t == static_cast<int>(EdgeType::Material);
    if (released) EXPECT_TRUE(sunk.styled[t].empty()) << "type " << t;
    else EXPECT_EQ(sunk.styled[t].data, plain.styled[t].data) << "type " << t;
  }
  EXPECT_EQ(sunk.coverage.data, plain.coverage.data);  // the union is made before the sink runs
  // A failing sink stops detect_ink with its error.
  InkMasks failed;
  const inkwell::Status s = detect_ink(gb, failed, InkParams{},
                                       [](EdgeType, PlaneF&) { return inkwell::Status::internal_error("sink says no"); });
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("sink says no"), std::string::npos) << s.message();
}

// detect_ink_in_bands hands over the same styling as detect_ink's planes: assembling its rows
// gives each styled plane bit for bit (so nothing outside a block is ink), every band sees its
// types lowest priority first, and lines and coverage are detect_ink's. Stamped widths and the
// distance-transform ones (wide or depth-scaled strokes) both.
TEST(InkOutputs, BandsGiveTheStyledPlanesRowByRow) {
  const GBuffer gb = inkwell::test::smooth_scene();
  for (const auto& [width, ref_depth] : std::vector<std::pair<float, float>>{{2.f, 0.f}, {40.f, 0.f}, {2.f, 5.f}}) {
    SCOPED_TRACE("width " + std::to_string(width) + ", ref depth " + std::to_string(ref_depth));
    InkParams p;
    p.width_px = width;
    p.width_ref_depth = ref_depth;
    InkMasks plain, banded;
    ASSERT_TRUE(detect_ink(gb, plain, p).ok());
    PlaneF assembled[inkwell::filters::kEdgeTypeCount];
    std::map<int, std::vector<int>> order;  // band's first row -> types in call order
    std::mutex mutex;
    const inkwell::filters::StyledRowsSink sink = [&](const inkwell::filters::StyledRows& r) {
      std::lock_guard<std::mutex> lock(mutex);
      EXPECT_TRUE(r.x0 >= 0 && r.x0 < r.x1 && r.x1 <= gb.width && r.y0 >= 0 && r.y0 < r.y1 && r.y1 <= gb.height);
      EXPECT_GE(r.stride, static_cast<size_t>(r.x1 - r.x0));
      PlaneF& a = assembled[static_cast<int>(r.type)];
      if (a.empty()) a = PlaneF(gb.width, gb.height, 1, 0.f);
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          EXPECT_EQ(a.at(x, y), 0.f) << "pixel " << x << "," << y << " handed over twice";
          a.at(x, y) = r.coverage[static_cast<size_t>(y - r.y0) * r.stride + static_cast<size_t>(x - r.x0)];
        }
      order[r.y0].push_back(static_cast<int>(r.type));
      return inkwell::Status{};
    };
    ASSERT_TRUE(detect_ink_in_bands(gb, banded, p, sink).ok());
    size_t typed = 0;
    for (int t = 0; t < inkwell::filters::kEdgeTypeCount; ++t) {
      if (plain.styled[t].empty()) continue;
      ++typed;
      const PlaneF& a = assembled[t].empty() ? PlaneF(gb.width, gb.height, 1, 0.f) : assembled[t];
      EXPECT_EQ(a.data, plain.styled[t].data) << "type " << t;
      EXPECT_TRUE(banded.styled[t].empty());
      EXPECT_EQ(banded.lines[t].data, plain.lines[t].data) << "type " << t;
    }
    EXPECT_GE(typed, 3u);
    EXPECT_EQ(banded.coverage.data, plain.coverage.data);
    EXPECT_EQ(banded.notes, plain.notes);
    for (const auto& [y0, types] : order) EXPECT_TRUE(std::is_sorted(types.rbegin(), types.rend())) << "band at " << y0;
  }
  // A failing sink stops it with its error.
  InkMasks failed;
  const inkwell::Status s = detect_ink_in_bands(gb, failed, InkParams{}, [](const inkwell::filters::StyledRows&) {
    return inkwell::Status::internal_error("sink says no");
  });
  EXPECT_NE(s.message().find("sink says no"), std::string::npos) << s.message();
}
