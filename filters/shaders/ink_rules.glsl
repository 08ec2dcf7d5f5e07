// The per-pixel rules of the ink's edge types and their constants, written ONCE in the common
// subset of GLSL 330 and C++ (as toon/shaders/toon_shading.glsl): filters/src/ink_rules.h
// includes this file for the CPU classifiers, and every GLSL ink pass gets the same text right
// after its #version line. The backends only schedule: they fetch the values and call these.
// Scalars only (no swizzles, no vectors), so that the CPU's vectorised loops can inline them.
//   INK_REAL   double on the CPU and where GLSL has doubles (GL_ARB_gpu_shader_fp64), else float
//   INK_D(x)   a literal of type INK_REAL
//   INK_FN     inline (and always inlined) on the CPU, nothing in GLSL
#ifndef INK_FN
#ifdef GL_ARB_gpu_shader_fp64
#extension GL_ARB_gpu_shader_fp64 : enable
#define INK_HAVE_DOUBLE 1
#define INK_REAL double
#define INK_D(x) x##lf
#else
#define INK_GLSL_FLOAT 1
#define INK_REAL float
#define INK_D(x) x##f
#endif
#define INK_FN
#endif

// --- silhouette: depth jumps ------------------------------------------------------------------
// D2 is the kernel's second difference of 1/z (smoothed across), 0 on every plane; a pixel is
// on the near side of a jump along an axis when D2 < -kInkDepthKink / z: a 0.1 % kink, not
// merely D2 < 0, because on planes D2 is float rounding (~1e-7 relative) whose sign must not
// decide anything (mirroring or scaling the image would flip it).
const float kInkDepthKink = 1e-3f;
// Thinning: a near-side neighbour along the axis whose central difference |1/z(+1) - 1/z(-1)|
// is larger than this pixel's by this factor takes the line (a wide kernel reads a jump on two
// pixels); the margin keeps a rounding-level near-tie from deciding.
const float kInkThinMargin = 1.01f;

// Near side along an axis: inside the tested area (footprint valid, >= r px from the image edge
// along the axis, where the replicated border makes D2 of a plane non-zero) and past the kink.
INK_FN bool ink_near_side(bool footprint, int pos, int len, int r, float d2, float inv_z) {
  return footprint && inv_z > 0.0f && pos >= r && pos < len - r && d2 < -kInkDepthKink * inv_z;
}

// Past the user's threshold: -D2 / (1/z) > depth_rel.
INK_FN bool ink_past_threshold(float d2, float inv_z, float depth_rel) { return d2 < -depth_rel * inv_z; }

// |1/z(+1) - 1/z(-1)| along the axis.
INK_FN float ink_central(float inv_after, float inv_before) { return abs(inv_after - inv_before); }

// A near-side neighbour (inside the image) with this central difference takes the line.
INK_FN bool ink_thinned_by(bool neighbour_near, float neighbour_central, float own_central) {
  return neighbour_near && neighbour_central > own_central * kInkThinMargin;
}

// The jump is kept along an axis: near side, past the threshold, and neither neighbour along the
// axis takes it. The neighbour test does not depend on depth_rel, so raising the threshold can
// only remove pixels (monotonic).
INK_FN bool ink_depth_kept(bool near_side, float d2, float inv_z, float depth_rel, float own_central,
                           bool before_near, float before_central, bool after_near, float after_central) {
  return near_side && ink_past_threshold(d2, inv_z, depth_rel) &&
         !ink_thinned_by(before_near, before_central, own_central) &&
         !ink_thinned_by(after_near, after_central, own_central);
}

// --- border: a silhouette whose surface continues behind it -----------------------------------
// (or a plane's rim against the background: "a plane that ends" below, after the crease turn)
// A same-object 4-neighbour across a depth jump: farther than z * kInkBehindMargin, and its step
// away from this pixel more than kInkBehindOverSlope times the surface's own step there (to the
// pixel on this side of the pair, and from the neighbour to the next one beyond it, where those
// are the same object). A surface that recedes (a cube's side face beside its outline, a cone's
// flank) has farther neighbours along itself, one slope step away: they are not behind it.
// In image space that receding face looks the same as the inside of an open tube's far wall
// below its rim, whose back faces Cycles turns toward the viewer: such a rim stays a silhouette.
const float kInkBehindMargin = 1.0001f;
const float kInkBehindOverSlope = 2.0f;

