#version 330 core
// ink pass 5: the column half of an exact, bounded Euclidean distance transform, per edge type:
// the signed row offset of the nearest line pixel of that type in this column within +-R rows
// (65536 = none). Pixels outside the image are not line pixels (no clamping here). With the
// row pass (ink_stroke_h.frag), d^2 = min over columns i of (i^2 + dy_i^2): exact for every
// pixel nearer than R to a line, which is all a stroke of width w <= 2R - 1 can cover.
uniform sampler2D u_class;  // .r = edge type 0..5 + 8 x overflow bits
uniform int u_radius;       // R
layout(location = 0) out vec4 o_dy14;  // types 1..4
layout(location = 1) out vec4 o_dy5;

const float kNone = 65536.0;

// Local arrays are avoided: softpipe mis-executes their dynamic indexing (all strokes read 0).
void take(inout float best, float j) {
  if (abs(j) < abs(best)) best = j;
}

void main() {
  ivec2 size = textureSize(u_class, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 b14 = vec4(kNone);
  float b5 = kNone;
  for (int j = -u_radius; j <= u_radius; ++j) {
    int y = p.y + j;
    if (y < 0 || y >= size.y) continue;
    int t = int(texelFetch(u_class, ivec2(p.x, y), 0).r + 0.5) & 7;
    float fj = float(j);
    if (t == 1) take(b14.x, fj);
    else if (t == 2) take(b14.y, fj);
    else if (t == 3) take(b14.z, fj);
    else if (t == 4) take(b14.w, fj);
    else if (t == 5) take(b5, fj);
  }
  o_dy14 = b14;
  o_dy5 = vec4(b5, 0.0, 0.0, 0.0);
}
