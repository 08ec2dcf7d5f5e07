#version 330 core
// The graph's `over` on the GPU: compositor::over's arithmetic per texel, fg + bg (1 - fg.a)
// clamped to +-FLT_MAX (finite inputs never become Inf). A driver may fuse the multiply-add:
// results then differ from the CPU's by at most an ulp. A texel with a non-finite channel (a
// pass's fragment that its read-back would have cleared) is transparent black, as there.
uniform sampler2D u_fg;
uniform sampler2D u_bg;
out vec4 o_value;

const float kMax = 3.402823466e38;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 f = texelFetch(u_fg, p, 0);
  vec4 b = texelFetch(u_bg, p, 0);
  if (any(isnan(f)) || any(isinf(f))) f = vec4(0.0);
  if (any(isnan(b)) || any(isinf(b))) b = vec4(0.0);
  o_value = clamp(f + b * (1.0 - f.a), -kMax, kMax);
}
