#version 330 core
// Where the context offers doubles (llvmpipe, desktop GPUs), the crease turn is computed as the
// CPU computes it, 1 - A.B / sqrt(|A|^2 |B|^2) in double, bit for bit on IEEE hardware: its
// peaks are often decided between turns of 1e-16 (normals one float ulp apart), which no float
// formula reproduces. Without (softpipe) a float formula accurate to ~1e-7 relative is used.
#ifdef GL_ARB_gpu_shader_fp64
#extension GL_ARB_gpu_shader_fp64 : enable
#define INK_REAL double
#else
#define INK_REAL float
#endif
// ink pass 4: one edge type per pixel (0 none, 1 silhouette, 2 border, 3 crease, 4 material,
// 5 object: the first that fires, detect_ink's priority), with the rules of filters/src:
//  silhouette  valid pixel with an invalid 8-neighbour inside the image (bit 32 of pass 3), or a
//              kept depth jump:
//              near side (footprint, 1/z > 0, >= r px from the image edge along the axis,
//              D2 < -1e-3 / z), D2 < -depth_rel / z, and no near-side neighbour along the axis
//              with a central difference |1/z(+1) - 1/z(-1)| above 1.01 x this pixel's
//  border      a silhouette whose object continues behind it (same id on a 4-neighbour farther
//              than z * 1.0001) and whose surface faces the camera (|N.V| >= facing)
//  crease      in the band of pass 3 and on the adjacent pair where the turn 1 - cos between
//              neighbouring normals peaks (both pixels of that pair)
//  ids         a valid 4-neighbour with another id; the nearer pixel (z <= the other's; the
//              left / upper one of the pair without depth) carries the line
// o_value.r = type + 8 x (overflow bits of pass 3 >> 3): one channel to read back.
uniform sampler2D u_surface;  // normal xyz, valid
uniform sampler2D u_depth;    // 1/z, z, object id, material id
uniform sampler2D u_y;        // dxx, dyy, bits
uniform int u_r;
uniform float u_depth_rel;
uniform int u_sil_or_border, u_silhouette, u_border_ok, u_crease, u_material, u_object, u_has_depth;
uniform float u_facing;
uniform vec4 u_camera;        // fx, fy, cx, cy (pixels, rows from the top)
uniform int u_flip_rows;      // 1: texel row 0 is the image's bottom row
out vec4 o_value;

#define g_size textureSize(u_surface, 0)  // (a global assigned in main() reads as uninitialised to the compiler)

bool inside(ivec2 q) { return all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, g_size)); }
bool valid_at(ivec2 q) { return texelFetch(u_surface, q, 0).a > 0.5; }
float inv_clamped(ivec2 q) { return texelFetch(u_depth, clamp(q, ivec2(0), g_size - 1), 0).r; }
int bits_at(ivec2 q) { return int(texelFetch(u_y, q, 0).z + 0.5); }

// --- depth jumps ---------------------------------------------------------------------------
bool near_side(ivec2 q, int axis) {
  vec4 y = texelFetch(u_y, q, 0);
  float inv = texelFetch(u_depth, q, 0).r;
  int pos = axis == 0 ? q.x : q.y, len = axis == 0 ? g_size.x : g_size.y;
  float d2 = axis == 0 ? y.x : y.y;
  return (int(y.z + 0.5) & 1) != 0 && inv > 0.0 && pos >= u_r && pos < len - u_r && d2 < -1e-3 * inv;
}

float central(ivec2 q, ivec2 dir) { return abs(inv_clamped(q + dir) - inv_clamped(q - dir)); }

bool kept(ivec2 p, int axis) {
  ivec2 dir = axis == 0 ? ivec2(1, 0) : ivec2(0, 1);
  if (!near_side(p, axis)) return false;
  vec4 y = texelFetch(u_y, p, 0);
  float d2 = axis == 0 ? y.x : y.y;
  if (!(d2 < -u_depth_rel * texelFetch(u_depth, p, 0).r)) return false;
  float mine = central(p, dir) * 1.01;
  for (int s = -1; s <= 1; s += 2) {
    ivec2 q = p + s * dir;
    if (inside(q) && near_side(q, axis) && central(q, dir) > mine) return false;
  }
  return true;
}

