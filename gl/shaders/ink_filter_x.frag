#version 330 core
// ink pass 2: the row (x) half of every separable filter detect_ink runs, on sanitized planes.
// Taps are filters::kernel_weights / derivative_halves (uniforms, never written here); tap i
// multiplies the texel at offset i - radius, clamped to the image (== GL_CLAMP_TO_EDGE ==
// OpenCV's BORDER_REPLICATE). Zero taps are skipped: their inputs are finite, so 0 * v adds 0.
//   o_depth  = (1/z * second, 1/z * smoothing / sum, row-min of valid over +-r, over +-r*span)
//   o_plus   = (normal * derivative's + half (spread span px), row-min of valid over +-1)
//   o_minus  = normal * derivative's - half                    (crease along x)
//   o_smooth = normal * smoothing                              (crease along y)
uniform sampler2D u_surface;  // normal xyz, valid
uniform sampler2D u_depth;    // 1/z, z, ids
uniform int u_r;              // kernel radius (1 or 2)
uniform int u_span;           // crease_span_px
uniform float u_second[5];
uniform float u_smooth_n[5];
uniform float u_smooth[5];
uniform float u_plus[33];     // 2 r span + 1 taps
uniform float u_minus[33];
uniform int u_do_depth, u_do_normal;
layout(location = 0) out vec4 o_depth;
layout(location = 1) out vec4 o_plus;
layout(location = 2) out vec4 o_minus;
layout(location = 3) out vec4 o_smooth;

ivec2 at(ivec2 p, int dx, ivec2 size) { return ivec2(clamp(p.x + dx, 0, size.x - 1), p.y); }

void main() {
  ivec2 size = textureSize(u_surface, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 d = vec4(0.0, 0.0, 1.0, 1.0);
  vec3 plus = vec3(0.0), minus = vec3(0.0), across = vec3(0.0);
  float near1 = min(texelFetch(u_surface, at(p, -1, size), 0).a, texelFetch(u_surface, at(p, 1, size), 0).a);
  near1 = min(near1, texelFetch(u_surface, p, 0).a);
  for (int i = -u_r; i <= u_r; ++i) {
    ivec2 q = at(p, i, size);
    if (u_do_depth == 1) {
      float inv = texelFetch(u_depth, q, 0).r;
      if (u_second[i + u_r] != 0.0) d.x += u_second[i + u_r] * inv;
      d.y += u_smooth_n[i + u_r] * inv;
    }
    vec4 s = texelFetch(u_surface, q, 0);
    d.z = min(d.z, s.a);
    if (u_do_normal == 1) across += u_smooth[i + u_r] * s.rgb;
  }
  if (u_do_normal == 1) {
    int rs = u_r * u_span;
    for (int i = -rs; i <= rs; ++i) {
      float wp = u_plus[i + rs], wm = u_minus[i + rs];
      vec4 s = texelFetch(u_surface, at(p, i, size), 0);
      d.w = min(d.w, s.a);
      if (wp != 0.0) plus += wp * s.rgb;
      if (wm != 0.0) minus += wm * s.rgb;
    }
  }
  o_depth = d;
  o_plus = vec4(plus, near1);
  o_minus = vec4(minus, 0.0);
  o_smooth = vec4(across, 0.0);
}
