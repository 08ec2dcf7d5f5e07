// The one directional light of the shaded forward passes (toon, fur), private to inkwell_gl:
// the caller's, else the scene's first Sun, else a fixed key light from the camera's upper left.
#pragma once

#include <inkwell/scene/scene.h>

#include <array>
#include <optional>
#include <string>

namespace inkwell::gl::detail {

using Dir3 = std::array<double, 3>;

/// Unit direction TOWARD the light, world space; `note` says where it came from. `given` must
/// be finite and non-zero (the passes' validate() checks it).
Dir3 resolve_light(const scene::Scene& s, const gbuffer::Camera& cam, const std::optional<Dir3>& given,
                   std::string& note);

/// R v and R^T v for the camera's rotation R (view is rigid, checked by scene::validate).
Dir3 world_to_view(const scene::Mat4& view, const Dir3& v);
Dir3 view_to_world(const scene::Mat4& view, const Dir3& v);

}  // namespace inkwell::gl::detail
