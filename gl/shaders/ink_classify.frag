#version 330 core
// ink pass 4: one edge type per pixel (0 none, 1 silhouette, 2 border, 3 crease, 4 material,
// 5 object: the first that fires, detect_ink's priority). The rules and their constants are
// filters/shaders/ink_rules.glsl (inserted after the #version line, as for every ink pass);
// this pass fetches their inputs:
//  silhouette  valid pixel with an invalid 8-neighbour inside the image (bit 32 of pass 3), or a
//              depth jump kept along x or y (ink_depth_kept; footprint = bit 1 of pass 3)
//  border      a silhouette whose object continues behind it on a 4-neighbour across the jump
//              (not merely farther along a receding face: ink_continues_behind) and whose
//              surface faces the camera; or, next to the background, a plane that ends
//              (ink_rim_depth_flat, ink_rim_normal_flat, grazing)
//  crease      in the band of pass 3 and on the adjacent pair where the turn peaks (both pixels),
//              on one surface: no depth jump or outline within the crease footprint, no other
//              object beside it (ink_crease_on_one_surface)
//  ids         a valid 4-neighbour with another id; the nearer pixel carries the line; a material
//              line only inside one object (ink_material_within_object)
// Where the context offers doubles (llvmpipe, desktop GPUs) the border and crease rules run in
// double as on the CPU, bit for bit on IEEE hardware: the crease peaks are often decided between
// turns of 1e-16 (normals one float ulp apart), which no float formula reproduces. Without, the
// turn is ink_turn_float, accurate to ~1e-7 relative.
// o_value.r = type + 8 x (overflow bits of pass 3 >> 3): one channel to read back.
uniform sampler2D u_surface;  // normal xyz, valid
uniform sampler2D u_depth;    // 1/z, z, object id, material id
uniform sampler2D u_y;        // dxx, dyy, bits
uniform int u_r;
uniform int u_span;          // crease_span_px
uniform float u_depth_rel;
uniform int u_sil_or_border, u_silhouette, u_border_ok, u_crease, u_material, u_object, u_has_depth;
uniform float u_facing;
#ifdef INK_HAVE_DOUBLE
uniform dvec4 u_camera_d;     // fx, fy, cx, cy (pixels, rows from the top), as the CPU has them
#define INK_CAMERA u_camera_d
#else
uniform vec4 u_camera;
#define INK_CAMERA u_camera
#endif
uniform int u_flip_rows;      // 1: texel row 0 is the image's bottom row
out vec4 o_value;

#define g_size textureSize(u_surface, 0)  // (a global assigned in main() reads as uninitialised to the compiler)

bool inside(ivec2 q) { return all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, g_size)); }
bool valid_at(ivec2 q) { return texelFetch(u_surface, q, 0).a > 0.5; }
float inv_clamped(ivec2 q) { return texelFetch(u_depth, clamp(q, ivec2(0), g_size - 1), 0).r; }
int bits_at(ivec2 q) { return int(texelFetch(u_y, q, 0).z + 0.5); }

// --- depth jumps ---------------------------------------------------------------------------
float d2_at(ivec2 q, int axis) {
  vec4 y = texelFetch(u_y, q, 0);
  return axis == 0 ? y.x : y.y;
}

bool near_side(ivec2 q, int axis) {
  int pos = axis == 0 ? q.x : q.y, len = axis == 0 ? g_size.x : g_size.y;
  return ink_near_side((bits_at(q) & 1) != 0, pos, len, u_r, d2_at(q, axis), texelFetch(u_depth, q, 0).r);
}

float central(ivec2 q, ivec2 dir) { return ink_central(inv_clamped(q + dir), inv_clamped(q - dir)); }

bool kept(ivec2 p, int axis) {
  ivec2 dir = axis == 0 ? ivec2(1, 0) : ivec2(0, 1);
  bool near = near_side(p, axis);
  if (!near) return false;
  bool before_near = inside(p - dir) && near_side(p - dir, axis);
  bool after_near = inside(p + dir) && near_side(p + dir, axis);
  return ink_depth_kept(near, d2_at(p, axis), texelFetch(u_depth, p, 0).r, u_depth_rel, central(p, dir),
                        before_near, before_near ? central(p - dir, dir) : 0.0,
                        after_near, after_near ? central(p + dir, dir) : 0.0);
}

// A silhouette before borders are told apart: an outline (a background 8-neighbour) or a kept
// depth jump. The CPU's jump mask.
bool jump_at(ivec2 q) { return valid_at(q) && ((bits_at(q) & 32) == 0 || kept(q, 0) || kept(q, 1)); }

bool jump_within(ivec2 p, int r) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (inside(p + ivec2(dx, dy)) && jump_at(p + ivec2(dx, dy))) return true;
  return false;
}

