#version 330 core
// Fur pass shading (fur_pass.cpp). The C++ side inserts fur::fur_shading_glsl() after the
// version line (fur_lighting, fur_fin_alpha, fur_shell_shadow), and "#define INKWELL_FUR_GBUFFER 1"
// for the G-buffer variant, which writes the G-buffer pass's targets instead of colour and keeps
// only texels with alpha >= u_gbuffer_alpha (an alpha test: z-write on, so the nearest wins).
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
flat in uvec2 v_ids;

uniform int u_mode;              // 0 skin, 1 shell, 2 fin
uniform sampler2DArray u_shells; // level 0 = skin, i = shell i; premultiplied RGBA (so mipmaps average right)
uniform sampler2D u_fin_texture; // u along the edge (repeat), v = w (0 skin .. 1 tip, clamp); premultiplied
uniform float u_layer;           // shells: the level
uniform float u_height;          // shells: D = offset of this layer, scene units
uniform float u_length;          // D_max
uniform float u_shadow_min;
uniform vec3 u_light_view;       // unit, toward the light
uniform vec4 u_lighting;         // kd, pd, ks, ps
uniform vec3 u_fur_color;
uniform mat3 u_view_to_world;
uniform float u_gbuffer_alpha;

#ifdef INKWELL_FUR_GBUFFER
layout(location = 0) out vec4 o_surface;  // world normal turned toward the viewer, planar depth
layout(location = 1) out uint o_object;
layout(location = 2) out uint o_material;
#else
layout(location = 0) out vec4 o_color;    // premultiplied
#endif

void main() {
  vec4 tex;  // premultiplied
  float depth_in_fur;
  if (u_mode == 2) {
    // Fin texture rows: v = 0 at the skin (bottom row of the image) .. 1 at the tip.
    tex = texture(u_fin_texture, vec2(v_uv.x, 1.0 - v_uv.y));
    tex *= fur_fin_alpha(-v_position, v_normal);  // fades colour and coverage alike
    depth_in_fur = v_uv.y * u_length;
  } else {
    tex = texture(u_shells, vec3(v_uv, u_layer));
    if (u_mode == 0) tex.w = 1.0;  // the skin is opaque (level 0's alpha is 1; mip filtering keeps it)
    depth_in_fur = u_height;
  }
  float a = clamp(tex.w, 0.0, 1.0);
#ifdef INKWELL_FUR_GBUFFER
  if (!(a >= u_gbuffer_alpha)) discard;
  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0);
  if (dot(n, v_position) > 0.0) n = -n;
  o_surface = vec4(u_view_to_world * n, -v_position.z);
  o_object = v_ids.x;
  o_material = v_ids.y;
#else
  float k = fur_lighting(v_normal, u_light_view, -v_position, u_lighting.x, u_lighting.y, u_lighting.z, u_lighting.w);
  float s = fur_shell_shadow(depth_in_fur, u_length, u_shadow_min);
  vec3 c = u_fur_color * clamp(tex.xyz, 0.0, a) * (k * s);  // premultiplied already
  o_color = vec4(c, a);
#endif
}
