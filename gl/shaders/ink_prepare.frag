#version 330 core
// ink pass 1: the host's inputs (planar or packed) into the two planes every later pass
// reads, sanitized so that nothing non-finite reaches a filter:
//   o_surface = (normal xyz, valid): the normal is zeroed off the surface, as detect_ink
//               zeroes background normals before filtering; a non-finite normal reads as 0.
//   o_depth   = (1/z on surface pixels with z > 0 else 0, z, object id, material id): z is kept
//               for the comparisons (nearer pixel, border's farther neighbour, stroke width),
//               NaN -> 0 and +-Inf -> +-FLT_MAX so that comparisons with finite depths keep
//               their answer.
// Packed decode = packed_format.h: code = round(v * N); normal 2c/N - 1 renormalised unless
// within sqrt(3)/N of zero; ln z linear in the code over [ln far, ln near]; background (not valid)
// decodes to normal 0 and depth 0.
uniform int u_packed;          // 0 planar, 1 packed
uniform sampler2D u_depth;     // planar, channel u_depth_channel
uniform int u_depth_channel;  // 0 or 3
uniform sampler2D u_normal;    // planar .rgb
uniform sampler2D u_code;      // packed unorm RGBA
uniform sampler2D u_valid;     // .r > 0 = surface
#ifdef INK_UINT_IDS  // R32UI ids, as the G-buffer pass renders them (float(id) as the CPU's decode)
uniform usampler2D u_object;
uniform usampler2D u_material;
#define ID_AT(t, p) float(texelFetch(t, p, 0).r)
#else
uniform sampler2D u_object;
uniform sampler2D u_material;
#define ID_AT(t, p) texelFetch(t, p, 0).r
#endif
uniform int u_has_depth, u_has_normal, u_has_valid, u_has_object, u_has_material;
uniform float u_cutoff;        // planar, no valid texture: depth >= cutoff is background
uniform float u_code_max;      // packed: N
uniform float u_near, u_far, u_log_far, u_log_ratio;  // u_log_ratio = ln(far / near)
layout(location = 0) out vec4 o_surface;
layout(location = 1) out vec4 o_depth;

const float kMax = 3.402823466e38;

float finite_or(float v, float fallback) { return isnan(v) ? fallback : clamp(v, -kMax, kMax); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 n = vec3(0.0);
  float z = 0.0;
  bool valid;
  if (u_packed == 1) {
    vec4 c = floor(texelFetch(u_code, p, 0) * u_code_max + 0.5);
    valid = u_has_valid == 1 ? texelFetch(u_valid, p, 0).r > 0.0 : any(notEqual(c, vec4(0.0)));
    if (valid) {
      vec3 v = 2.0 * c.rgb / u_code_max - 1.0;
      float len2 = dot(v, v);
      float zero_radius2 = 3.0 / (u_code_max * u_code_max) * (1.0 + 1e-6);
      n = len2 > zero_radius2 ? v * (1.0 / sqrt(len2)) : v;
      z = clamp(exp(u_log_far - u_log_ratio * (c.a / u_code_max)), u_near, u_far);
    }
  } else {
    vec4 depth_texel = u_has_depth == 1 ? texelFetch(u_depth, p, 0) : vec4(0.0);
    float raw_z = u_depth_channel == 3 ? depth_texel.a : depth_texel.r;  // no dynamic index (softpipe)
    vec3 raw_n = u_has_normal == 1 ? texelFetch(u_normal, p, 0).rgb : vec3(0.0);
    bool n_finite = !any(isnan(raw_n)) && !any(isinf(raw_n));
    if (u_has_valid == 1) valid = texelFetch(u_valid, p, 0).r > 0.0;
    else if (u_has_depth == 1) valid = !isnan(raw_z) && !isinf(raw_z) && raw_z > 0.0 && raw_z < u_cutoff;
    else valid = n_finite && dot(raw_n, raw_n) > 0.0;
    z = finite_or(raw_z, 0.0);
    if (valid && n_finite) n = raw_n;
  }
  float inv = valid && z > 0.0 && z < kMax ? 1.0 / z : 0.0;  // the CPU's 1/inf = 0 included
  float ob = u_has_object == 1 ? finite_or(ID_AT(u_object, p), 0.0) : 0.0;
  float ma = u_has_material == 1 ? finite_or(ID_AT(u_material, p), 0.0) : 0.0;
  o_surface = vec4(n, valid ? 1.0 : 0.0);
  o_depth = vec4(inv, z, ob, ma);
}
