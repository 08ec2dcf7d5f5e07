#version 330 core
// ink pass 6: the row half of the distance transform and the coverage of each type's stroke,
// ink_coverage(w, d) (filters/shaders/ink_rules.glsl). Constant width: d is the exact
// Euclidean distance to the nearest line pixel. Depth-scaled width: w is the width of that
// nearest pixel, ink_scaled_width; of equally near pixels in different columns the widest wins,
// in one column the upper one (the CPU's chamfer labels break such ties in their scan order, so
// these pixels may differ).
//   o_s123 = (styled types 1..3, 0);  o_s45 = (styled types 4, 5, coverage = max of the five, 0)
// (no value in alpha: glReadPixels in a core profile reads R, G or B alone, never A)
uniform sampler2D u_dy14;   // pass 5
uniform sampler2D u_dy5;
uniform sampler2D u_depth;  // .g = z
uniform int u_radius;
uniform float u_width;      // width_px
uniform float u_ref_depth;  // width_ref_depth (> 0 with a depth plane: scaled)
uniform int u_scaled;
layout(location = 0) out vec4 o_s123;
layout(location = 1) out vec4 o_s45;

const float kNone = 65536.0;

float width_at(ivec2 q) { return ink_scaled_width(u_width, u_ref_depth, texelFetch(u_depth, q, 0).g); }

// One type's candidate at column offset i (local arrays are avoided: softpipe mis-executes
// their dynamic indexing).
void consider(float dy, int i, int x, int y, inout float best, inout float width) {
  if (dy == kNone) return;
  float d2 = float(i * i) + dy * dy;
  if (d2 < best) {
    best = d2;
    if (u_scaled == 1) width = width_at(ivec2(x, y + int(dy)));
  } else if (d2 == best && u_scaled == 1) {
    width = max(width, width_at(ivec2(x, y + int(dy))));  // equally near: the widest stroke
  }
}

float coverage_of(float best, float width) {
  return best < 1e30 ? ink_coverage(width, sqrt(best)) : 0.0;
}

// Constant width: only the nearest squared distance matters, so the four types of u_dy14 are
// one vec4 min per column (the same values as consider(): min of i^2 + dy^2 over the columns).
void nearest_constant(ivec2 p, ivec2 size, inout vec4 b14, inout float b5) {
  for (int i = -u_radius; i <= u_radius; ++i) {
    int x = p.x + i;
    if (x < 0 || x >= size.x) continue;
    vec4 a = texelFetch(u_dy14, ivec2(x, p.y), 0);
    float a5 = texelFetch(u_dy5, ivec2(x, p.y), 0).r;
    float fi = float(i * i);
    b14 = min(b14, mix(vec4(fi) + a * a, vec4(1e30), equal(a, vec4(kNone))));
    b5 = min(b5, a5 == kNone ? 1e30 : fi + a5 * a5);
  }
}

void main() {
  ivec2 size = textureSize(u_dy14, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 b14 = vec4(1e30), w14 = vec4(u_width);
  float b5 = 1e30, w5 = u_width;
  if (u_scaled == 1) {
    for (int i = -u_radius; i <= u_radius; ++i) {
      int x = p.x + i;
      if (x < 0 || x >= size.x) continue;
      vec4 a = texelFetch(u_dy14, ivec2(x, p.y), 0);
      consider(a.x, i, x, p.y, b14.x, w14.x);
      consider(a.y, i, x, p.y, b14.y, w14.y);
      consider(a.z, i, x, p.y, b14.z, w14.z);
      consider(a.w, i, x, p.y, b14.w, w14.w);
      consider(texelFetch(u_dy5, ivec2(x, p.y), 0).r, i, x, p.y, b5, w5);
    }
  } else {
    nearest_constant(p, size, b14, b5);
  }
  vec4 s14 = vec4(coverage_of(b14.x, w14.x), coverage_of(b14.y, w14.y), coverage_of(b14.z, w14.z),
                  coverage_of(b14.w, w14.w));
  float s5 = coverage_of(b5, w5);
  o_s123 = vec4(s14.xyz, 0.0);
  o_s45 = vec4(s14.w, s5, max(max(max(s14.x, s14.y), max(s14.z, s14.w)), s5), 0.0);
}
