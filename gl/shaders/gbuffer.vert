#version 330 core
// G-buffer pass: positions arrive in view space and normals in the output space (both
// transformed on the CPU in double precision, see gbuffer_pass_upload.cpp), so this stage
// only projects. u_projection maps pixel row 0 (the top) to GL's first row: glReadPixels
// then returns the image top row first, as a Plane stores it.
layout(location = 0) in vec3 a_position;  // view space (camera looks down -Z)
layout(location = 1) in vec3 a_normal;    // output space (world or view), unit or zero
layout(location = 2) in uvec2 a_ids;      // object id, material id of the triangle

uniform mat4 u_projection;

out vec3 v_position;
out vec3 v_normal;
flat out uvec2 v_ids;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_ids = a_ids;
  gl_Position = u_projection * vec4(a_position, 1.0);
}