// --- border --------------------------------------------------------------------------------
bool is_border(ivec2 p) {
  vec4 d = texelFetch(u_depth, p, 0);
  bool behind = false;
  ivec2 offs[4] = ivec2[4](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
  for (int k = 0; k < 4; ++k) {
    ivec2 q = p + offs[k];
    if (!inside(q)) continue;
    vec4 e = texelFetch(u_depth, q, 0);
    if (e.z == d.z && e.y > d.y * 1.0001) behind = true;
  }
  if (!behind) return false;
  float row = u_flip_rows == 1 ? float(g_size.y - 1 - p.y) : float(p.y);
  vec3 v = vec3((float(p.x) + 0.5 - u_camera.z) / u_camera.x, -(row + 0.5 - u_camera.w) / u_camera.y, -1.0);
  vec3 n = texelFetch(u_surface, p, 0).rgb;
  float len_n = length(n);
  if (!(len_n > 0.0)) return false;
  return abs(dot(n, v)) / (len_n * length(v)) >= u_facing;
}

// --- creases -------------------------------------------------------------------------------
// 2^-k for a largest component of exponent k (exact, from the bits: GLSL 330 has no ldexp), so
// that scaling a normal cannot turn it by a rounding (float path).
float pow2_scale(vec3 v) {
  vec3 m3 = abs(v);
  float m = max(m3.x, max(m3.y, m3.z));
  int e = (floatBitsToInt(m) >> 23) & 255;
  return e == 0 ? 1.0 : intBitsToFloat(clamp(254 - e, 1, 254) << 23);
}

// 1 - cos of the angle between the normals of q and q + dir (0 off the image or the surface).
#ifdef GL_ARB_gpu_shader_fp64
INK_REAL turn(ivec2 q, ivec2 dir) {
  ivec2 q1 = q + dir;
  if (!inside(q) || !inside(q1)) return 0.0lf;
  vec4 sa = texelFetch(u_surface, q, 0), sb = texelFetch(u_surface, q1, 0);
  if (sa.a < 0.5 || sb.a < 0.5) return 0.0lf;
  dvec3 a = dvec3(sa.rgb), b = dvec3(sb.rgb);
  // Summed left to right like normal_edges.cpp (products of floats are exact in double).
  double d = a.x * b.x + a.y * b.y + a.z * b.z;
  double la = a.x * a.x + a.y * a.y + a.z * a.z;
  double lb = b.x * b.x + b.y * b.y + b.z * b.z;
  double t = la > 0.0 && lb > 0.0 ? 1.0lf - d / sqrt(la * lb) : 0.0lf;
  return t > 1e-12lf ? t : 0.0lf;  // kTurnNoise of normal_edges.cpp: rounding is no turn
}
#else
// In float 1 - cos cancels for small angles, so nearly parallel normals use sin^2 / (1 + cos)
// with sin from |a x (a - b)| (a - b is exact for close vectors): relative accuracy ~1e-7 down
// to turns of 1e-15. Equal normals give exactly 0.
float turn(ivec2 q, ivec2 dir) {
  ivec2 q1 = q + dir;
  if (!inside(q) || !inside(q1)) return 0.0;
  vec4 sa = texelFetch(u_surface, q, 0), sb = texelFetch(u_surface, q1, 0);
  if (sa.a < 0.5 || sb.a < 0.5) return 0.0;
  vec3 a = sa.rgb * pow2_scale(sa.rgb), b = sb.rgb * pow2_scale(sb.rgb);
  float la = dot(a, a), lb = dot(b, b);
  if (!(la > 0.0 && lb > 0.0)) return 0.0;
  float c = dot(a, b) / (sqrt(la) * sqrt(lb));
  if (c < 0.5) return 1.0 - c;
  vec3 x = cross(a, a - b);
  float t = dot(x, x) / (la * lb) / (1.0 + c);
  return t > 1e-12 ? t : 0.0;  // kTurnNoise of normal_edges.cpp: rounding is no turn
}
#endif

bool peak(ivec2 q, ivec2 dir) {
  INK_REAL t = turn(q, dir);
  return t > 0.0 && t >= turn(q - dir, dir) && t >= turn(q + dir, dir);
}

bool is_crease(ivec2 p, int bits) {
  for (int axis = 0; axis < 2; ++axis) {
    if ((bits & (axis == 0 ? 2 : 4)) == 0) continue;
    ivec2 dir = axis == 0 ? ivec2(1, 0) : ivec2(0, 1);
    if (peak(p, dir) || peak(p - dir, dir)) return true;
  }
  return false;
}

// --- ids -----------------------------------------------------------------------------------
// (material, object): a valid 4-neighbour with another id; the nearer pixel of the pair marks.
bvec2 id_lines(ivec2 p) {
  vec4 d = texelFetch(u_depth, p, 0);
  bvec2 hit = bvec2(false);
  ivec2 offs[4] = ivec2[4](ivec2(1, 0), ivec2(0, 1), ivec2(-1, 0), ivec2(0, -1));
  for (int k = 0; k < 4; ++k) {
    ivec2 q = p + offs[k];
    if (!inside(q) || !valid_at(q)) continue;
    vec4 e = texelFetch(u_depth, q, 0);
    // k < 2: p is the first pixel of the pair (i in id_changes), else q is.
    bool mine = k < 2 ? (u_has_depth == 0 || d.y <= e.y) : (u_has_depth == 1 && !(e.y <= d.y));
    if (mine) hit = bvec2(hit.x || e.w != d.w, hit.y || e.z != d.z);
  }
  return hit;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int bits = bits_at(p);
  float type = 0.0;
  if (valid_at(p)) {
    bool sil = false, border = false;
    if (u_sil_or_border == 1) {
      // Bit 32 of pass 3: the 3x3 box is all surface (outside the image does not count).
      sil = (bits & 32) == 0 || kept(p, 0) || kept(p, 1);
      if (sil && u_border_ok == 1 && is_border(p)) {
        border = true;
        sil = false;
      }
      if (u_silhouette == 0) sil = false;
    }
    if (sil) type = 1.0;
    else if (border) type = 2.0;
    else if (u_crease == 1 && is_crease(p, bits)) type = 3.0;
    else if (u_material == 1 || u_object == 1) {
      bvec2 ids = id_lines(p);
      if (u_material == 1 && ids.x) type = 4.0;
      else if (u_object == 1 && ids.y) type = 5.0;
    }
  }
  o_value = vec4(type + 8.0 * float((bits >> 3) & 3), 0.0, 0.0, 0.0);
}
