// Hard cases for detect_ink: no input may put NaN or Inf into any output (lines, styled, coverage),
// crash, or fail without a clean message. Non-finite values are prepared as the reader prepares
// them: gbuffer::finalize_gbuffer marks non-finite and >= 1e9 depth as background and replaces
// NaN / Inf by 0 (a normal with a bad component becomes the zero vector).
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "exr_test_read.h"
#include "filters_test_util.h"
#include "shared_data.h"

using inkwell::Mask;
using inkwell::PlaneF;
using inkwell::filters::EdgeType;
using inkwell::filters::GBufferFormat;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::filters::KernelKind;
using inkwell::gbuffer::GBuffer;
using inkwell::test::check_masks;
using inkwell::test::lines_of;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

const std::vector<GBufferFormat> kFormats = {GBufferFormat::Float32, GBufferFormat::Rgba16, GBufferFormat::Rgba8};

// As the reader leaves it: sizes checked, valid from depth, NaN / Inf replaced.
GBuffer finalized(int w, int h, PlaneF depth, PlaneF normal) {
  GBuffer gb;
  gb.width = w;
  gb.height = h;
  if (!depth.empty()) gb.planes[inkwell::gbuffer::kDepth] = std::move(depth);
  if (!normal.empty()) gb.planes[inkwell::gbuffer::kNormal] = std::move(normal);
  const auto s = inkwell::gbuffer::finalize_gbuffer(gb);
  EXPECT_TRUE(s.ok()) << s.message();
  return gb;
}

// Every kernel x format: ok with clean masks, or (when `input_error_ok`) a clean Input error.
void expect_clean(const GBuffer& gb, const std::string& what, bool input_error_ok = false,
                  InkParams base = InkParams{}) {
  for (KernelKind kind : inkwell::test::all_kinds())
    for (GBufferFormat format : kFormats) {
      SCOPED_TRACE(what + " " + inkwell::filters::to_string(kind) + " " + inkwell::filters::to_string(format));
      InkParams p = base;
      p.kernel = kind;
      p.format = format;
      InkMasks m;
      const auto s = inkwell::filters::detect_ink(gb, m, p);
      if (s.ok()) {
        EXPECT_EQ(check_masks(m, gb.width, gb.height), "");
      } else {
        std::printf("[hard] %s %s %s: %s\n", what.c_str(), inkwell::filters::to_string(kind),
                    inkwell::filters::to_string(format), s.message().c_str());
        EXPECT_TRUE(input_error_ok) << s.message();
        EXPECT_EQ(s.kind(), inkwell::ErrorKind::Input) << s.message();
        EXPECT_EQ(s.message().rfind("ink: ", 0), 0u) << s.message();
      }
    }
}

// A 20x16 surface, depth 2 on the left half, 2.4 on the right, normals (0,0,1) | (1,0,0), with a
// 6x6 hole of background `bg` in the middle.
GBuffer with_background(float bg) {
  const int w = 20, h = 16;
  PlaneF depth(w, h, 1, 2.f), normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x) {
      depth.at(x, y) = 2.4f;
      normal.at(x, y, 0) = 1.f;
      normal.at(x, y, 2) = 0.f;
    }
  for (int y = 5; y < 11; ++y)
    for (int x = 7; x < 13; ++x) {
      depth.at(x, y) = bg;
      for (int c = 0; c < 3; ++c) normal.at(x, y, c) = bg == bg ? 0.f : kNaN;
    }
  return finalized(w, h, depth, normal);
}

}  // namespace

TEST(InkHardCases, BackgroundDepthLargeInfiniteOrNaN) {
  GBuffer ref = with_background(1e10f);
  InkMasks want;
  ASSERT_TRUE(inkwell::filters::detect_ink(ref, want).ok());
  for (float bg : {1e10f, 1e30f, std::numeric_limits<float>::max(), kInf, -kInf, kNaN}) {
    const GBuffer gb = with_background(bg);
    expect_clean(gb, "background " + std::to_string(bg));
    // Background (>= 1e9 or non-finite, -inf included) never enters a filter: the answer is 1e10's.
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(gb, m).ok());
    for (EdgeType t : inkwell::test::all_edge_types())
      EXPECT_EQ(lines_of(m, t).data, lines_of(want, t).data) << bg << " " << inkwell::filters::to_string(t);
  }
}

// (0.5774, 0.5774, 0.5774) rounded to half is 0.57763671875 per component: N.N = 1.00098 > 1.
// Against (0, 0, 1) the angle is acos(0.57764 / 1.00049) = 54.74 deg: a crease at crease_deg 50,
// none at 60, and no NaN anywhere (the test is on cosines, never acos).
TEST(InkHardCases, HalfFloatNormalsLongerThanOne) {
  const float c = inkwell::test::round_to_half(0.5774f);
  ASSERT_EQ(c, 0.57763671875f);
  ASSERT_GT(3.0 * c * c, 1.0);
  const int w = 16, h = 8;
  PlaneF normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x)
      for (int k = 0; k < 3; ++k) normal.at(x, y, k) = c;
  const GBuffer gb = finalized(w, h, PlaneF(w, h, 1, 3.f), normal);
  expect_clean(gb, "half normals");
  InkParams p = inkwell::test::ink_only({EdgeType::Crease});
  p.crease_span_px = 1;
  for (float deg : {50.f, 60.f}) {
    p.crease_deg = deg;
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
    EXPECT_EQ(inkwell::test::count_ones(lines_of(m, EdgeType::Crease)), deg == 50.f ? 2u * h : 0u) << deg;
  }
}

