#version 330 core
// Explicit edges (silhouette_pass.cpp): passes the edge's ends through; sil_edges.geom decides
// and expands. Everything is view space (camera at the origin, looking down -Z).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_n0;     // winding normal of face 0, unit
layout(location = 2) in vec3 a_n1;     // winding normal of face 1, unit, or 0 for a border
layout(location = 3) in uint a_flags;  // 1 border, 2 crease, 4 material, 8 intersection (silhouette_pass_internal.h)

out vec3 g_position;
out vec3 g_n0;
out vec3 g_n1;
flat out uint g_flags;

void main() {
  g_position = a_position;
  g_n0 = a_n0;
  g_n1 = a_n1;
  g_flags = a_flags;
  gl_Position = vec4(a_position, 1.0);
}
