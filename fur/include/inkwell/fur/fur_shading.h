// Fur lighting, fin fading and shell shadowing: written once in fur/shaders/fur_shading.glsl
// (the common subset of GLSL 330 and C++ with GLM, as toon/shaders/toon_shading.glsl), used by
// the GL fur pass and, through these wrappers, by the CPU and the tests.
//
// Lighting (Kajiya-Kay / Goldman's fake fur, with the surface normal N as the hair tangent):
//   K = Kd * sin(N, L)^Pd + Ks * sin(N, H)^Ps,   H = normalize(L + V).
// sin^P is (1 - (N.L)^2)^(P/2), the base clamped to [0, 1]; fur_lighting evaluates the base as
// |N x L|^2 of the unit vectors (equal by Lagrange's identity, and accurate near N || L, where
// 1 - (N.L)^2 from a float dot loses all digits). The lecture writes
// the "trig identity" step as K = Kd (1 - N.L)^(Pd/2) + ...: that is wrong, since
// sin^2 = 1 - cos^2 = (1 - cos)(1 + cos), not 1 - cos. P = 0 gives 1 explicitly: pow(0, 0) is 0
// on llvmpipe and 1 on softpipe. N, L, V may be unnormalised; zero vectors (largest component
// below 1e-30) and vectors with a NaN or Inf component give 0 terms.
// Every function returns a finite value for any input (fur_lighting: for weights that sum
// below FLT_MAX; NaN and Inf are detected on the bits,
// which GLSL drivers cannot optimise away as they may a NaN comparison).
// Fin alpha: alpha_fin = max(0, 2 |sin(V, N)| - 1), |sin| = length(cross(V, N)) of the
// renormalised vectors, clamped to [0, 1] (V.N a hair above 1 gives 0, never NaN).
// Shell shadow: S = D (1 - S_min) / D_max + S_min, D = 0 at the skin, D clamped to [0, D_max],
// S_min clamped to [0, 1].
#pragma once

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/status.h>

#include <array>

namespace inkwell::fur {

using Vec3f = std::array<float, 3>;

/// (1 - c^2)^(p/2) with the base clamped to [0, 1]; c = cos of the angle. 1 when p <= 0 (without
/// pow: pow(0, 0) differs by driver), 0 when p is not finite; a NaN/Inf c counts as sin = 0. O(1).
float sin_power(float cos_angle, float p);
/// max(0, 2 |sin(V, N)| - 1); 0 when either vector is zero or not finite. O(1).
float fin_alpha(const Vec3f& view_dir, const Vec3f& surface_normal);

// K's weights and exponents (above). Their ranges, units and docs are fur_lighting_fields()
// (fur/src/fur_fields.cpp), which validate() and the render_fur node use; fur_lighting itself
// takes any values (below).
struct FurLighting {
  float kd = 0.8f;
  float pd = 2.f;
  float ks = 0.2f;
  float ps = 32.f;
};
const gbuffer::FieldTable<FurLighting>& fur_lighting_fields();
/// Every field in its range: "FurLighting.kd = -1 is outside [0, 1e6]". O(fields).
Status validate(const FurLighting& p);
/// K for normal n, direction toward the light l and toward the eye v (any lengths). No light for a
/// zero n or l; no specular for a zero v or L = -V (no half vector); a negative or non-finite
/// weight gives no term. O(1).
float fur_lighting(const Vec3f& n, const Vec3f& l, const Vec3f& v, const FurLighting& p);
/// S_min + D (1 - S_min) / D_max, D clamped to [0, D_max], S_min clamped to [0, 1] (NaN: 0);
/// S_min when D_max < 1e-30 (<= 0 included) or not finite; D = +Inf is the tip, NaN the skin. O(1).
float shell_shadow(float depth, float depth_max, float s_min);

/// The text of fur/shaders/fur_shading.glsl, for the GL pass to embed.
const char* fur_shading_glsl();

}  // namespace inkwell::fur
