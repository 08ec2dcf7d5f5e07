#version 330 core
// evaluate_fur_formulas: one fragment per case of a 1 x N target; the C++ side inserts
// fur::fur_shading_glsl() after the version line. Case i's inputs are texels of u_cases
// (RGBA32F, 5 texels per case): (n, cos_angle), (l, p), (v, d), (kd, pd, ks, ps), (d_max, s_min, 0, 0).
uniform sampler2D u_cases;
layout(location = 0) out vec4 o_result;

void main() {
  int i = int(gl_FragCoord.x);
  vec4 a = texelFetch(u_cases, ivec2(i * 5 + 0, 0), 0);
  vec4 b = texelFetch(u_cases, ivec2(i * 5 + 1, 0), 0);
  vec4 c = texelFetch(u_cases, ivec2(i * 5 + 2, 0), 0);
  vec4 k = texelFetch(u_cases, ivec2(i * 5 + 3, 0), 0);
  vec4 e = texelFetch(u_cases, ivec2(i * 5 + 4, 0), 0);
  vec3 n = vec3(a.x, a.y, a.z), l = vec3(b.x, b.y, b.z), v = vec3(c.x, c.y, c.z);
  o_result = vec4(fur_lighting(n, l, v, k.x, k.y, k.z, k.w), fur_fin_alpha(v, n), fur_sin_power(a.w, b.w),
                  fur_shell_shadow(c.w, e.x, e.y));
}
