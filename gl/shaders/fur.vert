#version 330 core
// Fur pass geometry (fur_pass.cpp): skin and shells move the base mesh out along its welded
// normals by u_offset; fins carry w in a_uv.y (0 at the skin, 1 at the tip: the lecture's
// "each edge's two vertices drawn twice, once with w = 0 and once with w = 1") and move out
// by w * u_offset. Everything in view space.
layout(location = 0) in vec3 a_position;  // view space
layout(location = 1) in vec3 a_normal;    // view space, unit or 0
layout(location = 2) in vec2 a_uv;        // shells: planar texture coordinate; fins: (u along edge, w)
layout(location = 3) in uvec2 a_ids;      // object id, material id

uniform mat4 u_projection;  // reversed-depth clip matrix (reversed_depth.h)
uniform float u_offset;     // scene units: shell i: length * i / shells; fins: length
uniform int u_fin;          // 1: fin vertices (offset scaled by w)

out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
flat out uvec2 v_ids;

void main() {
  float push = u_fin != 0 ? u_offset * a_uv.y : u_offset;
  vec3 p = a_position + a_normal * push;
  v_position = p;
  v_normal = a_normal;
  v_uv = a_uv;
  v_ids = a_ids;
  gl_Position = u_projection * vec4(p, 1.0);
}
