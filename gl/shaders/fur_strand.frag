#version 330 core
// The strand reference's shading: fur.frag's colour for an opaque fragment of hair at height D
// (fur_lighting with the hair direction as N, fur_shell_shadow of D), tint per strand. The C++
// side inserts fur::fur_shading_glsl() after the version line.
in vec3 v_position;
in vec3 v_axis;
in vec2 v_fur;

uniform vec3 u_light_view;  // unit, toward the light
uniform vec4 u_lighting;    // kd, pd, ks, ps
uniform vec3 u_fur_color;
uniform float u_length;     // D_max
uniform float u_shadow_min;

layout(location = 0) out vec4 o_color;  // opaque: coverage comes from the supersampling

void main() {
  float k = fur_lighting(v_axis, u_light_view, -v_position, u_lighting.x, u_lighting.y, u_lighting.z, u_lighting.w);
  float s = fur_shell_shadow(v_fur.x, u_length, u_shadow_min);
  o_color = vec4(u_fur_color * clamp(v_fur.y, 0.0, 1.0) * (k * s), 1.0);
}
