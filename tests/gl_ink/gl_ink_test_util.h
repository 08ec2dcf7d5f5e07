// Comparing gl::detect_ink with filters::detect_ink, and the tolerances of README.md.
//
// What is compared, per edge type: the centre lines (pixels that differ), the styled masks and
// the coverage (max |gl - cpu|), the latter also restricted to pixels with no differing line
// pixel within the stroke radius ("where the lines agree"), plus notes and emptiness.
// Tolerance (README.md):
//  - exact turns (GL_ARB_gpu_shader_fp64: llvmpipe, softpipe, desktop GPUs): identical centre
//    lines; styled and coverage within 1e-6 (measured: identical);
//  - float turns (INKWELL_GL_INK_FLOAT_TURNS=1, a context without doubles): silhouette and
//    border identical; crease differs on at most 5 % of its pixels (+2); material and object
//    only where a crease differs (priority); coverage within 1e-6 where the lines agree;
//  - depth-scaled widths: the lines as above; coverage within kScaledNear of the CPU's on all but
//    kScaledFarShare of the inked pixels (the CPU uses a 5x5 chamfer and its labels' scan order
//    between equally near line pixels, the GL path exact Euclidean distances).
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gl/context.h>
#include <inkwell/test/gl_test_context.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace inkwell::test {

/// README.md, depth-scaled widths (5x5 chamfer vs exact Euclidean, ties between equally near
/// line pixels of different widths): |coverage - cpu| <= kScaledNear on all but
/// kScaledFarShare of the inked pixels (measured worst: far, 3.5 %).
constexpr double kScaledNear = 0.05;
constexpr double kScaledFarShare = 0.05;

/// The shared context of a test executable: 3.3 core, all the ink shaders need (a context
/// without GL_ARB_gpu_shader_fp64 stops at 3.3 in Mesa, softpipe too). nullptr + a failure
/// when none can be made: the GL module was built, so no silent skip.
inline gl::Context* ink_test_context() {
  static const std::unique_ptr<gl::Context> ctx = [] {
    gl::ContextParams p;
    p.major = 3;
    p.minor = 3;
    return open_test_context(p);
  }();
  if (!ctx) ADD_FAILURE() << "no OpenGL context";
  return ctx.get();
}

inline bool float_turns() {
  const char* v = std::getenv("INKWELL_GL_INK_FLOAT_TURNS");
  return v && std::string(v) == "1";
}

struct InkParity {
  size_t line_px[filters::kEdgeTypeCount] = {};    // CPU line pixels per type
  size_t line_diff[filters::kEdgeTypeCount] = {};  // pixels where the lines differ
  double styled_max[filters::kEdgeTypeCount] = {};
  double coverage_max = 0;        // over all pixels
  double coverage_max_agree = 0;  // over pixels with no differing line pixel within `radius`
  size_t coverage_px = 0;         // pixels with |d| > 1e-6
  size_t coverage_far = 0;        // pixels with |d| > kScaledNear
  size_t inked = 0;               // pixels with ink on either side
  std::string problem;            // emptiness, size or notes mismatch ("" = none)
  size_t total_diff() const {
    size_t n = 0;
    for (size_t d : line_diff) n += d;
    return n;
  }
};

/// cpu vs gl masks of a w x h G-buffer; `radius` = the stroke search radius (ceil(w/2 + 1/2)).
inline InkParity compare_ink(const filters::InkMasks& cpu, const filters::InkMasks& gl, int w, int h, int radius) {
  InkParity r;
  if (cpu.notes != gl.notes) r.problem = "notes differ";
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<unsigned char> near_diff(n, 0);
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) {
    const PlaneF& a = cpu.lines[t];
    const PlaneF& b = gl.lines[t];
    if (a.empty() != b.empty() || cpu.styled[t].empty() != gl.styled[t].empty()) {
      r.problem = std::string(filters::to_string(static_cast<filters::EdgeType>(t))) + ": emptiness differs";
      continue;
    }
    if (a.empty()) continue;
    if (a.data.size() != n || b.data.size() != n || gl.styled[t].data.size() != n) {
      r.problem = "sizes differ";
      return r;
    }
    for (size_t i = 0; i < n; ++i) {
      r.line_px[t] += a.data[i] > 0;
      if (a.data[i] != b.data[i]) {
        ++r.line_diff[t];
        const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
        for (int j = std::max(0, y - radius); j <= std::min(h - 1, y + radius); ++j)
          for (int k = std::max(0, x - radius); k <= std::min(w - 1, x + radius); ++k)
            near_diff[static_cast<size_t>(j) * w + k] = 1;
      }
      r.styled_max[t] = std::max(r.styled_max[t], std::fabs(double(cpu.styled[t].data[i]) - gl.styled[t].data[i]));
    }
  }
  if (cpu.coverage.data.size() != n || gl.coverage.data.size() != n) {
    r.problem = "coverage sizes differ";
    return r;
  }
  for (size_t i = 0; i < n; ++i) {
    const float g = gl.coverage.data[i];
    if (!(g >= 0.f && g <= 1.f)) r.problem = "GL coverage outside [0, 1] or NaN";
    const double d = std::fabs(double(cpu.coverage.data[i]) - g);
    r.coverage_max = std::max(r.coverage_max, d);
    r.coverage_px += d > 1e-6;
    r.coverage_far += d > kScaledNear;
    r.inked += g > 0 || cpu.coverage.data[i] > 0;
    if (!near_diff[i]) r.coverage_max_agree = std::max(r.coverage_max_agree, d);
  }
  return r;
}

