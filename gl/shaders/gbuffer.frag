#version 330 core
// G-buffer pass, one fragment = the pixel-centre sample of the nearest triangle.
// The C++ side inserts "#define INKWELL_IDS" after the version line for the variant with
// id targets (program "gbuffer"); without it the second target is an R8 coverage flag.
in vec3 v_position;  // view space, perspective-correct interpolation
in vec3 v_normal;
flat in uvec2 v_ids;

uniform mat3 u_out_to_view;  // output normal space -> view space (identity for view normals)
uniform float u_near;        // near clip, scene units: depth buffer = near / z
uniform int u_packed;        // 0: float32 (normal, z); 1: unorm codes of filters/packed_format.h
uniform float u_log_far;     // ln(far_clip)
uniform float u_inv_log_ratio;  // 1 / ln(far_clip / near_clip)

layout(location = 0) out vec4 o_surface;
#ifdef INKWELL_IDS
layout(location = 1) out uint o_object;
layout(location = 2) out uint o_material;
#else
layout(location = 1) out float o_coverage;
#endif

void main() {
  // Planar depth from the interpolated view-space z (not from the window depth).
  float z = -v_position.z;
  // Visibility on near / z, reversed (GL_GREATER, cleared to 0): a float keeps its relative
  // precision down to tiny values, so far-away surfaces stay ordered (a standard window depth
  // 1 - near/z would collapse them onto 1.0).
  gl_FragDepth = clamp(u_near / z, 0.0, 1.0);

  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0);  // a zero normal stays zero, never NaN
  // Back faces (and any normal facing away): turned toward the viewer, as Cycles does.
  if (dot(u_out_to_view * n, v_position) > 0.0) n = -n;

  if (u_packed == 0) {
    o_surface = vec4(n, z);
  } else {
    // Unorm conversion rounds to nearest: code = round(value * N), the CPU codec's formula.
    float d = clamp((u_log_far - log(z)) * u_inv_log_ratio, 0.0, 1.0);
    o_surface = vec4(clamp(n * 0.5 + 0.5, 0.0, 1.0), d);
  }
#ifdef INKWELL_IDS
  o_object = v_ids.x;
  o_material = v_ids.y;
#else
  o_coverage = 1.0;
#endif
}
