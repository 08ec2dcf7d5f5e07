#version 330 core
// surface_angle silhouettes: r = 1 where the nearest surface's |V.N| < u_surface_angle, the
// test toon.frag applies with the same interpolated, renormalised normal and view ray, and the
// same reversed visibility (near / z). One RGBA8 target: nothing else is shaded or read back.
in vec3 v_position;
in vec3 v_normal;

uniform float u_near;           // near clip, scene units: depth buffer = near / z
uniform float u_surface_angle;  // > 0

layout(location = 0) out vec4 o_ink;

void main() {
  float z = -v_position.z;
  gl_FragDepth = clamp(u_near / z, 0.0, 1.0);
  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0);  // a zero normal: |V.N| = 0, a line
  vec3 view_dir = -normalize(v_position);
  o_ink = vec4(abs(dot(view_dir, n)) < u_surface_angle ? 1.0 : 0.0, 0.0, 0.0, 0.0);
}
