// gl::detect_ink vs filters::detect_ink on the ink hard-case table every backend runs
// (<inkwell/test/ink_hard_cases.h>: background values, all background, half-float and broken
// normals, 1xN / Nx1, extreme depths, grazing planes, an open tube's lip, id steps, the OpenEXR
// test images as planes). Every kernel x format: both succeed with tests/gl_ink/README.md's
// tolerance, or both fail with an Input error that starts "ink: " (never one without the other);
// no NaN in any GL output.
#include <inkwell/filters/ink.h>
#include <inkwell/gl/ink_gl.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <inkwell/test/exr_test_read.h>
#include <inkwell/test/filters_test_util.h>
#include <inkwell/test/ink_hard_cases.h>
#include <inkwell/test/shared_data.h>

#include "gl_ink_test_util.h"

using inkwell::PlaneF;
using inkwell::filters::InkParams;
using inkwell::gbuffer::GBuffer;
using inkwell::test::InkHard;
using inkwell::test::InkHardCase;
namespace filters = inkwell::filters;

namespace {

// Every kernel x format of the row: the two backends agree (see the header).
void expect_same(const InkHardCase& c) {
  inkwell::gl::Context* ctx = inkwell::test::ink_test_context();
  ASSERT_NE(ctx, nullptr);
  inkwell::test::for_each_kernel_and_format(c.params, [&](const InkParams& p) {
    const std::string label = inkwell::test::setting_label(c.name, p);
    SCOPED_TRACE(label);
    filters::InkMasks cpu, gl;
    const inkwell::Status cs = filters::detect_ink(c.gb, cpu, p);
    const inkwell::Status gs = inkwell::gl::detect_ink(*ctx, c.gb, gl, p);
    if (!cs.ok() || !gs.ok()) {
      std::printf("  [hard] %s: cpu \"%s\" | gl \"%s\"\n", label.c_str(), cs.message().c_str(), gs.message().c_str());
      ASSERT_EQ(cs.ok(), gs.ok()) << "one backend failed alone";
      EXPECT_EQ(gs.kind(), cs.kind());
      EXPECT_EQ(gs.message().rfind("ink: ", 0), 0u) << gs.message();
      return;
    }
    EXPECT_EQ(inkwell::test::check_masks(gl, c.gb.width, c.gb.height), "");
    const auto r = inkwell::test::compare_ink(cpu, gl, c.gb.width, c.gb.height,
                                              static_cast<int>(std::ceil(p.width_px / 2 + 0.5)));
    if (r.total_diff() || r.coverage_max > 0) inkwell::test::print_parity(label, r);
    inkwell::test::expect_parity(r, label);
  });
}

void expect_same(InkHard group) {
  for (const InkHardCase& c : inkwell::test::ink_hard_cases(group)) expect_same(c);
}

void exr_as_planes(const std::string& path, const std::vector<std::string>& channels) {
  std::string error;
  PlaneF src = inkwell::test::read_exr_channels(path, channels, error);
  ASSERT_FALSE(src.empty()) << error;
  for (const InkHardCase& c : inkwell::test::image_as_planes(path, src)) expect_same(c);
}

}  // namespace

TEST(GlInkHardCases, BackgroundDepthLargeInfiniteOrNaN) { expect_same(InkHard::BackgroundDepthLargeInfiniteOrNaN); }

TEST(GlInkHardCases, AllBackgroundAndAllSurface) { expect_same(InkHard::AllBackgroundAndAllSurface); }

TEST(GlInkHardCases, HalfFloatNormalsLongerThanOne) { expect_same(InkHard::HalfFloatNormalsLongerThanOne); }

TEST(GlInkHardCases, ZeroNaNAndUnnormalizedNormals) { expect_same(InkHard::ZeroNaNAndUnnormalizedNormals); }

TEST(GlInkHardCases, DegenerateSizes) { expect_same(InkHard::DegenerateSizes); }

TEST(GlInkHardCases, ExtremeFiniteDepths) { expect_same(InkHard::ExtremeFiniteDepths); }

// D2(1/z) is 0 up to rounding on the plane: the backends must agree on the rounding.
TEST(GlInkHardCases, GrazingPlanes) { expect_same(InkHard::GrazingPlanes); }

TEST(GlInkHardCases, BorderAndIds) { expect_same(InkHard::BorderAndIds); }

TEST(GlInkHardCases, AllHalfValuesAsPlanes) {
  INKWELL_REQUIRE_SHARED(path, "openexr-images/TestImages/AllHalfValues.exr");
  exr_as_planes(path, {"R", "G", "B"});
}

TEST(GlInkHardCases, WideFloatRangeAsPlanes) {
  INKWELL_REQUIRE_SHARED(path, "openexr-images/TestImages/WideFloatRange.exr");
  exr_as_planes(path, {"G"});
}

// keep_lines / keep_coverage on the GL backend: the same styled masks as with everything kept
// (and as the CPU's lean call), no centre line and no union handed back.
TEST(GlInkHardCases, DroppingLinesAndCoverageLeavesTheStyledMasksAlone) {
  inkwell::gl::Context* ctx = inkwell::test::ink_test_context();
  ASSERT_NE(ctx, nullptr);
  const GBuffer gb = inkwell::test::smooth_scene();
  InkParams all, lean;
  lean.keep_lines = false;
  lean.keep_coverage = false;
  filters::InkMasks gl_all, gl_lean, cpu_lean;
  ASSERT_TRUE(inkwell::gl::detect_ink(*ctx, gb, gl_all, all).ok());
  ASSERT_TRUE(inkwell::gl::detect_ink(*ctx, gb, gl_lean, lean).ok());
  ASSERT_TRUE(filters::detect_ink(gb, cpu_lean, lean).ok());
  int present = 0;
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) {
    EXPECT_EQ(gl_lean.styled[t].data, gl_all.styled[t].data) << "type " << t;
    EXPECT_TRUE(gl_lean.lines[t].empty()) << "type " << t;
    EXPECT_EQ(gl_lean.styled[t].empty(), cpu_lean.styled[t].empty()) << "type " << t;
    if (gl_lean.styled[t].empty()) continue;
    ++present;
    float diff = 0;
    for (size_t i = 0; i < gl_lean.styled[t].data.size(); ++i)
      diff = std::max(diff, std::fabs(gl_lean.styled[t].data[i] - cpu_lean.styled[t].data[i]));
    EXPECT_LE(diff, 1e-6f) << "type " << t;  // tolerance 1 of tests/gl_ink/README.md
  }
  EXPECT_GE(present, 3);
  EXPECT_TRUE(gl_lean.coverage.empty());
  EXPECT_FALSE(gl_all.coverage.empty());
}
