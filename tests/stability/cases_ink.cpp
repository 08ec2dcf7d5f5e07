// The ink detector's hard cases: each input goes through filters::detect_ink and, in GL builds,
// gl::detect_ink (ink_everywhere): both must give clean masks, satisfy the analytic
// expectation, and agree within kInkCoverageTol. The inputs shared with tests/filters and
// tests/gl_ink come from their one table (<inkwell/test/ink_hard_cases.h>).
#include <inkwell/gbuffer/exr_io.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "hard_case.h"
#include <inkwell/test/shared_data.h>
#include "stability_util.h"

namespace inkwell::stability {
namespace {

using filters::EdgeType;
using filters::GBufferFormat;
using filters::InkMasks;
using filters::InkParams;
using filters::KernelKind;
using test::ink_hard_cases;
using test::ink_only;
using test::InkHard;
using test::InkHardCase;

/// Every kernel x format of `base`, through ink_everywhere.
void all_settings(const gbuffer::GBuffer& gb, const std::string& what, const InkCheck& check = {},
                  InkParams base = {}) {
  test::for_each_kernel_and_format(base, [&](const InkParams& p) {
    ink_everywhere(gb, p, test::setting_label(what, p), check);
  });
}

/// Every kernel x format of a table row (its parameters as the base).
void all_settings(const InkHardCase& c, const InkCheck& check = {}) { all_settings(c.gb, c.name, check, c.params); }

/// The w x h window at (x, y) of every plane and the valid mask.
gbuffer::GBuffer crop(const gbuffer::GBuffer& gb, int x0, int y0, int w, int h) {
  gbuffer::GBuffer out = gb;
  out.width = w, out.height = h;
  for (auto& [name, plane] : out.planes) {
    const PlaneF& src = gb.planes.at(name);
    plane = PlaneF(w, h, src.channels);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < src.channels; ++c) plane.at(x, y, c) = src.at(x0 + x, y0 + y, c);
  }
  out.valid = Mask(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.valid.at(x, y) = gb.valid.at(x0 + x, y0 + y);
  return out;
}

}  // namespace

void ink_background_values() {
  InkMasks want;
  ASSERT_TRUE(filters::detect_ink(test::background_hole(1e10f), want).ok());
  ASSERT_GT(count_on(lines_of(want, EdgeType::Silhouette)), 0u) << "the hole's rim is a silhouette";
  // Backgrounds 1e10, 1e30, FLT_MAX, +-inf, NaN.
  for (const InkHardCase& c : ink_hard_cases(InkHard::BackgroundDepthLargeInfiniteOrNaN)) {
    ASSERT_EQ(non_finite(c.gb), 0u);
    all_settings(c);
    // Background never enters a filter: every line type equals the 1e10 hole's (default params).
    InkMasks m;
    ASSERT_TRUE(filters::detect_ink(c.gb, m).ok());
    for (EdgeType t : test::all_edge_types())
      EXPECT_EQ(plane_diff(lines_of(m, t), lines_of(want, t)), "") << c.name << " " << filters::to_string(t);
  }
}

void ink_all_background() {
  const InkHardCase c = ink_hard_cases(InkHard::AllBackgroundAndAllSurface).at(0);
  ASSERT_EQ(c.name, "all background");
  all_settings(c, [](const InkMasks& m, const std::string&) {
    EXPECT_EQ(count_on(m.coverage), 0u);
    EXPECT_EQ(*std::max_element(m.coverage.data.begin(), m.coverage.data.end()), 0.f);
  });
}

void ink_constant_surface() {
  const gbuffer::GBuffer gb = finalized(17, 9, PlaneF(17, 9, 1, 3.f), constant_normals(17, 9, 0, 0, 1));
  all_settings(gb, "constant", [](const InkMasks& m, const std::string&) {
    EXPECT_EQ(*std::max_element(m.coverage.data.begin(), m.coverage.data.end()), 0.f) << "no ink at all";
  });
}

void ink_depth_step() {
  // depth 2 | 4 between columns 11 and 12: 1/z = 0.5 | 0.25. D2 = 0.5 - 1 + 0.25 = -0.25 at
  // x = 11 (relative 50 % >> depth_rel 1 %), +0.25 at x = 12 (the far side), 0 elsewhere.
  const int w = 24, h = 12;
  PlaneF depth(w, h, 1, 2.f);
  for (int y = 0; y < h; ++y)
    for (int x = 12; x < w; ++x) depth.at(x, y) = 4.f;
  const gbuffer::GBuffer gb = finalized(w, h, depth, constant_normals(w, h, 0, 0, 1));
  const PlaneF want = marks(w, h, [](int x, int) { return x == 11; });
  all_settings(gb, "depth step", [&](const InkMasks& m, const std::string&) {
    EXPECT_EQ(plane_diff(lines_of(m, EdgeType::Silhouette), want), "");
    EXPECT_EQ(count_on(lines_of(m, EdgeType::Crease)), 0u);
  });
}

void ink_normal_step() {
  // Normals (0,0,1) | (1,0,0) between columns 11 and 12 on a constant depth: a 90 deg turn; the
  // band is thinned to the symmetric pair (11, 12) (ink.h), by the input's mirror symmetry.
  const int w = 24, h = 12;
  PlaneF normal = constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 12; x < w; ++x) normal.at(x, y, 0) = 1.f, normal.at(x, y, 2) = 0.f;
  const gbuffer::GBuffer gb = finalized(w, h, PlaneF(w, h, 1, 3.f), normal);
  const PlaneF want = marks(w, h, [](int x, int) { return x == 11 || x == 12; });
  all_settings(gb, "normal step", [&](const InkMasks& m, const std::string&) {
    EXPECT_EQ(plane_diff(lines_of(m, EdgeType::Crease), want), "");
    EXPECT_EQ(count_on(lines_of(m, EdgeType::Silhouette)), 0u);
  });
}

