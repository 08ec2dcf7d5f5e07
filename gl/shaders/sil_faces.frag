#version 330 core
// u_keep: 0 every face, 1 front faces only, 2 back faces only. Front = counter-clockwise seen
// from the camera; the projection puts image row 0 on GL's first row (a y flip), which turns
// that into clockwise in window space: front = !gl_FrontFacing.
uniform int u_keep;
layout(location = 0) out vec4 o_ink;

void main() {
  bool front = !gl_FrontFacing;
  if ((u_keep == 1 && !front) || (u_keep == 2 && front)) discard;
  o_ink = vec4(1.0, 0.0, 0.0, 0.0);  // r: silhouette class (alpha is the edges' intersection class)
}
