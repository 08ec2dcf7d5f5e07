#version 330 core
// ink pass 3: the column (y) half of the separable filters, then the per-pixel tests that need
// the filtered values at this pixel only:
//   dxx, dyy  D2(1/z) along x and y (second x smoothing/sum, smoothing/sum x second)
//   bits      1 footprint(r)   (erode_box(valid, r): every pixel of the (2r+1)^2 box is surface)
//             2 crease band x  (footprint(r span), A.B < cos(crease) |A| |B|, A, B = + and - halves)
//             4 crease band y
//             8 the depth filter gave a non-finite value here (detect_ink fails: overflow)
//            16 the normal filter gave a non-finite value here
//            32 every pixel of the 3x3 box (inside the image) is surface: no background 8-neighbour
// The crease band is ink_crease_band (filters/shaders/ink_rules.glsl) in double where the context
// has doubles, as on the CPU; without, the same test in float on A and B scaled by a power of two
// (float has no room for |A|^2 |B|^2 of long normals).
uniform sampler2D u_x_depth;   // pass 2 outputs
uniform sampler2D u_x_plus;
uniform sampler2D u_x_minus;
uniform sampler2D u_x_smooth;
uniform int u_r, u_span;
uniform float u_second[5];
uniform float u_smooth_n[5];
uniform float u_smooth[5];
uniform float u_plus[33];
uniform float u_minus[33];
uniform float u_cos;           // cos(crease_deg) (float path)
#ifdef INK_HAVE_DOUBLE
uniform double u_cos2_d;       // cos(crease_deg)^2, as the CPU computes it
#endif
uniform int u_do_depth, u_do_normal;
out vec4 o_value;

ivec2 at(ivec2 p, int dy, ivec2 size) { return ivec2(p.x, clamp(p.y + dy, 0, size.y - 1)); }

bool finite3(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

#ifdef INK_HAVE_DOUBLE
bool crease_between(vec3 a, vec3 b) {
  return ink_crease_band(INK_REAL(a.x), INK_REAL(a.y), INK_REAL(a.z), INK_REAL(b.x), INK_REAL(b.y), INK_REAL(b.z),
                         u_cos2_d, u_cos >= 0.0);
}
#else
bool crease_between(vec3 a, vec3 b) { return ink_crease_band_float(a, b, u_cos); }
#endif

void main() {
  ivec2 size = textureSize(u_x_depth, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  float dxx = 0.0, dyy = 0.0, fp_r = 1.0, fp_rs = 1.0;
  vec3 ax = vec3(0.0), bx = vec3(0.0), ay = vec3(0.0), by = vec3(0.0);
  for (int j = -u_r; j <= u_r; ++j) {
    ivec2 q = at(p, j, size);
    vec4 d = texelFetch(u_x_depth, q, 0);
    if (u_do_depth == 1) {
      dxx += u_smooth_n[j + u_r] * d.x;
      if (u_second[j + u_r] != 0.0) dyy += u_second[j + u_r] * d.y;
    }
    fp_r = min(fp_r, d.z);
    if (u_do_normal == 1) {
      ax += u_smooth[j + u_r] * texelFetch(u_x_plus, q, 0).rgb;
      bx += u_smooth[j + u_r] * texelFetch(u_x_minus, q, 0).rgb;
    }
  }
  if (u_do_normal == 1) {
    int rs = u_r * u_span;
    for (int j = -rs; j <= rs; ++j) {
      ivec2 q = at(p, j, size);
      fp_rs = min(fp_rs, texelFetch(u_x_depth, q, 0).w);
      float wp = u_plus[j + rs], wm = u_minus[j + rs];
      if (wp == 0.0 && wm == 0.0) continue;
      vec3 s = texelFetch(u_x_smooth, q, 0).rgb;
      if (wp != 0.0) ay += wp * s;
      if (wm != 0.0) by += wm * s;
    }
  }
  float box1 = min(texelFetch(u_x_plus, at(p, -1, size), 0).a, texelFetch(u_x_plus, at(p, 1, size), 0).a);
  box1 = min(box1, texelFetch(u_x_plus, p, 0).a);
  float bits = (fp_r > 0.5 ? 1.0 : 0.0) + (box1 > 0.5 ? 32.0 : 0.0);
  bool depth_ok = finite3(vec3(dxx, dyy, 0.0));
  bool normal_ok = finite3(ax) && finite3(bx) && finite3(ay) && finite3(by);
  if (!depth_ok) {
    bits += 8.0;
    dxx = 0.0;
    dyy = 0.0;
  }
  if (!normal_ok) bits += 16.0;
  if (u_do_normal == 1 && normal_ok && fp_rs > 0.5) {
    if (crease_between(ax, bx)) bits += 2.0;
    if (crease_between(ay, by)) bits += 4.0;
  }
  o_value = vec4(dxx, dyy, bits, 0.0);
}
