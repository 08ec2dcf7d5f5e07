#version 330 core
// The strand reference (fur_reference.cpp): skin triangles and strand cones in view space.
layout(location = 0) in vec3 a_position;  // view space
layout(location = 1) in vec3 a_axis;      // hair direction (skin: the welded normal), any length
layout(location = 2) in vec2 a_fur;       // (D = height in the fur, scene units; tint)

uniform mat4 u_projection;  // reversed-depth clip matrix (reversed_depth.h)

out vec3 v_position;
out vec3 v_axis;
out vec2 v_fur;

void main() {
  v_position = a_position;
  v_axis = a_axis;
  v_fur = a_fur;
  gl_Position = u_projection * vec4(a_position, 1.0);
}
