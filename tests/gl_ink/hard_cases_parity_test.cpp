// detect_ink_gl vs detect_ink on the hard cases of tests/filters/ink_hard_cases_test.cpp (built
// the same way: finalize_gbuffer as the reader leaves them) plus a few the GL path adds: all
// background, a grazing perspective plane, an open tube's lip (border), id steps, 1xN / Nx1.
// Every kernel x format: both succeed with the README's tolerance, or both fail with an Input
// error that starts "ink: " (never one without the other); no NaN in any GL output.
#include <inkwell/filters/ink.h>
#include <inkwell/gl/ink_gl.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "../filters/exr_test_read.h"
#include "../filters/filters_test_util.h"
#include "gl_ink_test_util.h"
#include "shared_data.h"

using inkwell::Mask;
using inkwell::PlaneF;
using inkwell::filters::GBufferFormat;
using inkwell::filters::InkParams;
using inkwell::gbuffer::GBuffer;
namespace filters = inkwell::filters;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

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

// Every kernel x format x {default, crease off}: the two backends agree (see the header).
void expect_same(const GBuffer& gb, const std::string& what, InkParams base = InkParams{}) {
  inkwell::gl::Context* ctx = inkwell::test::ink_test_context();
  ASSERT_NE(ctx, nullptr);
  for (filters::KernelKind kind : inkwell::test::all_kinds())
    for (GBufferFormat format : {GBufferFormat::Float32, GBufferFormat::Rgba16, GBufferFormat::Rgba8}) {
      InkParams p = base;
      p.kernel = kind;
      p.format = format;
      const std::string label = what + " " + filters::to_string(kind) + " " + filters::to_string(format);
      SCOPED_TRACE(label);
      filters::InkMasks cpu, gl;
      const inkwell::Status c = filters::detect_ink(gb, cpu, p);
      const inkwell::Status g = inkwell::gl::detect_ink_gl(*ctx, gb, gl, p);
      if (!c.ok() || !g.ok()) {
        std::printf("  [hard] %s: cpu \"%s\" | gl \"%s\"\n", label.c_str(), c.message().c_str(), g.message().c_str());
        ASSERT_EQ(c.ok(), g.ok()) << "one backend failed alone";
        EXPECT_EQ(g.kind(), c.kind());
        EXPECT_EQ(g.message().rfind("ink: ", 0), 0u) << g.message();
        continue;
      }
      EXPECT_EQ(inkwell::test::check_masks(gl, gb.width, gb.height), "");
      const auto r = inkwell::test::compare_ink(cpu, gl, gb.width, gb.height,
                                                static_cast<int>(std::ceil(p.width_px / 2 + 0.5)));
      if (r.total_diff() || r.coverage_max > 0) inkwell::test::print_parity(label, r);
      inkwell::test::expect_parity(r, label);
    }
}

// tests/filters/ink_hard_cases_test.cpp's 20x16 surface with a 6x6 hole of background `bg`.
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

TEST(GlInkHardCases, BackgroundDepthLargeInfiniteOrNaN) {
  for (float bg : {1e10f, 1e30f, std::numeric_limits<float>::max(), kInf, -kInf, kNaN})
    expect_same(with_background(bg), "background " + std::to_string(bg));
}

TEST(GlInkHardCases, AllBackgroundAndAllSurface) {
  expect_same(finalized(12, 9, PlaneF(12, 9, 1, 1e10f), PlaneF(12, 9, 3, 0.f)), "all background");
  expect_same(finalized(12, 9, PlaneF(12, 9, 1, 3.f), inkwell::test::constant_normals(12, 9, 0, 0, 1)), "flat");
}

TEST(GlInkHardCases, HalfFloatNormalsLongerThanOne) {
  const float c = inkwell::test::round_to_half(0.5774f);
  const int w = 16, h = 8;
  PlaneF normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x)
      for (int k = 0; k < 3; ++k) normal.at(x, y, k) = c;
  const GBuffer gb = finalized(w, h, PlaneF(w, h, 1, 3.f), normal);
  InkParams p;
  for (float deg : {50.f, 60.f}) {
    p.crease_deg = deg;
    p.crease_span_px = 1;
    expect_same(gb, "half normals " + std::to_string(deg), p);
  }
}

TEST(GlInkHardCases, ZeroNaNAndUnnormalizedNormals) {
  const int w = 16, h = 8;
  PlaneF unit = inkwell::test::constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x) unit.at(x, y, 0) = 1.f, unit.at(x, y, 2) = 0.f;
  PlaneF broken = unit;
  for (int y = 0; y < h; ++y) {
    for (int k = 0; k < 3; ++k) broken.at(3, y, k) = 0.f;
    broken.at(11, y, 1) = kNaN;
  }
  PlaneF long3 = unit;
  for (float& v : long3.data) v *= 3.f;
  expect_same(finalized(w, h, PlaneF(w, h, 1, 3.f), broken), "zero / NaN normals");
  expect_same(finalized(w, h, PlaneF(w, h, 1, 3.f), long3), "length-3 normals");
}