// A valid 4-neighbour with another object id (ids absent: all 0, never).
bool beside_other_object(ivec2 p) {
  float id = texelFetch(u_depth, p, 0).z;
  ivec2 offs[4] = ivec2[4](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
  for (int k = 0; k < 4; ++k) {
    ivec2 q = p + offs[k];
    if (inside(q) && ink_ids_differ(1, valid_at(q) ? 1 : 0, id, texelFetch(u_depth, q, 0).z) == 1) return true;
  }
  return false;
}

// --- border --------------------------------------------------------------------------------
// A pixel on the image, valid and of object `id` (its depth in z).
bool same_object_at(ivec2 q, float id, out float z) {
  z = 0.0;
  if (!inside(q) || !valid_at(q)) return false;
  vec4 e = texelFetch(u_depth, q, 0);
  z = e.y;
  return e.z == id;
}

bool is_border(ivec2 p) {
  vec4 d = texelFetch(u_depth, p, 0);
  bool behind = false;
  ivec2 offs[4] = ivec2[4](ivec2(-1, 0), ivec2(1, 0), ivec2(0, -1), ivec2(0, 1));
  for (int k = 0; k < 4 && !behind; ++k) {
    float zj, z_before, z_beyond;
    if (!same_object_at(p + offs[k], d.z, zj)) continue;
    bool before_same = same_object_at(p - offs[k], d.z, z_before);
    bool beyond_same = same_object_at(p + 2 * offs[k], d.z, z_beyond);
    behind = ink_continues_behind(d.z, d.y, d.z, zj, before_same, z_before, beyond_same, z_beyond);
  }
  int row = u_flip_rows == 1 ? g_size.y - 1 - p.y : p.y;
  vec3 n = texelFetch(u_surface, p, 0).rgb;
  INK_REAL vx = ink_view_ray_x(p.x, INK_CAMERA.z, INK_CAMERA.x), vy = ink_view_ray_y(row, INK_CAMERA.w, INK_CAMERA.y);
  if (behind) return ink_faces_camera(INK_REAL(n.x), INK_REAL(n.y), INK_REAL(n.z), vx, vy, INK_D(-1.0), u_facing);
  // A plane's rim: a background 4-neighbour, three same-object pixels inward, flat.
  for (int k = 0; k < 4; ++k) {
    ivec2 q = p + offs[k];
    float z1, z2, z3;
    if (!inside(q) || valid_at(q)) continue;
    if (!same_object_at(p - offs[k], d.z, z1) || !same_object_at(p - 2 * offs[k], d.z, z2) ||
        !same_object_at(p - 3 * offs[k], d.z, z3))
      continue;
    vec3 nc = texelFetch(u_surface, p - 3 * offs[k], 0).rgb;
    if (ink_rim_depth_flat(d.y, z1, z2, z3) &&
        ink_rim_normal_flat(INK_REAL(n.x), INK_REAL(n.y), INK_REAL(n.z), INK_REAL(nc.x), INK_REAL(nc.y), INK_REAL(nc.z)) &&
        !ink_faces_camera(INK_REAL(n.x), INK_REAL(n.y), INK_REAL(n.z), vx, vy, INK_D(-1.0), kInkRimMaxFacing))
      return true;
  }
  return false;
}

// --- creases -------------------------------------------------------------------------------
// 1 - cos of the angle between the normals of q and q + dir (0 off the image or the surface).
#ifdef INK_HAVE_DOUBLE
INK_REAL turn(ivec2 q, ivec2 dir) {
  ivec2 q1 = q + dir;
  if (!inside(q) || !inside(q1)) return 0.0lf;
  vec4 sa = texelFetch(u_surface, q, 0), sb = texelFetch(u_surface, q1, 0);
  if (sa.a < 0.5 || sb.a < 0.5) return 0.0lf;
  return ink_turn(INK_REAL(sa.r), INK_REAL(sa.g), INK_REAL(sa.b), INK_REAL(sb.r), INK_REAL(sb.g), INK_REAL(sb.b));
}
#else
float turn(ivec2 q, ivec2 dir) {
  ivec2 q1 = q + dir;
  if (!inside(q) || !inside(q1)) return 0.0;
  vec4 sa = texelFetch(u_surface, q, 0), sb = texelFetch(u_surface, q1, 0);
  if (sa.a < 0.5 || sb.a < 0.5) return 0.0;
  return ink_turn_float(sa.rgb, sb.rgb);
}
#endif

bool peak(ivec2 q, ivec2 dir) { return ink_turn_peaks(turn(q, dir), turn(q - dir, dir), turn(q + dir, dir)); }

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
    int first_nearer = u_has_depth == 0 ? 1 : (k < 2 ? ink_first_is_nearer(d.y, e.y) : ink_first_is_nearer(e.y, d.y));
    bool mine = k < 2 ? first_nearer == 1 : first_nearer == 0;
    if (mine) hit = bvec2(hit.x || ink_ids_differ(1, 1, d.w, e.w) == 1, hit.y || ink_ids_differ(1, 1, d.z, e.z) == 1);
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
    else if (u_crease == 1 && is_crease(p, bits) &&
             ink_crease_on_one_surface(u_sil_or_border == 1 && jump_within(p, ink_crease_clear_px(u_r, u_span)),
                                       beside_other_object(p)))
      type = 3.0;
    else if (u_material == 1 || u_object == 1) {
      bvec2 ids = id_lines(p);
      if (u_material == 1 && ids.x && ink_material_within_object(beside_other_object(p))) type = 4.0;
      else if (u_object == 1 && ids.y) type = 5.0;
    }
  }
  o_value = vec4(type + 8.0 * float((bits >> 3) & 3), 0.0, 0.0, 0.0);
}
