// Helpers of the stability suite: finite checks, G-buffers as the reader leaves them
// (finalize_gbuffer), the shared GL context, and the one CPU-vs-GLSL ink comparison every
// ink case goes through, with its stated tolerance.
#pragma once

#include <gtest/gtest.h>
#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

#include <inkwell/test/ink_hard_cases.h>

#ifdef INKWELL_STABILITY_HAVE_GL
#include <inkwell/gl/ink_gl.h>

#include <inkwell/test/gl_test_context.h>
#endif

namespace inkwell::stability {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
/// Unit roundoff of float (2^-24).
constexpr double kU = 5.9604644775390625e-8;

/// The software GL driver this run uses, as the summary line names it.
inline std::string driver_name() {
#ifdef INKWELL_STABILITY_HAVE_GL
  const char* d = std::getenv("GALLIUM_DRIVER");
  return d && *d ? d : "llvmpipe";
#else
  return "none (built without GL)";
#endif
}

inline size_t non_finite(const PlaneF& p) {
  size_t n = 0;
  for (float v : p.data) n += std::isfinite(v) ? 0 : 1;
  return n;
}

inline size_t non_finite(const gbuffer::GBuffer& gb) {
  size_t n = 0;
  for (const auto& [name, plane] : gb.planes) n += non_finite(plane);
  return n;
}

/// Pixels > 0.5 (line and mask planes hold 0 or 1).
inline size_t count_on(const PlaneF& p) {
  size_t n = 0;
  for (float v : p.data) n += v > 0.5f ? 1 : 0;
  return n;
}

/// A plane of one 3-vector.
inline PlaneF constant_normals(int w, int h, float nx, float ny, float nz) {
  PlaneF n(w, h, 3);
  for (size_t i = 0; i < n.pixel_count(); ++i) n.data[i * 3] = nx, n.data[i * 3 + 1] = ny, n.data[i * 3 + 2] = nz;
  return n;
}

/// As the reader leaves a G-buffer: sizes checked, valid from depth, NaN / Inf replaced.
using test::finalized;

/// "" when every non-empty mask of m is w x h x 1, finite and in [0, 1] (and coverage exists).
inline std::string mask_problems(const filters::InkMasks& m, int w, int h) {
  auto check = [&](const PlaneF& p, const std::string& what) -> std::string {
    if (p.width != w || p.height != h || p.channels != 1) return what + ": wrong size";
    for (float v : p.data)
      if (!(v >= 0.f && v <= 1.f)) return what + ": value " + std::to_string(v) + " outside [0, 1] or NaN";
    return "";
  };
  std::string s = check(m.coverage, "coverage");
  for (int t = 0; t < filters::kEdgeTypeCount && s.empty(); ++t) {
    const std::string name = filters::to_string(static_cast<filters::EdgeType>(t));
    if (!m.lines[t].empty()) s = check(m.lines[t], name + " lines");
    if (s.empty() && !m.styled[t].empty()) s = check(m.styled[t], name + " styled");
  }
  return s;
}

inline const PlaneF& lines_of(const filters::InkMasks& m, filters::EdgeType t) { return m.lines[static_cast<int>(t)]; }

/// CPU-vs-GLSL tolerance of the ink detector on contexts with GL_ARB_gpu_shader_fp64 (llvmpipe,
/// softpipe; tests/gl_ink/README.md, tolerance 1): identical centre lines, styled masks and
/// coverage within 1e-6 (GLSL sums the taps in another order: float rounding of the sums).
constexpr double kInkCoverageTol = 1e-6;

/// "" when gl equals cpu within kInkCoverageTol (lines exactly), else the first difference.
inline std::string ink_parity(const filters::InkMasks& cpu, const filters::InkMasks& gl) {
  if (cpu.notes != gl.notes) return "notes differ";
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) {
    const std::string name = filters::to_string(static_cast<filters::EdgeType>(t));
    if (cpu.lines[t].empty() != gl.lines[t].empty()) return name + ": one backend left the type empty";
    if (cpu.lines[t].data != gl.lines[t].data) return name + ": centre lines differ";
    if (cpu.styled[t].data.size() != gl.styled[t].data.size()) return name + ": styled sizes differ";
    for (size_t i = 0; i < cpu.styled[t].data.size(); ++i)
      if (std::abs(double(cpu.styled[t].data[i]) - gl.styled[t].data[i]) > kInkCoverageTol)
        return name + ": styled differs at " + std::to_string(i);
  }
  if (cpu.coverage.data.size() != gl.coverage.data.size()) return "coverage sizes differ";
  for (size_t i = 0; i < cpu.coverage.data.size(); ++i)
    if (std::abs(double(cpu.coverage.data[i]) - gl.coverage.data[i]) > kInkCoverageTol)
      return "coverage differs at " + std::to_string(i);
  return "";
}

using InkCheck = std::function<void(const filters::InkMasks&, const std::string& backend)>;

/// filters::detect_ink on gb (must succeed, clean masks, `check` holds), then, in GL builds, gl::detect_ink
/// on the same: must succeed, clean masks, `check` holds for it too, and equals the CPU within
/// the tolerance above.
inline void ink_everywhere(const gbuffer::GBuffer& gb, const filters::InkParams& p, const std::string& what,
                           const InkCheck& check = {}) {
  SCOPED_TRACE(what);
  filters::InkMasks cpu;
  const Status c = filters::detect_ink(gb, cpu, p);
  ASSERT_TRUE(c.ok()) << c.message();
  ASSERT_EQ(mask_problems(cpu, gb.width, gb.height), "") << "cpu";
  if (check) check(cpu, "cpu");
#ifdef INKWELL_STABILITY_HAVE_GL
  gl::Context* ctx = test::test_context();
  ASSERT_NE(ctx, nullptr);
  filters::InkMasks glm;
  const Status g = gl::detect_ink(*ctx, gb, glm, p);
  ASSERT_TRUE(g.ok()) << g.message();
  ASSERT_EQ(mask_problems(glm, gb.width, gb.height), "") << "gl";
  if (check) check(glm, "gl");
  EXPECT_EQ(ink_parity(cpu, glm), "") << "GLSL vs CPU";
#endif
}

/// A 1-channel plane with 1 at the listed pixels (the expected centre lines).
inline PlaneF marks(int w, int h, const std::function<bool(int, int)>& on) {
  PlaneF p(w, h, 1, 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p.at(x, y) = on(x, y) ? 1.f : 0.f;
  return p;
}

/// The pixels where a and b differ, as "(x,y) a/b" (first few), for messages.
inline std::string plane_diff(const PlaneF& got, const PlaneF& want) {
  if (got.width != want.width || got.height != want.height) return "sizes differ";
  std::string s;
  int shown = 0;
  for (int y = 0; y < got.height; ++y)
    for (int x = 0; x < got.width; ++x)
      if (got.at(x, y) != want.at(x, y) && shown++ < 6)
        s += "(" + std::to_string(x) + "," + std::to_string(y) + ") got " + std::to_string(got.at(x, y)) + " want " +
             std::to_string(want.at(x, y)) + "; ";
  return s;
}

}  // namespace inkwell::stability