INK_FN bool ink_continues_behind(float id, float z, float neighbour_id, float neighbour_z, bool before_same,
                                 float before_z, bool beyond_same, float beyond_z) {
  float slope = before_same ? abs(z - before_z) : 0.0f;
  float beyond = beyond_same ? abs(beyond_z - neighbour_z) : 0.0f;
  slope = beyond > slope ? beyond : slope;
  return neighbour_id == id && neighbour_z > z * kInkBehindMargin && neighbour_z - z > kInkBehindOverSlope * slope;
}

// The camera ray through pixel (x, row) (row 0 at the top), view space, -z forward.
INK_FN INK_REAL ink_view_ray_x(int x, INK_REAL cx, INK_REAL fx) { return (INK_REAL(x) + INK_D(0.5) - cx) / fx; }
INK_FN INK_REAL ink_view_ray_y(int row, INK_REAL cy, INK_REAL fy) { return -(INK_REAL(row) + INK_D(0.5) - cy) / fy; }

// |N.V| >= facing for the surface normal n and the ray v (any lengths; a zero normal does not
// face): a surface that ends (a tube's rim) faces the camera, a smooth contour turns away.
INK_FN bool ink_faces_camera(INK_REAL nx, INK_REAL ny, INK_REAL nz, INK_REAL vx, INK_REAL vy, INK_REAL vz,
                             float facing) {
  INK_REAL len_n = sqrt(nx * nx + ny * ny + nz * nz);
  INK_REAL len_v = sqrt(vx * vx + vy * vy + vz * vz);
  if (!(len_n > INK_D(0.0))) return false;
  return abs(nx * vx + ny * vy + nz * vz) / (len_n * len_v) >= INK_REAL(facing);
}

// --- crease: normals that turn ------------------------------------------------------------------
// The band: the normals A and B on either side of a pixel (the derivative kernel's halves) make
// an angle above the crease angle, A.B < cos |A| |B|, decided without the square root (the
// products of floats are exact in double): for cos >= 0 (acute) A.B < 0 or (A.B)^2 < cos^2 |A|^2
// |B|^2, else A.B < 0 and (A.B)^2 > cos^2 |A|^2 |B|^2. A zero side is no crease.
INK_FN bool ink_crease_band(INK_REAL ax, INK_REAL ay, INK_REAL az, INK_REAL bx, INK_REAL by, INK_REAL bz,
                            INK_REAL cos2, bool acute) {
  INK_REAL dot_ab = ax * bx + ay * by + az * bz;
  INK_REAL la = ax * ax + ay * ay + az * az;
  INK_REAL lb = bx * bx + by * by + bz * bz;
  INK_REAL far_ab = cos2 * la * lb;
  INK_REAL dot2 = dot_ab * dot_ab;
  bool turned = acute ? (dot_ab < INK_D(0.0) || dot2 < far_ab) : (dot_ab < INK_D(0.0) && dot2 > far_ab);
  return la > INK_D(0.0) && lb > INK_D(0.0) && turned;
}

// Turns 1 - cos below this are rounding, not a turn (normals a float ulp apart give ~1e-16; a
// 1e-12 turn is an angle of 1.4e-6 rad): they count as 0, so that no peak is chosen between
// noise values beside a real crease.
const INK_REAL kInkTurnNoise = INK_D(1e-12);

// The turn 1 - cos between adjacent normals a and b (0 for a zero normal or below the noise).
INK_FN INK_REAL ink_turn(INK_REAL ax, INK_REAL ay, INK_REAL az, INK_REAL bx, INK_REAL by, INK_REAL bz) {
  INK_REAL d = ax * bx + ay * by + az * bz;
  INK_REAL la = ax * ax + ay * ay + az * az;
  INK_REAL lb = bx * bx + by * by + bz * bz;
  INK_REAL t = la > INK_D(0.0) && lb > INK_D(0.0) ? INK_D(1.0) - d / sqrt(la * lb) : INK_D(0.0);
  return t > kInkTurnNoise ? t : INK_D(0.0);
}