// Zero normals on surface pixels (a column, and NaN ones that the reader zeroes), and normals of
// length 3: no NaN; the length-3 field gives the unit field's crease (the cosine test is scale-free).
TEST(InkHardCases, ZeroNaNAndUnnormalizedNormals) {
  const int w = 16, h = 8;
  PlaneF unit = inkwell::test::constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x) unit.at(x, y, 0) = 1.f, unit.at(x, y, 2) = 0.f;
  PlaneF broken = unit;
  for (int y = 0; y < h; ++y) {
    for (int k = 0; k < 3; ++k) broken.at(3, y, k) = 0.f;
    broken.at(11, y, 1) = kNaN;  // whole vector -> 0 in finalize
  }
  PlaneF long3 = unit;
  for (float& v : long3.data) v *= 3.f;
  const GBuffer gb_broken = finalized(w, h, PlaneF(w, h, 1, 3.f), broken);
  EXPECT_EQ(gb_broken.find("normal")->at(11, 2, 1), 0.f);
  expect_clean(gb_broken, "zero / NaN normals");
  const GBuffer gb_unit = finalized(w, h, PlaneF(w, h, 1, 3.f), unit);
  const GBuffer gb_long = finalized(w, h, PlaneF(w, h, 1, 3.f), long3);
  expect_clean(gb_long, "length-3 normals");
  InkMasks a, b;
  ASSERT_TRUE(inkwell::filters::detect_ink(gb_unit, a).ok());
  ASSERT_TRUE(inkwell::filters::detect_ink(gb_long, b).ok());
  EXPECT_EQ(lines_of(a, EdgeType::Crease).data, lines_of(b, EdgeType::Crease).data);
  EXPECT_GT(inkwell::test::count_ones(lines_of(a, EdgeType::Crease)), 0u);
}

// 1x1, 1xN, Nx1 (and 2x1): every kernel and format, a depth step and a 90 deg normal step along
// the long axis, background pixels at one end. The derivative needs no neighbour beyond the image.
TEST(InkHardCases, DegenerateSizes) {
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}, std::pair{2, 1}, std::pair{1, 2}}) {
    const int len = std::max(w, h);
    PlaneF depth(w, h, 1, 1.f), normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
    for (int i = len / 2; i < len && len > 1; ++i) {
      const int x = w > 1 ? i : 0, y = w > 1 ? 0 : i;
      depth.at(x, y) = 1.5f;
      normal.at(x, y, 0) = 1.f;
      normal.at(x, y, 2) = 0.f;
    }
    if (len > 3) depth.at(w - 1, h - 1) = 1e10f;
    const GBuffer gb = finalized(w, h, depth, normal);
    expect_clean(gb, std::to_string(w) + "x" + std::to_string(h));
    // The 1x1 image has nothing to compare: no ink.
    if (len == 1) {
      InkMasks m;
      ASSERT_TRUE(inkwell::filters::detect_ink(gb, m).ok());
      EXPECT_EQ(inkwell::test::count_nonzero(m.coverage), 0u);
    }
  }
}

// A surface with every valid depth tiny (1e-30) or huge (1e8 .. 9e8): 1/z or its second difference
// may overflow float (a clean Input error), never a NaN.
TEST(InkHardCases, ExtremeFiniteDepths) {
  for (auto [a, b] : {std::pair{1e-30f, 2e-30f}, std::pair{1e-38f, 1.f}, std::pair{1e8f, 9e8f}}) {
    PlaneF depth(8, 8, 1, a);
    for (int y = 0; y < 8; ++y)
      for (int x = 4; x < 8; ++x) depth.at(x, y) = b;
    expect_clean(finalized(8, 8, depth, inkwell::test::constant_normals(8, 8, 0, 0, 1)),
                 "depth " + std::to_string(a) + " | " + std::to_string(b), true);
  }
}

namespace {

// An OpenEXR test image as both the depth (first channel) and the normal plane (first three
// channels, the single one repeated), prepared as the reader would.
void exr_as_planes(const std::string& path, const std::vector<std::string>& channels) {
  std::string error;
  PlaneF src = inkwell::test::read_exr_channels(path, channels, error);
  ASSERT_FALSE(src.empty()) << error;
  const int w = src.width, h = src.height, c = src.channels;
  PlaneF depth(w, h, 1), normal(w, h, 3);
  for (size_t p = 0; p < src.pixel_count(); ++p) {
    depth.data[p] = src.data[p * c];
    for (int k = 0; k < 3; ++k) normal.data[p * 3 + k] = src.data[p * c + (c >= 3 ? k : 0)];
  }
  const GBuffer gb = finalized(w, h, depth, normal);
  size_t valid = 0;
  for (auto v : gb.valid.data) valid += v;
  std::printf("[hard] %s: %dx%d, %zu valid pixels, notes: %zu\n", path.c_str(), w, h, valid, gb.notes.size());
  expect_clean(gb, path, true);
  InkParams no_crease;
  no_crease.crease = false;  // normals that overflow the filter must not hide the depth path's behaviour
  expect_clean(gb, path + " (no crease)", true, no_crease);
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
