// The CPU side of toon/shaders/toon_shading.glsl: the shared text is compiled here as C++
// with GLM types, inside a private namespace, and wrapped with parameter structs.
#include <inkwell/toon/shading.h>

#include <glm/glm.hpp>

#include <cmath>

namespace inkwell::toon {

namespace glsl {
using glm::clamp;
using glm::min;
using glm::mix;
using glm::pow;
using glm::vec3;
using glm::vec4;
#include "toon_shading.glsl"
}  // namespace glsl

namespace {

glsl::vec3 vec(const Rgb& c) { return {c[0], c[1], c[2]}; }
Rgb rgb(const glsl::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

int cel_band(float n_dot_l, const CelParams& p) { return glsl::cel_band(n_dot_l, p.tones, p.dark_below, p.highlight_at); }

Rgb cel_shade(float n_dot_l, const Rgb& kd, const CelParams& p) {
  const int band = cel_band(n_dot_l, p);
  if (band == 2) return p.highlight;
  const glsl::vec3 k = vec(kd);
  return rgb(glsl::cel_color(band, vec(p.dark) * k, vec(p.light) * k, vec(p.highlight)));
}

float gooch_t(float n_dot_l) { return glsl::gooch_t(n_dot_l); }

std::vector<float> gooch_ramp_texels(const GoochParams& p) {
  const int n = p.ramp_size < 2 ? 2 : p.ramp_size;
  std::vector<float> texels(static_cast<size_t>(n) * 4);
  for (int i = 0; i < n; ++i) {
    const glsl::vec4 r = glsl::gooch_ramp(static_cast<float>(i) / static_cast<float>(n - 1), p.b, p.y, p.alpha, p.beta);
    for (int c = 0; c < 4; ++c) texels[static_cast<size_t>(i) * 4 + c] = r[c];
  }
  return texels;
}

Rgb gooch_shade(float n_dot_l, float n_dot_h, const Rgb& kd, const GoochParams& p) {
  const glsl::vec4 ramp = glsl::gooch_ramp(glsl::gooch_t(n_dot_l), p.b, p.y, p.alpha, p.beta);
  glsl::vec3 c = glsl::gooch_color(ramp, vec(kd));
  if (p.highlight) c += glsl::vec3(glsl::toon_highlight(n_dot_h, p.shininess));
  return rgb(c);
}

}  // namespace inkwell::toon
