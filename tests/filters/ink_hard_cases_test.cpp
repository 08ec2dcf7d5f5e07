// Hard cases for detect_ink: no input may put NaN or Inf into any output (lines, styled, coverage),
// crash, or fail without a clean message. The inputs are the table every ink backend runs
// (<inkwell/test/ink_hard_cases.h>); the checks of the CPU's own answers are here.
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <inkwell/test/exr_test_read.h>
#include <inkwell/test/filters_test_util.h>
#include <inkwell/test/ink_hard_cases.h>
#include <inkwell/test/shared_data.h>

using inkwell::PlaneF;
using inkwell::filters::EdgeType;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::gbuffer::GBuffer;
using inkwell::test::check_masks;
using inkwell::test::InkHard;
using inkwell::test::InkHardCase;
using inkwell::test::lines_of;

namespace {

// Every kernel x format: ok with clean masks, or (when the row allows it) a clean Input error.
void expect_clean(const InkHardCase& c) {
  inkwell::test::for_each_kernel_and_format(c.params, [&](const InkParams& p) {
    const std::string label = inkwell::test::setting_label(c.name, p);
    SCOPED_TRACE(label);
    InkMasks m;
    const auto s = inkwell::filters::detect_ink(c.gb, m, p);
    if (s.ok()) {
      EXPECT_EQ(check_masks(m, c.gb.width, c.gb.height), "");
    } else {
      std::printf("[hard] %s: %s\n", label.c_str(), s.message().c_str());
      EXPECT_TRUE(c.input_error_ok) << s.message();
      EXPECT_EQ(s.kind(), inkwell::ErrorKind::Input) << s.message();
      EXPECT_EQ(s.message().rfind("ink: ", 0), 0u) << s.message();
    }
  });
}

void expect_clean(InkHard group) {
  for (const InkHardCase& c : inkwell::test::ink_hard_cases(group)) expect_clean(c);
}

}  // namespace

TEST(InkHardCases, BackgroundDepthLargeInfiniteOrNaN) {
  expect_clean(InkHard::BackgroundDepthLargeInfiniteOrNaN);
  // Background (>= 1e9 or non-finite, -inf included) never enters a filter: the answer is 1e10's.
  InkMasks want;
  ASSERT_TRUE(inkwell::filters::detect_ink(inkwell::test::background_hole(1e10f), want).ok());
  for (const InkHardCase& c : inkwell::test::ink_hard_cases(InkHard::BackgroundDepthLargeInfiniteOrNaN)) {
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(c.gb, m).ok());
    for (EdgeType t : inkwell::test::all_edge_types())
      EXPECT_EQ(lines_of(m, t).data, lines_of(want, t).data) << c.name << " " << inkwell::filters::to_string(t);
  }
}

TEST(InkHardCases, AllBackgroundAndAllSurface) { expect_clean(InkHard::AllBackgroundAndAllSurface); }

// (0.5774, 0.5774, 0.5774) rounded to half is 0.57763671875 per component: N.N = 1.00098 > 1.
// Against (0, 0, 1) the angle is acos(0.57764 / 1.00049) = 54.74 deg: a crease at crease_deg 50,
// none at 60, and no NaN anywhere (the test is on cosines, never acos).
TEST(InkHardCases, HalfFloatNormalsLongerThanOne) {
  const float c = inkwell::test::round_to_half(0.5774f);
  ASSERT_EQ(c, 0.57763671875f);
  ASSERT_GT(3.0 * c * c, 1.0);
  expect_clean(InkHard::HalfFloatNormalsLongerThanOne);
  const GBuffer gb = inkwell::test::half_float_normals();
  InkParams p = inkwell::test::ink_only({EdgeType::Crease});
  p.crease_span_px = 1;
  for (float deg : {50.f, 60.f}) {
    p.crease_deg = deg;
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
    EXPECT_EQ(inkwell::test::count_ones(lines_of(m, EdgeType::Crease)), deg == 50.f ? 2u * gb.height : 0u) << deg;
  }
}

// Zero normals on surface pixels (a column, and NaN ones that the reader zeroes), and normals of
// length 3: no NaN; the length-3 field gives the unit field's crease (the cosine test is scale-free).
TEST(InkHardCases, ZeroNaNAndUnnormalizedNormals) {
  EXPECT_EQ(inkwell::test::turn_normals(1.f, true).find("normal")->at(11, 2, 1), 0.f);
  expect_clean(InkHard::ZeroNaNAndUnnormalizedNormals);
  InkMasks a, b;
  ASSERT_TRUE(inkwell::filters::detect_ink(inkwell::test::turn_normals(1.f, false), a).ok());
  ASSERT_TRUE(inkwell::filters::detect_ink(inkwell::test::turn_normals(3.f, false), b).ok());
  EXPECT_EQ(lines_of(a, EdgeType::Crease).data, lines_of(b, EdgeType::Crease).data);
  EXPECT_GT(inkwell::test::count_ones(lines_of(a, EdgeType::Crease)), 0u);
}

