// GLSL sources embedded at build time (every gl/shaders/* file, see gl/CMakeLists.txt).
#pragma once

namespace inkwell::gl::detail {

/// The text of gl/shaders/<name> ("separable.frag"), or nullptr if no such file was embedded.
const char* shader_source(const char* name);

/// Upper bound on taps per 1D pass (u_taps' size in separable.frag).
constexpr int kMaxTaps = 63;

}  // namespace inkwell::gl::detail
