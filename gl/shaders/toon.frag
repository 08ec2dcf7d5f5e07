#version 330 core
// Toon forward pass, one fragment = the pixel-centre sample of the nearest triangle. The C++
// side inserts, after the version line, "#define INKWELL_GOOCH 1" for the Gooch variant and
// then toon::shading_glsl() (cel_band, cel_color, gooch_t, gooch_color, toon_highlight).
// Targets 1-3 are the G-buffer pass's float32 + ids targets, computed as gbuffer.frag does.
in vec3 v_position;  // view space, perspective-correct interpolation
in vec3 v_normal;    // world space
in float v_n_dot_l;  // u_per_vertex_light only
flat in uvec2 v_ids;

uniform mat3 u_out_to_view;  // world -> view rotation
uniform float u_near;        // near clip, scene units: depth buffer = near / z
uniform vec3 u_light_view;   // unit, toward the light, view space
uniform vec3 u_light_world;  // unit, toward the light, world space (the vertex stage's too)
uniform int u_per_vertex_light;  // 1: the interpolated corner N.L; 0: N.L of this fragment's normal

uniform sampler1D u_materials;  // RGBA32F, texel i = base colour of material id i
uniform int u_material_count;   // texels in u_materials
uniform vec3 u_default_kd;      // ids past the table

uniform int u_tones;
uniform float u_dark_below;
uniform float u_highlight_at;
uniform vec3 u_cel_light;      // multiplier of k_d
uniform vec3 u_cel_dark;       // multiplier of k_d
uniform vec3 u_cel_highlight;  // absolute

uniform sampler1D u_ramp;  // toon::gooch_ramp_texels, GL_LINEAR, CLAMP_TO_EDGE
uniform float u_ramp_size;
uniform int u_gooch_highlight;
uniform float u_shininess;

uniform float u_surface_angle;  // 0 = off
uniform vec3 u_silhouette;

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_surface;
layout(location = 2) out uint o_object;
layout(location = 3) out uint o_material;

void main() {
  float z = -v_position.z;
  gl_FragDepth = clamp(u_near / z, 0.0, 1.0);  // reversed visibility, as gbuffer.frag

  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0);
  vec3 nv = u_out_to_view * n;
  // Facing decided per fragment on the interpolated normal (the G-buffer's test); the same
  // sign turns the interpolated N.L, which equals interpolating the flipped corners' N.L.
  float facing = 1.0;
  if (dot(nv, v_position) > 0.0) {
    n = -n;
    nv = -nv;
    facing = -1.0;
  }
  // n is the unit interpolated normal turned toward the viewer (0 for a zero normal: N.L 0).
  float n_dot_l = u_per_vertex_light != 0 ? facing * v_n_dot_l : dot(n, u_light_world);
  vec3 view_dir = -normalize(v_position);  // toward the eye

  int id = int(v_ids.y);
  vec3 kd = id < u_material_count ? texelFetch(u_materials, id, 0).xyz : u_default_kd;

  vec3 c;
#ifdef INKWELL_GOOCH
  // Texel-centre coordinate: the GL_LINEAR lookup is then the exact linear interpolation
  // of the ramp at t, which is linear in t: the CPU's gooch_ramp(t) to float rounding.
  float t = gooch_t(n_dot_l);
  vec4 ramp = texture(u_ramp, (t * (u_ramp_size - 1.0) + 0.5) / u_ramp_size);
  c = gooch_color(ramp, kd);
  if (u_gooch_highlight != 0) {
    vec3 h = u_light_view + view_dir;
    float hl = length(h);  // 0 when the light is exactly behind the surface point's eye ray
    c += vec3(toon_highlight(hl > 0.0 ? dot(nv, h) / hl : 0.0, u_shininess));
  }
#else
  int band = cel_band(n_dot_l, u_tones, u_dark_below, u_highlight_at);
  c = cel_color(band, u_cel_dark * kd, u_cel_light * kd, u_cel_highlight);
#endif
  if (u_surface_angle > 0.0 && abs(dot(view_dir, nv)) < u_surface_angle) c = u_silhouette;

  o_color = vec4(c, 1.0);
  o_surface = vec4(n, z);
  o_object = v_ids.x;
  o_material = v_ids.y;
}