void ink_crease_threshold() {
  // (0,0,1) | (sin a, 0, cos a): the normals either side are exactly these, so the turn is a;
  // crease_deg 60 fires for a = 61 and not for 59 (cos 59 - cos 60 = 0.015 >> float rounding).
  const int w = 24, h = 10;
  for (double deg : {59.0, 61.0}) {
    const double a = deg * 3.14159265358979323846 / 180;
    PlaneF normal = constant_normals(w, h, 0, 0, 1);
    for (int y = 0; y < h; ++y)
      for (int x = 12; x < w; ++x) normal.at(x, y, 0) = float(std::sin(a)), normal.at(x, y, 2) = float(std::cos(a));
    const gbuffer::GBuffer gb = finalized(w, h, PlaneF(w, h, 1, 3.f), normal);
    for (KernelKind k : test::all_kinds()) {
      InkParams p = ink_only({EdgeType::Crease});
      p.kernel = k;
      ink_everywhere(gb, p, std::to_string(deg) + " deg " + filters::to_string(k),
                     [&](const InkMasks& m, const std::string&) {
                       EXPECT_EQ(count_on(lines_of(m, EdgeType::Crease)), deg > 60 ? 2u * h : 0u);
                     });
    }
  }
}

void ink_half_float_normals() {
  // 0.5774 rounded to half: 0.5774 * 2048 = 1182.5... -> 1183 / 2048 = 0.57763671875 (10-bit
  // mantissa, exponent -1); N.N = 3 c^2 = 1.000977 > 1. The angle to (0,0,1) is acos(c / (sqrt3 c))
  // = acos(1/sqrt3) = 54.7356 deg whatever c: a crease at crease_deg 50, none at 60, no NaN.
  const gbuffer::GBuffer gb = test::half_float_normals();
  const float c = gb.find(gbuffer::kNormal)->at(gb.width - 1, 0, 0);
  ASSERT_EQ(c, 1183.f / 2048.f);
  ASSERT_GT(3.0 * c * c, 1.0);
  const int h = gb.height;
  for (const InkHardCase& row : ink_hard_cases(InkHard::HalfFloatNormalsLongerThanOne)) all_settings(row);
  for (float deg : {50.f, 60.f}) {
    InkParams p = ink_only({EdgeType::Crease});
    p.crease_span_px = 1;
    p.crease_deg = deg;
    ink_everywhere(gb, p, "half normals crease_deg " + std::to_string(deg), [&](const InkMasks& m, const std::string&) {
      EXPECT_EQ(count_on(lines_of(m, EdgeType::Crease)), deg == 50.f ? 2u * h : 0u);
    });
  }
}