// The band is thinned to the adjacent pair where the turn peaks (both pixels of the pair carry
// the line, so a mirrored or transposed G-buffer gives exactly the mirrored or transposed line).
INK_FN bool ink_turn_peaks(INK_REAL t, INK_REAL before, INK_REAL after) {
  return t > INK_D(0.0) && t >= before && t >= after;
}

// --- border or silhouette: the neighbours' vote -----------------------------------------------
// The two rules above decide each pixel of a jump on its own, and along a line whose surface is
// near the facing threshold (an ear's rim, a plane's end next to an object) the decision flips
// from pixel to pixel, and from frame to frame. So each pixel of either type takes the type most
// of the silhouette and border pixels within kInkVoteRadius (a square window, itself included)
// carry; a tie keeps it a silhouette. Radius 2 measured best: type flicker on
// tests/sequences/orbit_trio 1.66 % of tracked line pixels against 2.72 % without the vote
// (radius 3: 1.86 %, 5: 2.28 %, 8: 2.82 %, where windows reach other lines); label accuracy
// higher on 13 of 17 scenes (docs/ink-lines.md).
const int kInkVoteRadius = 2;
INK_FN bool ink_vote_border(int silhouettes, int borders) { return borders > silhouettes; }

// --- border: a plane that ends against the background --------------------------------------
// A surface pixel next to the background (a 4-neighbour on the image, not surface) is a border
// when its surface is flat up to it and seen at a grazing angle: over the three pixels inward
// (same object), 1/z affine (both second differences within kInkRimPlanar of the mean step,
// plus a rounding floor of kInkRimFloor / z) and the normal unturned (1 - cos within
// kInkRimTurn), and |N.V| < kInkRimMaxFacing. That is a plane that ends (a ground plane's far
// rim). A smooth outline is no rim: its shading normal turns in its last pixels (its depth,
// from the tessellated faces, can be flat over a face: the normal decides). A closed object's
// flat face seen face-on at its outline (a cube against the sky) stays a silhouette; seen at a
// grazing angle it reads as a rim (docs/ink-lines.md).
const float kInkRimPlanar = 0.05f;
const float kInkRimFloor = 1e-6f;
const INK_REAL kInkRimTurn = INK_D(1e-5);
const float kInkRimMaxFacing = 0.3f;

// The depth test on the rim pixel's z0 and the next three inward, z1..z3 (> 0), without a
// division: 1/z0 - 2/z1 + 1/z2 and 1/z1 - 2/z2 + 1/z3 against the step |1/z0 - 1/z3| / 3,
// all multiplied by z0 z1 z2 z3.
INK_FN bool ink_rim_depth_flat(float z0, float z1, float z2, float z3) {
  INK_REAL a = INK_REAL(z0);
  INK_REAL b = INK_REAL(z1);
  INK_REAL c = INK_REAL(z2);
  INK_REAL d = INK_REAL(z3);
  INK_REAL limit = INK_REAL(kInkRimPlanar) * abs(d - a) * b * c / INK_D(3.0) + INK_REAL(kInkRimFloor) * b * c * d;
  INK_REAL first = abs(b * c - INK_D(2.0) * a * c + a * b) * d;
  INK_REAL second = abs(c * d - INK_D(2.0) * b * d + b * c) * a;
  return a > INK_D(0.0) && b > INK_D(0.0) && c > INK_D(0.0) && d > INK_D(0.0) && first <= limit && second <= limit;
}

// The normal test: a at the rim pixel, b three pixels inward; both non-zero and unturned.
INK_FN bool ink_rim_normal_flat(INK_REAL ax, INK_REAL ay, INK_REAL az, INK_REAL bx, INK_REAL by, INK_REAL bz) {
  INK_REAL la = ax * ax + ay * ay + az * az;
  INK_REAL lb = bx * bx + by * by + bz * bz;
  return la > INK_D(0.0) && lb > INK_D(0.0) && ink_turn(ax, ay, az, bx, by, bz) <= kInkRimTurn;
}

