#version 330 core
// surface_angle silhouettes (silhouette_pass_image.cpp): the G-buffer pass's corners
// (gbuffer_pass_upload.cpp) with view-space normals; toon.vert's inputs without the light.
layout(location = 0) in vec3 a_position;  // view space (camera looks down -Z)
layout(location = 1) in vec3 a_normal;    // view space, unit or zero

uniform mat4 u_projection;

out vec3 v_position;
out vec3 v_normal;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  gl_Position = u_projection * vec4(a_position, 1.0);
}