// 1x1, 1xN, Nx1, 2x1, 1x2 (and 1x40 / 40x1 with several jumps): a depth step and a 90 deg
// normal step along the long axis, background at one end.
TEST(GlInkHardCases, DegenerateSizes) {
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}, std::pair{2, 1}, std::pair{1, 2},
                      std::pair{1, 40}, std::pair{40, 1}}) {
    const int len = std::max(w, h);
    PlaneF depth(w, h, 1, 1.f), normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
    for (int i = len / 2; i < len && len > 1; ++i) {
      const int x = w > 1 ? i : 0, y = w > 1 ? 0 : i;
      depth.at(x, y) = i > 3 * len / 4 ? 3.f : 1.5f;
      normal.at(x, y, 0) = 1.f;
      normal.at(x, y, 2) = 0.f;
    }
    if (len > 3) depth.at(w - 1, h - 1) = 1e10f;
    expect_same(finalized(w, h, depth, normal), std::to_string(w) + "x" + std::to_string(h));
  }
}

TEST(GlInkHardCases, ExtremeFiniteDepths) {
  for (auto [a, b] : {std::pair{1e-30f, 2e-30f}, std::pair{1e-38f, 1.f}, std::pair{1e8f, 9e8f}}) {
    PlaneF depth(8, 8, 1, a);
    for (int y = 0; y < 8; ++y)
      for (int x = 4; x < 8; ++x) depth.at(x, y) = b;
    expect_same(finalized(8, 8, depth, inkwell::test::constant_normals(8, 8, 0, 0, 1)),
                "depth " + std::to_string(a) + " | " + std::to_string(b));
  }
}

// A ground plane seen at a grazing angle (exact perspective depth): D2(1/z) is 0 up to rounding,
// so neither backend may draw lines on it, and they must agree on the rounding.
TEST(GlInkHardCases, GrazingPlanes) {
  const int w = 64, h = 48;
  const inkwell::gbuffer::Intrinsics k{40.0, 40.0, w / 2.0, h / 2.0};
  for (const double tilt : {0.02, 0.2, 0.9}) {
    const double ny = std::cos(tilt), nz = std::sin(tilt);
    GBuffer gb = finalized(w, h, inkwell::test::perspective_plane_depth(w, h, k, 0, ny, nz, -1.5),
                           inkwell::test::constant_normals(w, h, 0, ny, nz));
    gb.intrinsics = k;
    gb.normal_space = inkwell::gbuffer::NormalSpace::View;
    expect_same(gb, "grazing plane tilt " + std::to_string(tilt));
  }
}

// The lip of an open tube (border) and id steps (material, object) with depth ordering.
TEST(GlInkHardCases, BorderAndIds) {
  const int w = 16, h = 12;
  PlaneF depth(w, h, 1, 1.f), object(w, h, 1, 5.f), material(w, h, 1, 1.f);
  for (int y = 0; y < h; ++y)
    for (int x = 8; x < w; ++x) depth.at(x, y) = 2.f;
  for (int y = 6; y < h; ++y)
    for (int x = 0; x < w; ++x) material.at(x, y) = 2.f, object.at(x, y) = x < 4 ? 6.f : 5.f;
  GBuffer gb = finalized(w, h, depth, inkwell::test::constant_normals(w, h, 0, 0, 1));
  gb.planes[inkwell::gbuffer::kObjectId] = object;
  gb.planes[inkwell::gbuffer::kMaterialId] = material;
  gb.intrinsics = {16.0, 16.0, w / 2.0, h / 2.0};
  gb.normal_space = inkwell::gbuffer::NormalSpace::View;
  expect_same(gb, "tube lip with ids");
  gb.planes.erase(inkwell::gbuffer::kDepth);
  InkParams ids_only = inkwell::test::ink_only({filters::EdgeType::Material, filters::EdgeType::Object});
  expect_same(gb, "ids without depth", ids_only);
}

namespace {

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
  expect_same(gb, path);
  InkParams no_crease;
  no_crease.crease = false;
  expect_same(gb, path + " (no crease)", no_crease);
}

}  // namespace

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
  ASSERT_TRUE(inkwell::gl::detect_ink_gl(*ctx, gb, gl_all, all).ok());
  ASSERT_TRUE(inkwell::gl::detect_ink_gl(*ctx, gb, gl_lean, lean).ok());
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