// --- crease: on one surface -------------------------------------------------------------------
// A crease is an angle between the faces of one surface. The normals either side of a pixel
// within the crease footprint (kernel radius x span) of a depth jump belong to the near and the
// far surface, and beside a pixel of another object two objects meet: such a turn is an
// occlusion or a contact, drawn by the silhouette and object lines, never a crease (else the
// type flips between silhouette and crease along one outline).
INK_FN int ink_crease_clear_px(int kernel_radius, int span) { return kernel_radius * span; }
INK_FN bool ink_crease_on_one_surface(bool jump_within_footprint, bool other_object_beside) {
  return !jump_within_footprint && !other_object_beside;
}
// A material boundary is a change of material inside one object (a painted panel); where two
// objects meet, the line is theirs (object), whatever their materials.
INK_FN bool ink_material_within_object(bool other_object_beside) { return !other_object_beside; }

// --- material and object: id changes ------------------------------------------------------------
// A valid 4-neighbour pair with different ids; the nearer pixel carries the line (the first of
// the pair, left or upper, without depth). Ints, not bools: the CPU's id rows vectorise on ints.
INK_FN int ink_ids_differ(int valid_a, int valid_b, float id_a, float id_b) {
  return valid_a & valid_b & int(id_a != id_b);
}
INK_FN int ink_first_is_nearer(float z_first, float z_second) { return int(z_first <= z_second); }

// --- stroke: width and coverage ----------------------------------------------------------------
// Stroke widths in px (the width_px parameter's range too): a depth-scaled width is clamped here.
const float kInkMinWidth = 0.5f;
const float kInkMaxWidth = 64.0f;

// The width of a line pixel at depth z: width_px * ref_depth / z, or width_px where z <= 0.
INK_FN float ink_scaled_width(float width_px, float ref_depth, float z) {
  return clamp(z > 0.0f ? width_px * ref_depth / z : width_px, kInkMinWidth, kInkMaxWidth);
}

// Coverage of a pixel at distance d (px, between centres) from a line pixel of stroke width w:
// the box-filtered edge, so that a 1 px line stays 1 px. It is 0 from d = ink_reach(w) on.
INK_FN float ink_reach(float width) { return width * 0.5f + 0.5f; }
INK_FN float ink_coverage(float width, float d) { return clamp(ink_reach(width) - d, 0.0f, 1.0f); }

#ifdef INK_GLSL_FLOAT
// --- the float schedule of the crease rules (a GLSL context without doubles) ------------------
// 2^-k for a largest component of exponent k (exact, from the bits: GLSL 330 has no ldexp), so
// that scaling a normal cannot turn it by a rounding; float has no room for |A|^2 |B|^2 of long
// normals otherwise.
float ink_pow2_scale(vec3 v) {
  vec3 m3 = abs(v);
  float m = max(m3.x, max(m3.y, m3.z));
  int e = (floatBitsToInt(m) >> 23) & 255;
  return e == 0 ? 1.0 : intBitsToFloat(clamp(254 - e, 1, 254) << 23);
}

// ink_crease_band in float, on the scaled sides (cos_t = cos(crease angle)).
bool ink_crease_band_float(vec3 a, vec3 b, float cos_t) {
  a *= ink_pow2_scale(a);
  b *= ink_pow2_scale(b);
  float la = dot(a, a), lb = dot(b, b);
  if (!(la > 0.0 && lb > 0.0)) return false;
  return dot(a, b) < cos_t * sqrt(la) * sqrt(lb);
}

// ink_turn in float. 1 - cos cancels for small angles, so nearly parallel normals use
// sin^2 / (1 + cos) with sin from |a x (a - b)| (a - b is exact for close vectors): relative
// accuracy ~1e-7 down to turns of 1e-15. Equal normals give exactly 0.
float ink_turn_float(vec3 a, vec3 b) {
  a *= ink_pow2_scale(a);
  b *= ink_pow2_scale(b);
  float la = dot(a, a), lb = dot(b, b);
  if (!(la > 0.0 && lb > 0.0)) return 0.0;
  float c = dot(a, b) / (sqrt(la) * sqrt(lb));
  if (c < 0.5) return 1.0 - c;
  vec3 x = cross(a, a - b);
  float t = dot(x, x) / (la * lb) / (1.0 + c);
  return t > kInkTurnNoise ? t : 0.0;
}
#endif
