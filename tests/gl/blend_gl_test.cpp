// gl::over_textures and the textures the graph keeps on the GPU (upload_rgba, read_back,
// Texture::bytes): the CPU's over arithmetic, fg + bg (1 - fg.a) clamped to +-FLT_MAX, within
// an ulp (a driver may fuse the multiply-add), on values from 0 to near FLT_MAX; a texel with a
// non-finite channel is transparent black.
#include <inkwell/gl/blend_gl.h>
#include <inkwell/gl/pass_textures.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <random>

#include <inkwell/test/gl_test_context.h>

using inkwell::PlaneF;
namespace gl = inkwell::gl;

namespace {

PlaneF random_rgba(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  PlaneF p(w, h, 4);
  for (size_t i = 0; i < p.pixel_count(); ++i) {
    const float a = unit(rng);
    for (int c = 0; c < 3; ++c) p.data[i * 4 + c] = unit(rng) * a;
    p.data[i * 4 + 3] = a;
  }
  return p;
}

}  // namespace

TEST(GlOver, MatchesTheCpuArithmeticWithinAnUlp) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const int w = 37, h = 5;  // odd sizes: no row padding hides a stride error
  PlaneF fg = random_rgba(w, h, 1), bg = random_rgba(w, h, 2);
  fg.data[0] = FLT_MAX, fg.data[3] = 0, bg.data[0] = FLT_MAX;  // saturates at FLT_MAX, not Inf
  fg.data[4] = 1, fg.data[7] = 1, bg.data[4] = 0.25f;          // opaque fg hides bg
  fg.data[9] = std::nanf(""), bg.data[15] = INFINITY;         // a pass's fragment its read-back clears
  auto f = gl::upload_rgba(*ctx, fg, "test");
  auto b = gl::upload_rgba(*ctx, bg, "test");
  auto o = gl::Texture::make(*ctx, w, h, gl::kTextureRgba32F, "test");
  ASSERT_TRUE(f && b && o);
  EXPECT_EQ((*o)->bytes(), size_t(w) * h * 16);
  ASSERT_TRUE(gl::over_textures(*ctx, **f, **b, **o).ok());
  PlaneF got;
  ASSERT_TRUE(gl::read_back(*ctx, **o, got).ok());
  ASSERT_EQ(got.width, w);
  ASSERT_EQ(got.height, h);
  for (int c = 0; c < 4; ++c) fg.data[8 + c] = 0, bg.data[12 + c] = 0;  // ... read as transparent black
  for (size_t i = 0; i < fg.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c) {
      const size_t k = i * 4 + c;
      const float want = std::clamp(fg.data[k] + bg.data[k] * (1.0f - fg.data[i * 4 + 3]), -FLT_MAX, FLT_MAX);
      ASSERT_TRUE(std::isfinite(got.data[k])) << "pixel " << i;
      EXPECT_LE(std::fabs(got.data[k] - want), std::nextafter(std::fabs(want), FLT_MAX) - std::fabs(want))
          << "pixel " << i << " channel " << c;
    }
  EXPECT_EQ(got.data[0], FLT_MAX);
  EXPECT_EQ(got.data[4], 1.f);
}

TEST(GlOver, SizesThatDifferAreAnInputError) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  auto a = gl::upload_rgba(*ctx, PlaneF(4, 4, 4, 0.f), "test");
  auto b = gl::upload_rgba(*ctx, PlaneF(4, 3, 4, 0.f), "test");
  ASSERT_TRUE(a && b);
  const inkwell::Status s = gl::over_textures(*ctx, **a, **b, **a);
  EXPECT_EQ(s.kind(), inkwell::ErrorKind::Input);
  EXPECT_NE(s.message().find("image sizes differ (4x4 vs 4x3"), std::string::npos) << s.message();
}
