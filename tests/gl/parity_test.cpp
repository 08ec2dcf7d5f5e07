// GLSL (sobel_gl, separable_filter_gl) vs OpenCV (filters::sobel, separable_filter) on random
// planes: 1..4 channels (and 6: two passes), sizes 1x1, 1xN, Nx1, 17x9, 256x192, every
// KernelKind, normalize off and on. Tolerance: gl_parity_util.h, |d| <= (4n [+6]) u S / s with
// S = sum |w v| per value in double; each case prints max |d| and max |d| / bound.
// Two value sets: uniform in [-1, 1], and 1000 + uniform in [-1, 1] (heavy cancellation:
// there the result is ~1 while S ~ 1e3..1e4, which is where the bound is tight).
#include <inkwell/filters/sobel.h>
#include <inkwell/gl/sobel_gl.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "gl_parity_util.h"
#include <inkwell/test/gl_test_context.h>

using inkwell::PlaneF;
namespace filters = inkwell::filters;
namespace gl = inkwell::gl;

namespace {

PlaneF random_plane(int w, int h, int c, float offset, unsigned seed) {
  PlaneF p(w, h, c);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (float& v : p.data) v = offset + u(rng);
  return p;
}

struct Shape {
  int w, h;
};
const Shape kShapes[] = {{1, 1}, {1, 23}, {23, 1}, {17, 9}, {256, 192}};
const filters::KernelKind kKinds[] = {filters::KernelKind::Sobel3, filters::KernelKind::Sobel5,
                                      filters::KernelKind::Scharr3, filters::KernelKind::Prewitt3};

void expect_within(const inkwell::test::ParityStats& st, const std::string& label) {
  std::printf("  %-44s max|d| %.3g  max|d|/bound %.3f\n", label.c_str(), st.max_abs, st.max_ratio);
  EXPECT_EQ(st.violations, 0u) << label << ": " << st.violations << " values over the bound; first: "
                               << st.first_violation;
}

}  // namespace

// The softpipe run must really run on softpipe.
TEST(GlParity, RendererMatchesGalliumDriver) {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  if (!driver || !*driver) GTEST_SKIP() << "GALLIUM_DRIVER unset (renderer " << ctx->renderer() << ")";
  EXPECT_NE(ctx->renderer().find(driver), std::string::npos) << ctx->renderer() << " vs GALLIUM_DRIVER=" << driver;
}

TEST(GlParity, SobelMatchesOpenCvOnRandomPlanes) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  std::printf("[renderer] %s\n", ctx->renderer().c_str());
  const unsigned stride = inkwell::test::gl_sweep_stride();
  if (stride > 1) std::printf("[sweep] every %u. case (INKWELL_GL_SWEEP_STRIDE)\n", stride);
  unsigned seed = 1;
  for (const float offset : {0.f, 1000.f})
    for (const Shape s : kShapes)
      for (const int ch : {1, 2, 3, 4, 6})
        for (const filters::KernelKind kind : kKinds)
          for (const bool normalize : {false, true}) {
            if (seed++ % stride != 0) continue;
            const PlaneF src = random_plane(s.w, s.h, ch, offset, seed - 1);
            const filters::SobelParams p{kind, filters::Border::Replicate, normalize};
            PlaneF cx, cy, gx, gy;
            ASSERT_TRUE(filters::sobel(src, cx, cy, p).ok());
            const inkwell::Status st = gl::sobel_gl(*ctx, src, gx, gy, p);
            ASSERT_TRUE(st.ok()) << st.message();
            const filters::SeparableKernel k = filters::kernel_weights(kind);
            const double div = normalize ? k.step_response : 1.0;
            char label[128];
            std::snprintf(label, sizeof label, "%s%s %dx%dx%d +%g", filters::to_string(kind), normalize ? "/n" : "",
                          s.w, s.h, ch, offset);
            const auto sx = inkwell::test::abs_term_sum(src, k.derivative, k.smoothing);
            const auto sy = inkwell::test::abs_term_sum(src, k.smoothing, k.derivative);
            const size_t n = k.derivative.size();
            expect_within(inkwell::test::compare(gx, cx, sx, n, div, normalize), std::string(label) + " gx");
            expect_within(inkwell::test::compare(gy, cy, sy, n, div, normalize), std::string(label) + " gy");
          }
}

TEST(GlParity, SeparableFilterMatchesOpenCvWithArbitraryTaps) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  const std::vector<std::pair<size_t, size_t>> lengths = {{1, 1}, {1, 7}, {9, 3}, {25, 25}, {63, 5}};
  const unsigned stride = inkwell::test::gl_sweep_stride();
  unsigned seed = 500;
  for (const auto& [nx, ny] : lengths)
    for (const Shape s : kShapes)
      for (const int ch : {1, 3, 4, 5}) {
        std::vector<float> ax(nx), ay(ny);
        for (float& w : ax) w = u(rng);  // drawn for every case: the taps do not depend on the stride
        for (float& w : ay) w = u(rng);
        if (seed++ % stride != 0) continue;
        const PlaneF src = random_plane(s.w, s.h, ch, 0.f, seed - 1);
        PlaneF cpu, out;
        ASSERT_TRUE(filters::separable_filter(src, ax, ay, cpu).ok());
        const inkwell::Status st = gl::separable_filter_gl(*ctx, src, ax, ay, out);
        ASSERT_TRUE(st.ok()) << st.message();
        char label[128];
        std::snprintf(label, sizeof label, "taps %zux%zu %dx%dx%d", nx, ny, s.w, s.h, ch);
        expect_within(inkwell::test::compare(out, cpu, inkwell::test::abs_term_sum(src, ax, ay), std::max(nx, ny), 1.0,
                                             false),
                      label);
      }
}
