// GLSL vs OpenCV sobel on the real scenes' normal (3 channels) and depth (1 channel, with
// Blender's 1e10 background) planes, read with OpenImageIO (not inkwell's reader), every
// KernelKind, normalize off and on. Tolerance: gl_parity_util.h (S per value in double, so
// the bound grows next to the background where the terms are 1e10, and stays at a few ulps
// of the terms elsewhere). Skipped without ../shared/data (fails under CI=true).
#include <inkwell/filters/sobel.h>
#include <inkwell/gl/sobel_gl.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <inkwell/test/exr_test_read.h>
#include "gl_parity_util.h"
#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/shared_data.h>

using inkwell::PlaneF;
namespace filters = inkwell::filters;

class GlSceneParity : public ::testing::TestWithParam<std::string> {};

TEST_P(GlSceneParity, SobelMatchesOpenCvOnNormalAndDepth) {
  const std::string path = inkwell::test::shared_path("scenes/" + GetParam() + "/gbuffer.exr");
  if (path.empty()) {
    if (inkwell::test::running_under_ci()) FAIL() << "shared data missing under CI";
    GTEST_SKIP() << "no ../shared/data/scenes/" << GetParam();
  }
  inkwell::gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  std::string error;
  const PlaneF depth = inkwell::test::read_exr_channels(path, {"ViewLayer.Depth.Z"}, error);
  const PlaneF normal =
      inkwell::test::read_exr_channels(path, {"ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"}, error);
  ASSERT_FALSE(depth.empty() || normal.empty()) << error;
  std::printf("[%s] %s %dx%d\n", ctx->renderer().c_str(), GetParam().c_str(), depth.width, depth.height);
  for (const auto& [name, plane] : {std::pair<const char*, const PlaneF*>{"normal", &normal}, {"depth", &depth}})
    for (const filters::KernelKind kind : {filters::KernelKind::Sobel3, filters::KernelKind::Sobel5,
                                           filters::KernelKind::Scharr3, filters::KernelKind::Prewitt3})
      for (const bool normalize : {false, true}) {
        const filters::SobelParams p{kind, filters::Border::Replicate, normalize};
        PlaneF cx, cy, gx, gy;
        ASSERT_TRUE(filters::sobel(*plane, cx, cy, p).ok());
        const inkwell::Status st = inkwell::gl::sobel_gl(*ctx, *plane, gx, gy, p);
        ASSERT_TRUE(st.ok()) << st.message();
        const filters::SeparableKernel k = filters::kernel_weights(kind);
        const double div = normalize ? k.step_response : 1.0;
        const size_t n = k.derivative.size();
        const auto sx = inkwell::test::abs_term_sum(*plane, k.derivative, k.smoothing);
        const auto sy = inkwell::test::abs_term_sum(*plane, k.smoothing, k.derivative);
        for (const auto& [axis, g, c, s] : {std::tuple{"gx", &gx, &cx, &sx}, std::tuple{"gy", &gy, &cy, &sy}}) {
          const auto r = inkwell::test::compare(*g, *c, *s, n, div, normalize);
          std::printf("  %-18s %-6s %-8s%-3s %s max|d| %.3g  max|d|/bound %.3f\n", GetParam().c_str(), name,
                      filters::to_string(kind), normalize ? "/n" : "", axis, r.max_abs, r.max_ratio);
          EXPECT_EQ(r.violations, 0u) << name << " " << axis << ": " << r.first_violation;
          if (plane == &depth) {  // the figure that matters: no 1e10 background among the terms
            const auto f = inkwell::test::compare(*g, *c, *s, n, div, normalize, 1e9);
            std::printf("  %-18s %-6s %-8s%-3s %s max|d| %.3g  max|d|/bound %.3f (no background)\n",
                        GetParam().c_str(), "depth*", filters::to_string(kind), normalize ? "/n" : "", axis,
                        f.max_abs, f.max_ratio);
          }
        }
      }
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlSceneParity, ::testing::ValuesIn(inkwell::test::public_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
