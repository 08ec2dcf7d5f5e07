// The checks and messages every scene pass (G-buffer, toon, silhouettes, fur) shares, private
// to inkwell_gl, so that they reject the same inputs with the same words.
#pragma once

#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

#include <cstddef>
#include <string>

namespace inkwell::gl::detail {

/// Input error when the camera's image is larger than the context can render (OSMesa accepts
/// widths above its documented maximum and then fails later, so this is checked first).
inline Status check_target_size(Context& ctx, const gbuffer::Camera& camera, const char* who) {
  const SizeLimit lim = ctx.max_size();
  if (camera.width <= lim.width && camera.height <= lim.height) return {};
  return Status::input_error(std::string(who) + ": a " + std::to_string(camera.width) + "x" +
                             std::to_string(camera.height) + " image exceeds the GL limit " +
                             std::to_string(lim.width) + "x" + std::to_string(lim.height) + " of " + ctx.renderer());
}

/// The Input error of a std::bad_alloc inside a pass ("render_fur: out of memory for a 960x540
/// fur image of 3674 triangles").
inline Status out_of_memory(const char* who, const gbuffer::Camera& camera, const char* what, size_t triangles) {
  return Status::input_error(std::string(who) + ": out of memory for a " + std::to_string(camera.width) + "x" +
                             std::to_string(camera.height) + " " + what + " of " + std::to_string(triangles) +
                             " triangles");
}

}  // namespace inkwell::gl::detail