void ink_zero_nan_long_normals() {
  // Rows: a zero column and a NaN one (the reader zeroes the whole vector), and length-3 normals.
  EXPECT_EQ(test::turn_normals(1.f, true).find(gbuffer::kNormal)->at(11, 2, 1), 0.f);
  for (const InkHardCase& c : ink_hard_cases(InkHard::ZeroNaNAndUnnormalizedNormals)) all_settings(c);
  // The crease test compares cosines A.B < cos(t)|A||B|: invariant under scaling the normals.
  InkMasks want;
  ASSERT_TRUE(filters::detect_ink(test::turn_normals(1.f, false), want).ok());
  ASSERT_GT(count_on(lines_of(want, EdgeType::Crease)), 0u);
  InkMasks got;
  ASSERT_TRUE(filters::detect_ink(test::turn_normals(3.f, false), got).ok());
  EXPECT_EQ(plane_diff(lines_of(got, EdgeType::Crease), lines_of(want, EdgeType::Crease)), "");
}

void ink_tiny_images() {
  // 1x1 .. 40x1: a depth step and a 90 deg normal step along the long side, background at the far end.
  for (const InkHardCase& c : ink_hard_cases(InkHard::DegenerateSizes)) {
    const int len = std::max(c.gb.width, c.gb.height);
    all_settings(c, [&](const InkMasks& m, const std::string&) {
      // 1x1: no neighbour, nothing to compare, no ink. Longer: the surface pixel next to the
      // background is a silhouette (ink.h: "a surface pixel next to background").
      if (len == 1) {
        EXPECT_EQ(*std::max_element(m.coverage.data.begin(), m.coverage.data.end()), 0.f);
      }
      if (len > 3) {
        EXPECT_EQ(lines_of(m, EdgeType::Silhouette).data[size_t(len - 2)], 1.f);
      }
    });
  }
}

void ink_grazing_planes() {
  // Plane n.X = -1.5, n = (0, cos t, sin t), seen through a pinhole: the depth of pixel (x, y) is
  // z = 1.5 / (sin t - cos t * ry), ry = -(y + 0.5 - cy) / f, in double. f is chosen so that the
  // whole image sees the plane (|ry| < tan t). 1/z is affine in (x, y): D2 = 0 up to rounding,
  // far below depth_rel; the normal is constant: no line of any type.
  const int w = 40, h = 16;
  for (auto [tilt, f] : {std::pair{0.02, 700.0}, std::pair{0.2, 60.0}, std::pair{0.9, 16.0}}) {
    ASSERT_LT(h / (2 * f), std::tan(tilt));
    const double ny = std::cos(tilt), nz = std::sin(tilt);
    PlaneF depth(w, h, 1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) depth.at(x, y) = float(1.5 / (nz - ny * (-(y + 0.5 - h / 2.0) / f)));
    gbuffer::GBuffer gb = finalized(w, h, depth, constant_normals(w, h, 0, float(ny), float(nz)));
    gb.intrinsics = {f, f, w / 2.0, h / 2.0};
    gb.normal_space = gbuffer::NormalSpace::View;
    all_settings(gb, "grazing plane " + std::to_string(tilt), [&](const InkMasks& m, const std::string&) {
      EXPECT_EQ(*std::max_element(m.coverage.data.begin(), m.coverage.data.end()), 0.f);
    });
  }
}