TEST(InkHardCases, DegenerateSizes) {
  expect_clean(InkHard::DegenerateSizes);
  // The 1x1 image has nothing to compare: no ink.
  for (const InkHardCase& c : inkwell::test::ink_hard_cases(InkHard::DegenerateSizes)) {
    if (c.gb.width != 1 || c.gb.height != 1) continue;
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(c.gb, m).ok());
    EXPECT_EQ(inkwell::test::count_nonzero(m.coverage), 0u);
  }
}

// 1/z or its second difference may overflow float (a clean Input error), never a NaN.
TEST(InkHardCases, ExtremeFiniteDepths) { expect_clean(InkHard::ExtremeFiniteDepths); }

TEST(InkHardCases, GrazingPlanes) { expect_clean(InkHard::GrazingPlanes); }

TEST(InkHardCases, BorderAndIds) { expect_clean(InkHard::BorderAndIds); }

namespace {

void exr_as_planes(const std::string& path, const std::vector<std::string>& channels) {
  std::string error;
  PlaneF src = inkwell::test::read_exr_channels(path, channels, error);
  ASSERT_FALSE(src.empty()) << error;
  for (const InkHardCase& c : inkwell::test::image_as_planes(path, src)) {
    size_t valid = 0;
    for (auto v : c.gb.valid.data) valid += v;
    std::printf("[hard] %s: %dx%d, %zu valid pixels, notes: %zu\n", c.name.c_str(), c.gb.width, c.gb.height, valid,
                c.gb.notes.size());
    expect_clean(c);
  }
}

}  // namespace

TEST(InkHardCases, AllHalfValuesAsPlanes) {
  INKWELL_REQUIRE_SHARED(path, "openexr-images/TestImages/AllHalfValues.exr");
  exr_as_planes(path, {"R", "G", "B"});
}

TEST(InkHardCases, WideFloatRangeAsPlanes) {
  INKWELL_REQUIRE_SHARED(path, "openexr-images/TestImages/WideFloatRange.exr");
  exr_as_planes(path, {"G"});
}

namespace {

// A checker of 3 px cells at depths 5 and 10: a depth jump every 3 px, dense enough that
// stroke() styles it by the distance transform, not by stamping discs.
GBuffer depth_checker(int w, int h) {
  PlaneF depth(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) depth.at(x, y) = ((x / 3 + y / 3) % 2) ? 10.f : 5.f;
  return inkwell::test::finalized(w, h, std::move(depth), inkwell::test::constant_normals(w, h, 0, 0, 1));
}

}  // namespace

// OpenCV's precise distance transform squares coordinates in float and in 32-bit ints: along rows
// wider than about 8200 px it gave wrong coverage, from 46341 px (2^15 sqrt 2) NaN. At 8300, around
// 46341, at 2^16 and at 100000 px every styled value is finite and, away from the image's ends,
// the 6-periodic checker's coverage is the narrow image's at the same phase (constant and
// depth-scaled widths, the widest stroke too).
TEST(InkHardCases, RowsWiderThanTheSquareOfAnIntStayExact) {
  const struct {
    int w, h;
  } sizes[] = {{8300, 16}, {46340, 16}, {46341, 16}, {65536, 8}, {100000, 1}};
  for (const auto& [width, ref_depth] : {std::pair{2.f, 0.f}, {2.f, 7.f}, {64.f, 0.f}}) {
    InkParams p;
    p.width_px = width;
    p.width_ref_depth = ref_depth;
    for (const auto& size : sizes) {
      SCOPED_TRACE(std::to_string(size.w) + "x" + std::to_string(size.h) + " width_px " + std::to_string(width) +
                   " width_ref_depth " + std::to_string(ref_depth));
      InkMasks narrow, wide;
      ASSERT_TRUE(inkwell::filters::detect_ink(depth_checker(600, size.h), narrow, p).ok());
      ASSERT_TRUE(inkwell::filters::detect_ink(depth_checker(size.w, size.h), wide, p).ok());
      ASSERT_EQ(check_masks(wide, size.w, size.h), "");
      ASSERT_GT(inkwell::test::count_nonzero(narrow.coverage), 0u);
      size_t differing = 0;
      for (int y = 0; y < size.h; ++y)
        for (int x = 40; x < size.w - 40; ++x)  // beyond the widest stroke's reach of the ends
          differing += wide.coverage.at(x, y) != narrow.coverage.at(300 + x % 6, y);
      EXPECT_EQ(differing, 0u);
    }
  }
}
