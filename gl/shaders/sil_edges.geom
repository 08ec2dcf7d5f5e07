#version 330 core
// Explicit edges: classify one edge and expand it into a screen-space quad u_half_width pixels
// to each side (and past each end, so that consecutive edges join without notches).
// Silhouette: the two faces disagree on facing. N.(eye - p) is constant over a face's plane,
// so testing at one end is exact under perspective. Border: always a silhouette. Material
// boundary: always drawn, like a border, in its own class. Intersection (a curve where two faces
// pass through each other, no mesh edge): always drawn, depth-tested like the rest, in its own
// class. One class per edge: silhouette, intersection, crease, material (Gooch: black wins over
// white; an intersection is where one surface hides the other's continuation, a visibility line
// like the silhouette, above the lines inside one surface).
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 g_position[];
in vec3 g_n0[];
in vec3 g_n1[];
flat in uint g_flags[];

uniform mat4 u_projection;  // reversed-depth clip matrix (window depth = u_near / d)
uniform vec2 u_viewport;    // pixels
uniform float u_half_width; // pixels
uniform float u_near;       // the projection's near plane, view units
uniform float u_bias;       // window depth * (1 + u_bias): toward the camera
uniform int u_creases;      // 0: creases are not drawn
uniform int u_materials;    // 0: material boundaries are not drawn
uniform int u_intersections;  // 0: intersection curves are not drawn

flat out vec4 f_class;  // (silhouette, crease, material, intersection)

void emit(vec4 c, vec2 offset_px) {
  float wd = min((c.z / c.w * 0.5 + 0.5) * (1.0 + u_bias), 1.0);
  vec2 ndc = c.xy / c.w + offset_px * 2.0 / u_viewport;
  gl_Position = vec4(ndc * c.w, (2.0 * wd - 1.0) * c.w, c.w);
  EmitVertex();
}

void main() {
  vec3 p0 = g_position[0], p1 = g_position[1];
  uint flags = g_flags[0];
  bool border = (flags & 1u) != 0u;
  bool crease = (flags & 2u) != 0u && u_creases != 0;
  bool facing0 = dot(g_n0[0], -p0) > 0.0;
  bool facing1 = dot(g_n1[0], -p0) > 0.0;
  bool material = (flags & 4u) != 0u && u_materials != 0;
  bool intersection = (flags & 8u) != 0u;
  bool silhouette = !intersection && (border || facing0 != facing1);
  if (intersection && u_intersections == 0) return;
  if (!silhouette && !intersection && !crease && !material) return;
  f_class = silhouette     ? vec4(1.0, 0.0, 0.0, 0.0)
            : intersection ? vec4(0.0, 0.0, 0.0, 1.0)
            : crease       ? vec4(0.0, 1.0, 0.0, 0.0)
                           : vec4(0.0, 0.0, 1.0, 0.0);

  // Clip to the near plane in view space first: a screen-space offset of an end behind the
  // eye (w <= 0) would flip the quad.
  float d0 = -p0.z, d1 = -p1.z;
  if (d0 < u_near && d1 < u_near) return;
  if (d0 < u_near) p0 = mix(p0, p1, (u_near - d0) / (d1 - d0));
  else if (d1 < u_near) p1 = mix(p1, p0, (u_near - d1) / (d0 - d1));
  vec4 c0 = u_projection * vec4(p0, 1.0), c1 = u_projection * vec4(p1, 1.0);
  vec2 s0 = c0.xy / c0.w * 0.5 * u_viewport, s1 = c1.xy / c1.w * 0.5 * u_viewport;
  vec2 dir = s1 - s0;
  float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);  // an edge seen end-on: a square dot
  vec2 side = vec2(-dir.y, dir.x) * u_half_width, along = dir * u_half_width;
  emit(c0, -along + side);
  emit(c0, -along - side);
  emit(c1, along + side);
  emit(c1, along - side);
  EndPrimitive();
}
