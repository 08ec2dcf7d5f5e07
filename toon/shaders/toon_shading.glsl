// Cel and Gooch shading, written ONCE in the common subset of GLSL 330 and C++ with GLM
// (no swizzles, float literals with an f suffix, no uniforms): toon/src/shading.cpp
// #includes this file, and the forward pass's fragment shader embeds the same text, so
// the CPU relight nodes and the GLSL pass cannot drift apart.
// Inputs are expected sanitized (finite, N.L in [-1, 1]); the functions still clamp, and
// every comparison is written so that a NaN falls into a defined band.

// Band of a cel shader: 0 = dark, 1 = light, 2 = highlight. One tone is always band 1;
// two tones: dark below `dark_below`, else light; three tones add the highlight at or
// above `highlight_at`. N.L exactly at a threshold takes the upper band.
int cel_band(float n_dot_l, int tones, float dark_below, float highlight_at) {
  if (tones <= 1) return 1;
  if (!(n_dot_l >= dark_below)) return 0;
  if (tones >= 3 && n_dot_l >= highlight_at) return 2;
  return 1;
}

vec3 cel_color(int band, vec3 dark, vec3 light, vec3 highlight) {
  if (band == 0) return dark;
  if (band == 2) return highlight;
  return light;
}

// Gooch et al. 1998: t = (1 + N.L) / 2 blends k_cool (t = 0) to k_warm (t = 1), with
// k_cool = (0, 0, b) + alpha k_d and k_warm = (y, y, 0) + beta k_d. The blend is linear in
// k_d, so one 1D ramp serves every material: rgb = the tint mix((0,0,b), (y,y,0), t),
// a = the weight of k_d, mix(alpha, beta, t); colour = rgb + a k_d.
float gooch_t(float n_dot_l) {
  if (!(n_dot_l >= -1.0f)) return 0.0f;
  return clamp(0.5f * (1.0f + n_dot_l), 0.0f, 1.0f);
}

vec4 gooch_ramp(float t, float b, float y, float alpha, float beta) {
  float s = clamp(t, 0.0f, 1.0f);
  return vec4(mix(vec3(0.0f, 0.0f, b), vec3(y, y, 0.0f), s), mix(alpha, beta, s));
}

vec3 gooch_color(vec4 ramp, vec3 kd) {
  return vec3(ramp.x, ramp.y, ramp.z) + ramp.w * kd;
}

// Phong-style highlight: max(N.H, 0)^shininess; shininess 0 is 1 everywhere N.H > 0,
// decided here because pow(0, 0) differs between drivers (0 on llvmpipe, 1 on softpipe).
float toon_highlight(float n_dot_h, float shininess) {
  if (!(n_dot_h > 0.0f)) return 0.0f;
  if (shininess <= 0.0f) return 1.0f;
  return pow(min(n_dot_h, 1.0f), shininess);
}
