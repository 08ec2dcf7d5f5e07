// resolve_light and the camera rotations (scene_light.h).
#include "scene_light.h"

#include <cmath>

namespace inkwell::gl::detail {

namespace {

Dir3 unit(const Dir3& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}

}  // namespace

Dir3 view_to_world(const scene::Mat4& view, const Dir3& v) {
  Dir3 r{};
  for (int i = 0; i < 3; ++i) r[i] = view[0][i] * v[0] + view[1][i] * v[1] + view[2][i] * v[2];
  return r;
}

Dir3 world_to_view(const scene::Mat4& view, const Dir3& v) {
  Dir3 r{};
  for (int i = 0; i < 3; ++i) r[i] = view[i][0] * v[0] + view[i][1] * v[1] + view[i][2] * v[2];
  return r;
}

Dir3 resolve_light(const scene::Scene& s, const gbuffer::Camera& cam, const std::optional<Dir3>& given,
                   std::string& note) {
  if (given) {
    note = "light from the pass's params";
    return unit(*given);
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const scene::Light& l = s.lights[i];
    const double len2 = l.direction[0] * l.direction[0] + l.direction[1] * l.direction[1] + l.direction[2] * l.direction[2];
    if (l.type == scene::Light::Type::Sun && len2 > 0 && std::isfinite(len2)) {
      note = "light = minus the direction of the scene's sun light " + std::to_string(i);
      return unit({-l.direction[0], -l.direction[1], -l.direction[2]});
    }
  }
  note = "the scene has no sun light: lit from the upper left behind the camera, view (-1, 1, 1)/sqrt(3)";
  return unit(view_to_world(cam.view, {-1, 1, 1}));
}

}  // namespace inkwell::gl::detail
