// The G-buffer pass in every target format, for the GL tests of its hard cases (tests/render,
// tests/stability). Needs inkwell::gl: only GL test targets include it.
#pragma once

#include <inkwell/filters/packed_format.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace inkwell::test {

inline constexpr filters::GBufferFormat kGBufferFormats[] = {
    filters::GBufferFormat::Float32, filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8};

/// s through cam in every format on the test context: each render must succeed with no NaN or
/// Inf in any plane. Returns the float32 G-buffer (empty without a context, which test_context
/// reports as a failure). `what` labels the failures.
inline gbuffer::GBuffer render_every_format(const scene::Scene& s, const gbuffer::Camera& cam,
                                            const std::string& what = "") {
  gbuffer::GBuffer first;
  gl::Context* ctx = test_context();
  if (!ctx) return first;
  for (auto f : kGBufferFormats) {
    SCOPED_TRACE(what + " " + filters::to_string(f));
    gl::GBufferPassParams p;
    p.format = f;
    gbuffer::GBuffer gb;
    const Status st = gl::render_gbuffer(*ctx, s, cam, p, gb);
    EXPECT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(non_finite_values(gb), 0u);
    if (f == filters::GBufferFormat::Float32) first = std::move(gb);
  }
  return first;
}

}  // namespace inkwell::test
