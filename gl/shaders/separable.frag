#version 330 core
// One 1D pass of a separable correlation, replicate border (clamped integer texel
// coordinates == GL_CLAMP_TO_EDGE). Tap i multiplies the texel at offset i - radius
// along u_dir; texel row 0 is Plane row 0, so +y runs down the plane. The weights come
// from filters::kernel_weights through u_taps: none is written here.
uniform sampler2D u_src;
uniform int u_count;             // number of taps, odd, <= 63
uniform float u_taps[63];        // correlation weights
uniform ivec2 u_dir;             // (1, 0) along x, (0, 1) along y
uniform float u_divisor;         // 1, or the kernel's step_response (normalize)
out vec4 o_value;

void main() {
  ivec2 size = textureSize(u_src, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  int r = u_count / 2;
  vec4 acc = vec4(0.0);
  for (int i = 0; i < u_count; ++i) {
    ivec2 q = clamp(p + (i - r) * u_dir, ivec2(0), size - ivec2(1));
    acc += u_taps[i] * texelFetch(u_src, q, 0);
  }
  o_value = acc / u_divisor;
}
