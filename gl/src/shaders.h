// GLSL sources embedded at build time (gl/shaders/*, see gl/CMakeLists.txt).
#pragma once

namespace inkwell::gl::detail {

extern const char* const kFullscreenVert;  ///< fullscreen.vert
extern const char* const kSeparableFrag;   ///< separable.frag

/// Upper bound on taps per 1D pass (u_taps' size in separable.frag).
constexpr int kMaxTaps = 63;

}  // namespace inkwell::gl::detail