/// The GL path's stroke rule for depth-scaled widths, written again here in plain C++ (float, as
/// the shader): exact Euclidean distance to the nearest line pixel of `lines`, whose width is
/// width * ref / z clamped to [0.5, 64] (width where z <= 0); of equally near pixels the upper
/// one within a column, the widest across columns. O(pixels * radius), brute force per column.
inline PlaneF scaled_stroke(const PlaneF& lines, const PlaneF& depth, float width, float ref, int radius) {
  const int w = lines.width, h = lines.height;
  constexpr int kNone = 1 << 16;
  std::vector<int> dy(static_cast<size_t>(w) * h, kNone);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int j = -radius; j <= radius; ++j) {
        const int yy = y + j;
        if (yy < 0 || yy >= h || lines.at(x, yy) <= 0) continue;
        int& best = dy[static_cast<size_t>(y) * w + x];
        if (std::abs(j) < std::abs(best)) best = j;
      }
  auto width_at = [&](int x, int y) {
    const float z = depth.at(x, y);
    return std::clamp(z > 0 ? width * ref / z : width, 0.5f, 64.f);
  };
  PlaneF out(w, h, 1, 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float best = 1e30f, wl = width;
      for (int i = -radius; i <= radius; ++i) {
        const int xx = x + i;
        if (xx < 0 || xx >= w) continue;
        const int d = dy[static_cast<size_t>(y) * w + xx];
        if (d == kNone) continue;
        const float d2 = static_cast<float>(i * i) + static_cast<float>(d) * static_cast<float>(d);
        if (d2 < best) best = d2, wl = width_at(xx, y + d);
        else if (d2 == best) wl = std::max(wl, width_at(xx, y + d));
      }
      if (best < 1e30f) out.at(x, y) = std::clamp(wl * 0.5f + 0.5f - std::sqrt(best), 0.f, 1.f);
    }
  return out;
}

/// One line of figures: "<what> lines d/n per type, styled max, coverage max (where agree)".
inline void print_parity(const std::string& what, const InkParity& r) {
  std::printf("  %-44s", what.c_str());
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) std::printf(" %zu/%zu", r.line_diff[t], r.line_px[t]);
  std::printf("  cov max %.3g (agree %.3g, %zu px; > %.2g: %zu of %zu inked)\n", r.coverage_max,
              r.coverage_max_agree, r.coverage_px, kScaledNear, r.coverage_far, r.inked);
}

/// The README's tolerance for these results; `scaled` = depth-scaled widths.
inline void expect_parity(const InkParity& r, const std::string& what, bool scaled = false) {
  using filters::EdgeType;
  SCOPED_TRACE(what);
  EXPECT_EQ(r.problem, "");
  auto diff = [&](EdgeType t) { return r.line_diff[static_cast<int>(t)]; };
  if (!float_turns()) {
    EXPECT_EQ(r.total_diff(), 0u) << "centre lines differ";
  } else {
    EXPECT_EQ(diff(EdgeType::Silhouette), 0u);
    EXPECT_EQ(diff(EdgeType::Border), 0u);
    const size_t crease = diff(EdgeType::Crease);
    EXPECT_LE(crease, r.line_px[static_cast<int>(EdgeType::Crease)] / 20 + 2);
    EXPECT_LE(diff(EdgeType::Material) + diff(EdgeType::Object), crease);
  }
  if (scaled) {
    EXPECT_LE(r.coverage_far, static_cast<size_t>(kScaledFarShare * r.inked)) << "coverage differs on too many pixels";
    return;
  }
  EXPECT_LE(r.coverage_max_agree, 1e-6);
  if (!float_turns()) {
    EXPECT_LE(r.coverage_max, 1e-6);
    for (double s : r.styled_max) EXPECT_LE(s, 1e-6);
  }
}

}  // namespace inkwell::test
