// Fur lighting, fin fading and shell shadowing, written ONCE in the common subset of GLSL 330
// and C++ with GLM (no swizzles, float literals with an f suffix, no uniforms): fur/src/shading.cpp
// #includes this file and the GL fur pass embeds the same text (fur_shading_glsl()), so the CPU
// and the shaders cannot drift apart.
//
// The lecture's error, corrected here: it rewrites Kajiya-Kay's sin^P with a "trig identity" as
//   K = Kd (1 - N.L)^(Pd/2) + Ks (1 - N.H)^(Ps/2)          <- wrong
// but sin^2 = 1 - cos^2 = (1 - cos)(1 + cos), not 1 - cos. The right form is
//   K = Kd (1 - (N.L)^2)^(Pd/2) + Ks (1 - (N.H)^2)^(Ps/2).
// (At N.L = 0.5, Pd = 2: 0.75, where the wrong form gives 0.5.)
//
// Numerical care, the same on every driver:
//  - pow(0, 0) is 0 on llvmpipe and 1 on softpipe, pow(x < 0, y) is undefined: exponents <= 0 are
//    answered before pow, and pow only ever sees a base in (0, 1].
//  - Vectors are normalised after scaling by their largest component (no overflow or underflow
//    in the dot product); zero, tiny (< 1e-30) and non-finite vectors give 0 terms.
//  - sin^2 comes from |N x L|^2 of the unit vectors (Lagrange: = 1 - (N.L)^2), not from the
//    dot: near N || L, 1 - c^2 loses everything to rounding (c = 1 - 5e-9 is 1.0f), the cross
//    product keeps an absolute error of about 1e-7 in sin.
//  - NaN and Inf are caught on the bits (floatBitsToUint), never by a comparison: GLSL leaves
//    NaN comparisons undefined, and optimisers use that (llvmpipe, Mesa 22.3, took a NaN
//    component through "abs(x) <= FLT_MAX" as if finite). Past those checks every value is
//    finite, and each non-finite input has a defined, finite answer (mostly 0).

const float kFurTiny = 1.0e-30f;  // a vector whose largest component is below this counts as zero

// false for NaN and +-Inf (exponent bits all set), on every driver.
bool fur_finite(float x) {
  return (floatBitsToUint(x) & 0x7f800000u) != 0x7f800000u;
}

bool fur_finite3(vec3 v) {
  return fur_finite(v.x) && fur_finite(v.y) && fur_finite(v.z);
}

// v / |v|, or vec3(0) when v is zero, tiny or not finite.
vec3 fur_unit(vec3 v) {
  if (!fur_finite3(v)) return vec3(0.0f);
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (m < kFurTiny) return vec3(0.0f);
  vec3 s = v / m;  // largest component +-1: length in [1, sqrt(3)], no overflow
  return s / length(s);
}

// s2^(p/2) for s2 = sin^2: 1 when p <= 0 (decided here, see pow(0, 0) above), 0 when p is not
// finite, and 0 for s2 <= 0 or not finite; s2 above 1 counts as 1.
float fur_pow_sin2(float s2, float p) {
  if (!fur_finite(p)) return 0.0f;
  if (p <= 0.0f) return 1.0f;
  if (!fur_finite(s2) || s2 <= 0.0f) return 0.0f;
  return pow(min(s2, 1.0f), 0.5f * p);
}

// sin^p of the angle whose cosine is cos_angle: (1 - c^2)^(p/2), the base clamped to [0, 1].
// 1 - c^2 is evaluated as (1 - c)(1 + c): exact 1 - c for c near 1 (Sterbenz), so a c a hair
// above 1 gives a negative base, i.e. 0, never NaN.
// A cosine that is not finite counts as sin = 0.
float fur_sin_power(float cos_angle, float p) {
  if (!fur_finite(cos_angle)) return fur_pow_sin2(0.0f, p);
  return fur_pow_sin2((1.0f - cos_angle) * (1.0f + cos_angle), p);
}

// |sin| of the angle between two unit (or zero) vectors, in [0, 1].
float fur_abs_sin(vec3 a, vec3 b) {
  return min(length(cross(a, b)), 1.0f);
}

// Fins show where the surface is seen edge-on: alpha = max(0, 2 |sin(V, N)| - 1).
float fur_fin_alpha(vec3 view_dir, vec3 surface_normal) {
  vec3 v = fur_unit(view_dir);
  vec3 n = fur_unit(surface_normal);
  float a = 2.0f * fur_abs_sin(v, n) - 1.0f;
  return a > 0.0f ? a : 0.0f;  // also 0 for a zero vector (sin = 0)
}

// A weight w >= 0 times a term; no term for a negative, NaN or infinite weight.
float fur_weighted(float w, float term) {
  return (fur_finite(w) && w >= 0.0f) ? w * term : 0.0f;
}

// Kajiya-Kay with the surface normal as the hair tangent (the lecture's fake fur):
//   K = kd sin(N, L)^pd + ks sin(N, H)^ps,  H = normalize(L + V).
// n, l, v any length (l toward the light, v toward the eye). A zero or non-finite n or l gives no
// light; a zero v, or L = -V (no half vector), gives no specular.
float fur_lighting(vec3 n, vec3 l, vec3 v, float kd, float pd, float ks, float ps) {
  vec3 nn = fur_unit(n);
  vec3 ll = fur_unit(l);
  if (dot(nn, nn) < 0.5f || dot(ll, ll) < 0.5f) return 0.0f;  // unit or exactly zero
  vec3 nl = cross(nn, ll);
  float k = fur_weighted(kd, fur_pow_sin2(dot(nl, nl), pd));
  vec3 vv = fur_unit(v);
  if (dot(vv, vv) < 0.5f) return k;
  vec3 h = fur_unit(ll + vv);
  if (dot(h, h) < 0.5f) return k;
  vec3 nh = cross(nn, h);
  return k + fur_weighted(ks, fur_pow_sin2(dot(nh, nh), ps));
}

// Self-shadowing of the shells: S = s_min + D (1 - s_min) / D_max, D clamped to [0, D_max]
// (D = 0 at the skin: darkest). s_min is clamped to [0, 1] (not finite: 0); D_max below 1e-30
// (<= 0, or a denormal that a GPU flushes to 0) or not finite gives s_min; D = +Inf is the tip, a
// NaN or -Inf D the skin.
float fur_shell_shadow(float d, float d_max, float s_min) {
  float s = fur_finite(s_min) ? clamp(s_min, 0.0f, 1.0f) : 0.0f;
  if (!fur_finite(d_max) || d_max < kFurTiny) return s;
  if (!fur_finite(d)) return floatBitsToUint(d) == 0x7f800000u ? 1.0f : s;
  float t = clamp(d / d_max, 0.0f, 1.0f);  // d / d_max may overflow to +Inf: still clamps to 1
  return s + t * (1.0f - s);
}
