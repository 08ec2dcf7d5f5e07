#version 330 core
// Toon forward pass: the G-buffer pass's inputs (view-space positions and world normals from
// the CPU, gbuffer_pass_upload.cpp) plus N.L of the corner normal, computed here per vertex
// and interpolated; toon.frag turns its sign with the facing flip and picks the band.
layout(location = 0) in vec3 a_position;  // view space (camera looks down -Z)
layout(location = 1) in vec3 a_normal;    // world space, unit or zero
layout(location = 2) in uvec2 a_ids;      // object id, material id of the triangle

uniform mat4 u_projection;
uniform vec3 u_light_world;  // unit, toward the light

out vec3 v_position;
out vec3 v_normal;
out float v_n_dot_l;  // of the corner normal as stored (not yet turned toward the viewer)
flat out uvec2 v_ids;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_n_dot_l = dot(a_normal, u_light_world);  // a zero normal gives 0: the light band edge, never NaN
  v_ids = a_ids;
  gl_Position = u_projection * vec4(a_position, 1.0);
}