void ink_id_steps() {
  // An object id step 5 | 6, then (alone) a material id step 1 | 2, between columns 7 and 8;
  // depth 2 | 2.01 (a 0.5 % jump: below depth_rel, no silhouette). The nearer pixel of the pair,
  // column 7, carries the line (ink.h): that type's lines = column 7 exactly, the other type none.
  const int w = 16, h = 12;
  for (EdgeType type : {EdgeType::Object, EdgeType::Material}) {
    PlaneF depth(w, h, 1, 2.f), object(w, h, 1, 5.f), material(w, h, 1, 1.f);
    for (int y = 0; y < h; ++y)
      for (int x = 8; x < w; ++x) {
        depth.at(x, y) = 2.01f;
        (type == EdgeType::Object ? object : material).at(x, y) = type == EdgeType::Object ? 6.f : 2.f;
      }
    gbuffer::GBuffer gb = finalized(w, h, depth, constant_normals(w, h, 0, 0, 1));
    gb.planes[gbuffer::kObjectId] = object;
    gb.planes[gbuffer::kMaterialId] = material;
    const PlaneF want = marks(w, h, [](int x, int) { return x == 7; });
    const EdgeType other = type == EdgeType::Object ? EdgeType::Material : EdgeType::Object;
    all_settings(gb, std::string(filters::to_string(type)) + " step", [&](const InkMasks& m, const std::string&) {
      EXPECT_EQ(count_on(lines_of(m, EdgeType::Silhouette)), 0u);
      EXPECT_EQ(plane_diff(lines_of(m, type), want), "");
      EXPECT_EQ(count_on(lines_of(m, other)), 0u);
    });
  }
}

void ink_extreme_depths() {
  // 1/z or its second difference may overflow float: a clean Input error starting "ink: " from
  // both backends alike, or clean masks; never a NaN.
  // Depths 1e-30 | 2e-30, 1e-38 | 1, 1e8 | 9e8 on 8x8.
  for (const InkHardCase& row : ink_hard_cases(InkHard::ExtremeFiniteDepths)) {
    const gbuffer::GBuffer& gb = row.gb;
    test::for_each_kernel_and_format(row.params, [&](const InkParams& p) {
      SCOPED_TRACE(test::setting_label(row.name, p));
      InkMasks cpu;
      const Status c = filters::detect_ink(gb, cpu, p);
#ifdef INKWELL_STABILITY_HAVE_GL
      InkMasks glm;
      gl::Context* ctx = test::test_context();
      ASSERT_NE(ctx, nullptr);
      const Status g = gl::detect_ink(*ctx, gb, glm, p);
      ASSERT_EQ(c.ok(), g.ok()) << "cpu: " << c.message() << " | gl: " << g.message();
      if (g.ok()) {
        EXPECT_EQ(mask_problems(glm, 8, 8), "");
        EXPECT_EQ(ink_parity(cpu, glm), "");
      } else {
        EXPECT_EQ(g.kind(), ErrorKind::Input);
        EXPECT_EQ(g.message().rfind("ink: ", 0), 0u) << g.message();
      }
#endif
      if (c.ok()) {
        EXPECT_EQ(mask_problems(cpu, 8, 8), "");
      } else {
        EXPECT_EQ(c.kind(), ErrorKind::Input);
        EXPECT_EQ(c.message().rfind("ink: ", 0), 0u) << c.message();
      }
    });
  }
}

