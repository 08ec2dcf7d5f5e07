#version 330 core
// Triangles of silhouette_pass.cpp: depth pre-pass, the biased back faces (class 2a) and the
// pushed-out shell (class 2b). The push is u_push_per_depth * d scene units along the welded
// normal: width_px / fy at planar depth d is width_px pixels on screen.
layout(location = 0) in vec3 a_position;  // view space
layout(location = 1) in vec3 a_push;      // unit or 0, view space

uniform mat4 u_projection;      // reversed-depth clip matrix
uniform float u_push_per_depth; // width_px / fy; 0 = no push

void main() {
  float d = max(-a_position.z, 0.0);
  gl_Position = u_projection * vec4(a_position + a_push * (u_push_per_depth * d), 1.0);
}
