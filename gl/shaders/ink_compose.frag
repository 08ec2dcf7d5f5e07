#version 330 core
// ink pass 7 (texture output only): the host's ink texture.
//  image:    the ink_lines node's image: each type's colour premultiplied by its coverage,
//            stacked with `over` from the lowest priority (object) to the highest (silhouette)
//  coverage: the coverage (max of the styled types) in every channel
uniform sampler2D u_s123;  // styled types 1..3
uniform sampler2D u_s45;   // styled types 4, 5, coverage
uniform int u_mode;           // 0 image, 1 coverage
uniform vec3 u_colors[5];     // linear RGB per type, silhouette first
out vec4 o_value;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 a = texelFetch(u_s123, p, 0);
  vec4 b = texelFetch(u_s45, p, 0);
  if (u_mode == 1) {
    o_value = vec4(b.b);
    return;
  }
  // Constant indices only (softpipe mis-executes dynamically indexed local arrays).
  vec4 image = vec4(u_colors[4] * b.g, b.g);
  image = vec4(u_colors[3] * b.r, b.r) + image * (1.0 - b.r);
  image = vec4(u_colors[2] * a.b, a.b) + image * (1.0 - a.b);
  image = vec4(u_colors[1] * a.g, a.g) + image * (1.0 - a.g);
  image = vec4(u_colors[0] * a.r, a.r) + image * (1.0 - a.r);
  o_value = image;
}
