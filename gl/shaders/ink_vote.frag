#version 330 core
// ink pass 4b: silhouette and border pixels take the type most of the silhouette and border
// pixels within kInkVoteRadius carry (ink_vote_border, filters/shaders/ink_rules.glsl), read from
// pass 4's types as they were (the CPU's vote_borders). Other types and the overflow bits pass
// through. Run only when both types are drawn (u_vote), as on the CPU.
uniform sampler2D u_class;  // .r = edge type 0..5 + 8 x overflow bits
uniform int u_vote;
out vec4 o_value;

int type_at(ivec2 q) { return int(texelFetch(u_class, q, 0).r + 0.5) & 7; }

void main() {
  ivec2 size = textureSize(u_class, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 v = texelFetch(u_class, p, 0);
  int code = int(v.r + 0.5);
  int t = code & 7;
  if (u_vote != 0 && (t == 1 || t == 2)) {
    int ns = 0;
    int nb = 0;
    for (int dy = -kInkVoteRadius; dy <= kInkVoteRadius; ++dy) {
      for (int dx = -kInkVoteRadius; dx <= kInkVoteRadius; ++dx) {
        ivec2 q = p + ivec2(dx, dy);
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        int tq = type_at(q);
        if (tq == 1) ns += 1;
        if (tq == 2) nb += 1;
      }
    }
    code = code - t + (ink_vote_border(ns, nb) ? 2 : 1);
  }
  o_value = vec4(float(code), v.gba);
}
