// Cel (1, 2 or 3 tones) and Gooch warm-to-cool shading: the per-pixel functions.
//
// One definition serves both backends: the math is toon/shaders/toon_shading.glsl, valid
// GLSL 330 and valid C++ (with GLM); these functions call it on the CPU and
// shading_glsl() hands the same text to the forward pass's fragment shader.
// Inputs: N.L and N.H as cosines in [-1, 1] (out-of-range values are clamped, NaN falls
// into the dark band / the cool end), base colour k_d scene-linear RGB >= 0.
// Outputs: scene-linear RGB, finite for finite parameters.
#pragma once

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/status.h>

#include <array>
#include <vector>

namespace inkwell::toon {

using Rgb = std::array<float, 3>;

// Each parameter's key, range, unit and doc is its line in cel_fields() / gooch_fields()
// (toon/src/shading_fields.cpp); the defaults are these initializers.
struct CelParams {
  int tones = 2;               // 1 flat, 2 light/dark, 3 light/dark/highlight
  float dark_below = 0.3f;     // also highlight_at >= dark_below
  float highlight_at = 0.95f;
  Rgb light{1.f, 1.f, 1.f};    // multipliers of k_d
  Rgb dark{0.4f, 0.4f, 0.45f};
  Rgb highlight{1.f, 1.f, 1.f};  // absolute, not a multiplier
};
const gbuffer::FieldTable<CelParams>& cel_fields();
/// Every field in its range, and highlight_at >= dark_below; the Usage error names the field:
/// "cel: tones = 4 is outside [1, 3]". O(fields).
Status validate(const CelParams& p);

struct GoochParams {
  // Gooch et al. 1998 defaults: k_cool = (0, 0, b) + alpha k_d, k_warm = (y, y, 0) + beta k_d.
  float b = 0.4f;
  float y = 0.4f;
  float alpha = 0.2f;
  float beta = 0.6f;
  bool highlight = false;
  float shininess = 32.f;
  int ramp_size = 256;  // GL pass only; the CPU evaluates the ramp exactly
};
const gbuffer::FieldTable<GoochParams>& gooch_fields();
/// Every field in its range: "gooch: b = nan is outside [0, 1]". O(fields).
Status validate(const GoochParams& p);

/// Band index of N.L: 0 dark, 1 light, 2 highlight; always in [0, tones - 1] (1 for one tone). O(1).
int cel_band(float n_dot_l, const CelParams& p);
/// Cel colour of N.L for base colour k_d. O(1).
Rgb cel_shade(float n_dot_l, const Rgb& kd, const CelParams& p);

/// t in [0, 1] that the ramp is read at: (1 + N.L) / 2, clamped; NaN reads the cool end. O(1).
float gooch_t(float n_dot_l);
/// The 1D ramp, `p.ramp_size` RGBA texels at t_i = i / (size - 1): rgb = cool-to-warm tint,
/// a = weight of k_d. The ramp is linear in t, so a GL_LINEAR lookup at texel-centre
/// coordinates reproduces gooch_shade to float rounding. O(ramp_size).
std::vector<float> gooch_ramp_texels(const GoochParams& p);
/// Gooch colour of N.L (and N.H for the highlight) for base colour k_d. O(1).
Rgb gooch_shade(float n_dot_l, float n_dot_h, const Rgb& kd, const GoochParams& p);

/// The GLSL text of the shading functions (toon/shaders/toon_shading.glsl), to be pasted
/// after a shader's #version line.
const char* shading_glsl();

}  // namespace inkwell::toon