void ink_openexr_test_images() {
  // The OpenEXR test images as normal and depth planes, read by the G-buffer reader (which
  // counts and replaces NaN / Inf: BrightRingsNanInf holds both; AllHalfValues every half value,
  // WideFloatRange -1.7e38 .. 1.7e38). No plane keeps a NaN; the ink either gives clean masks (equal
  // across backends) or a clean Input error starting "ink: " from both. The CPU runs the whole
  // image (every kernel x format on AllHalfValues); GLSL runs sobel3 float32 (and rgba8 on
  // AllHalfValues) on a window holding the hard values (softpipe takes seconds per 800x800 call):
  // BrightRings' centre (all its 2 NaN and 4 Inf pixels per channel, by oiiotool --printstats) and
  // WideFloatRange's bottom rows (4e7 .. 1.7e38), against the CPU on the same window.
  const struct {
    const char* file;
    const char* normal;
    bool all_settings;
    int x, y, w, h;  // the GLSL window; w = 0: the whole image
  } images[] = {{"AllHalfValues.exr", "R,G,B", true, 0, 0, 0, 0},
                {"BrightRingsNanInf.exr", "R,G,B", false, 272, 272, 256, 256},
                {"WideFloatRange.exr", "G,G,G", false, 0, 350, 500, 150}};
  for (const auto& im : images) {
    INKWELL_REQUIRE_SHARED(path, std::string("openexr-images/TestImages/") + im.file);
    SCOPED_TRACE(im.file);
    gbuffer::ReadParams rp;
    rp.overrides = {{gbuffer::kNormal, im.normal}, {gbuffer::kDepth, "G"}};
    rp.semantics = {gbuffer::kNormal, gbuffer::kDepth};
    auto gb = gbuffer::read_gbuffer(path, rp);
    ASSERT_TRUE(gb.ok()) << gb.status().message();
    ASSERT_EQ(non_finite(*gb), 0u);
    const gbuffer::GBuffer window = im.w ? crop(*gb, im.x, im.y, im.w, im.h) : *gb;
    std::vector<InkParams> settings;
    test::for_each_kernel_and_format({}, [&](const InkParams& p) {
      if (im.all_settings || (p.kernel == KernelKind::Sobel3 && p.format != GBufferFormat::Rgba16))
        settings.push_back(p);
    });
    for (const InkParams& p : settings) {
      SCOPED_TRACE(std::string(filters::to_string(p.kernel)) + " " + filters::to_string(p.format));
      const bool on_gl = p.kernel == KernelKind::Sobel3 &&
                         (p.format == GBufferFormat::Float32 || (im.all_settings && p.format == GBufferFormat::Rgba8));
      InkMasks cpu;
      const Status c = filters::detect_ink(*gb, cpu, p);
      std::printf("  [exr] %s %s %s: %s\n", im.file, filters::to_string(p.kernel), filters::to_string(p.format),
                  c.ok() ? "ok" : c.message().c_str());
      if (c.ok()) {
        EXPECT_EQ(mask_problems(cpu, gb->width, gb->height), "");
      } else {
        EXPECT_EQ(c.kind(), ErrorKind::Input);
        EXPECT_EQ(c.message().rfind("ink: ", 0), 0u) << c.message();
      }
#ifdef INKWELL_STABILITY_HAVE_GL
      if (!on_gl) continue;
      InkMasks cpu_w, glm;
      const Status cw = im.w ? filters::detect_ink(window, cpu_w, p) : c;
      if (!im.w) cpu_w = cpu;
      gl::Context* ctx = test::test_context();
      ASSERT_NE(ctx, nullptr);
      const Status g = gl::detect_ink(*ctx, window, glm, p);
      ASSERT_EQ(cw.ok(), g.ok()) << "cpu: " << cw.message() << " | gl: " << g.message();
      if (g.ok()) {
        EXPECT_EQ(mask_problems(glm, window.width, window.height), "");
        EXPECT_EQ(ink_parity(cpu_w, glm), "");
      } else {
        EXPECT_EQ(g.kind(), ErrorKind::Input);
      }
#else
      (void)on_gl;
#endif
    }
  }
}

}  // namespace inkwell::stability
