// One offscreen context per test executable (driver start-up costs milliseconds each time).
#pragma once

#include <inkwell/gl/context.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace inkwell::test {

/// The context parameters for this run: 4.5, except under GALLIUM_DRIVER=softpipe, which offers
/// 3.3 core in Mesa 22.3 (the GLSL filters are GLSL 330 for that reason).
inline gl::ContextParams test_context_params() {
  gl::ContextParams p;
  const char* d = std::getenv("GALLIUM_DRIVER");
  if (d && std::string(d) == "softpipe") p.major = 3, p.minor = 3;
  return p;
}

/// Every how many cases a combinatorial sweep runs: INKWELL_GL_SWEEP_STRIDE (default 1, every
/// case). The softpipe reruns and the asan test preset set 3: the sweep then takes every third
/// case of the full run (same seeds, so the same cases), which still covers every shape, channel
/// count and kernel (3 is prime to each loop's length). On softpipe the time is the rasteriser's;
/// under the sanitizers each case runs the same host code, 30 s for all of them against 11.
inline unsigned gl_sweep_stride() {
  const char* s = std::getenv("INKWELL_GL_SWEEP_STRIDE");
  const long v = s ? std::strtol(s, nullptr, 10) : 1;
  return v >= 1 ? static_cast<unsigned>(v) : 1u;
}

/// A new offscreen context, its renderer and version printed; nullptr (the reason on stderr)
/// when none can be made.
inline std::unique_ptr<gl::Context> open_test_context(const gl::ContextParams& p) {
  auto c = gl::create_offscreen_context(p);
  if (!c) {
    std::fprintf(stderr, "%s\n", c.status().message().c_str());
    return nullptr;
  }
  std::printf("[gl] %s | %s\n", (*c)->renderer().c_str(), (*c)->version().c_str());
  return std::move(*c);
}

/// The shared context, or nullptr with a gtest failure (the GL module was built, so a
/// context must be available: no silent skip).
inline gl::Context* test_context() {
  static const std::unique_ptr<gl::Context> ctx = open_test_context(test_context_params());
  if (!ctx) ADD_FAILURE() << "no OpenGL context";
  return ctx.get();
}

}  // namespace inkwell::test
