// The offscreen context and the GLSL filters' error paths: disabled GL, oversized requests,
// empty and non-finite planes, bad taps; orientation (gy = +d/dy going down the plane) on a
// hand-derived ramp.
#include <inkwell/filters/sobel.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/sobel_gl.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include <inkwell/test/gl_test_context.h>

using inkwell::ErrorKind;
using inkwell::PlaneF;
namespace gl = inkwell::gl;

namespace {

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// Sets an environment variable for one scope.
struct ScopedEnv {
  ScopedEnv(const char* name, const char* value) : m_name(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(m_name); }
  const char* m_name;
};

}  // namespace

TEST(GlContext, CreatesA45CoreContext) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  EXPECT_FALSE(ctx->renderer().empty());
  EXPECT_TRUE(contains(ctx->version(), "4.5")) << ctx->version();
  EXPECT_STREQ(ctx->backend(), "osmesa");
  EXPECT_GE(ctx->max_size().width, 4096);
  EXPECT_GE(ctx->max_size().height, 4096);
  EXPECT_TRUE(ctx->make_current().ok());
}

TEST(GlContext, DisabledByEnvironmentGivesInputErrorAndCpuPathStillWorks) {
  ScopedEnv off("INKWELL_GL_DISABLE", "1");
  auto c = gl::create_offscreen_context();
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().kind(), ErrorKind::Input);
  EXPECT_EQ(c.status().message(), "OpenGL: disabled by INKWELL_GL_DISABLE=1");
  PlaneF src(8, 8, 3, 0.5f), gx, gy;
  EXPECT_TRUE(inkwell::filters::sobel(src, gx, gy).ok());
  EXPECT_EQ(gx.width, 8);
}

TEST(GlContext, OversizedRequestIsRefusedNamingSizeAndLimit) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const int too_wide = ctx->max_size().width + 1;
  auto c = gl::create_offscreen_context({too_wide, 16});
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().kind(), ErrorKind::Input);
  const std::string& m = c.status().message();
  EXPECT_TRUE(contains(m, std::to_string(too_wide) + "x16")) << m;
  EXPECT_TRUE(contains(m, "GL_MAX_TEXTURE_SIZE")) << m;
  EXPECT_TRUE(contains(m, "OSMESA_MAX")) << m;
  auto z = gl::create_offscreen_context({0, 16});
  ASSERT_FALSE(z.ok());
  EXPECT_TRUE(contains(z.status().message(), "0x16")) << z.status().message();
}

TEST(GlContext, VersionBelow33IsAUsageError) {
  gl::ContextParams p;
  p.major = 3;
  p.minor = 2;
  auto c = gl::create_offscreen_context(p);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().kind(), ErrorKind::Usage);
  EXPECT_EQ(c.status().message(), "OpenGL: core profile 3.2 requested; inkwell needs 3.3 or later");
}

TEST(GlSobel, EmptyPlaneIsAnInputError) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  PlaneF empty, gx(2, 2, 1, 7.f), gy;
  const inkwell::Status s = gl::sobel_gl(*ctx, empty, gx, gy);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_TRUE(contains(s.message(), "sobel_gl: the input plane is empty (0x0x1)")) << s.message();
  EXPECT_EQ(gx.width, 2) << "outputs are unchanged on error";
  PlaneF zero_w(0, 5, 1);
  EXPECT_EQ(gl::separable_filter_gl(*ctx, zero_w, {1.f}, {1.f}, gy).kind(), ErrorKind::Input);
}

TEST(GlSobel, PlaneLargerThanTheGlLimitIsRefused) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  PlaneF wide(ctx->max_size().width + 1, 1, 1), gx, gy;
  const inkwell::Status s = gl::sobel_gl(*ctx, wide, gx, gy);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_TRUE(contains(s.message(), "exceeds the GL limit")) << s.message();
}

TEST(GlSobel, NonFiniteInputIsRefusedBeforeUpload) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  PlaneF src(5, 4, 2, 1.f), gx, gy;
  src.at(3, 2, 1) = std::numeric_limits<float>::quiet_NaN();
  const inkwell::Status s = gl::sobel_gl(*ctx, src, gx, gy);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_TRUE(contains(s.message(), "input value nan at pixel (3, 2) channel 1")) << s.message();
  src.at(3, 2, 1) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(gl::separable_filter_gl(*ctx, src, {1.f}, {1.f}, gx).kind(), ErrorKind::Input);
}

TEST(GlSobel, OverflowIsAnInputError) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  PlaneF src(4, 4, 1, 0.f), gx, gy;
  for (int y = 0; y < 4; ++y) src.at(3, y) = 3e38f;  // a step of 3e38: 4 * 3e38 overflows
  const inkwell::Status s = gl::sobel_gl(*ctx, src, gx, gy);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_TRUE(contains(s.message(), "overflowed float")) << s.message();
}

TEST(GlSobel, BadTapsAreUsageErrors) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  PlaneF src(4, 4, 1, 1.f), dst;
  EXPECT_EQ(gl::separable_filter_gl(*ctx, src, {1.f, 1.f}, {1.f}, dst).kind(), ErrorKind::Usage);
  const inkwell::Status s = gl::separable_filter_gl(*ctx, src, std::vector<float>(65, 1.f), {1.f}, dst);
  EXPECT_EQ(s.kind(), ErrorKind::Usage);
  EXPECT_TRUE(contains(s.message(), "65 taps exceed the GLSL path's limit of 63")) << s.message();
}

// v(x, y) = y (rows grow downward). Sobel3: gy = sum(smoothing) * (v(y+1) - v(y-1)) = 4 * 2 = 8
// inside, 4 on the first and last rows (replicated border: one-sided difference of 1); gx = 0.
TEST(GlSobel, GyIsPositiveGoingDownThePlane) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  PlaneF src(5, 6, 1), gx, gy;
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 5; ++x) src.at(x, y) = static_cast<float>(y);
  ASSERT_TRUE(gl::sobel_gl(*ctx, src, gx, gy).ok());
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(gx.at(x, y), 0.f) << x << "," << y;
      EXPECT_EQ(gy.at(x, y), (y == 0 || y == 5) ? 4.f : 8.f) << x << "," << y;
    }
  // Transposed: v = x gives gx = 8 inside, gy = 0.
  PlaneF t(6, 5, 1);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) t.at(x, y) = static_cast<float>(x);
  ASSERT_TRUE(gl::sobel_gl(*ctx, t, gx, gy).ok());
  EXPECT_EQ(gx.at(2, 2), 8.f);
  EXPECT_EQ(gx.at(0, 2), 4.f);
  EXPECT_EQ(gy.at(2, 2), 0.f);
}
