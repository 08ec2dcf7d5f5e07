// The CPU side of fur/shaders/fur_shading.glsl: the shared text is compiled here as C++ with
// GLM types, inside a private namespace, and wrapped with the public array/struct types.
#include <inkwell/fur/fur_shading.h>

#include <glm/glm.hpp>

namespace inkwell::fur {

namespace glsl {
using glm::abs;
using glm::clamp;
using glm::cross;
using glm::dot;
using glm::floatBitsToUint;
using glm::length;
using glm::max;
using glm::min;
using glm::pow;
using glm::vec3;
#include "fur_shading.glsl"
}  // namespace glsl

namespace {
glsl::vec3 vec(const Vec3f& v) { return {v[0], v[1], v[2]}; }
}  // namespace

float sin_power(float cos_angle, float p) { return glsl::fur_sin_power(cos_angle, p); }

float fin_alpha(const Vec3f& view_dir, const Vec3f& surface_normal) {
  return glsl::fur_fin_alpha(vec(view_dir), vec(surface_normal));
}

float fur_lighting(const Vec3f& n, const Vec3f& l, const Vec3f& v, const FurLighting& p) {
  return glsl::fur_lighting(vec(n), vec(l), vec(v), p.kd, p.pd, p.ks, p.ps);
}

float shell_shadow(float depth, float depth_max, float s_min) {
  return glsl::fur_shell_shadow(depth, depth_max, s_min);
}

}  // namespace inkwell::fur
