// Shell and fin textures for shells-and-fins fur (Lengyel et al. 2001, as the lecture builds it),
// generated procedurally from a seed or loaded from image files.
//
// The model: N strands scattered over a square tile that repeats (toroidal distances). Strand i
// stands at (x_i, y_i) texels, has relative length len_i = 1 - length_variation * u_i in (0, 1]
// (1 = the fur's full length) and brightness tint_i = 1 - color_variation * v_i, u, v uniform in
// [0, 1). Its cross-section at relative height h in [0, len_i) is a disc of radius
// thickness_texels * (1 - h / len_i): it tapers to nothing at its tip.
//
// A shell texture at height h depends on h only (never on how many shells are drawn), so the
// shells of 2N include those of N at the same heights: coverage cannot drop as N grows.
// Reproducibility: the RNG is SplitMix64 with our own float conversion (top 24 bits * 2^-24),
// no std:: distribution (their output is implementation-defined), so a seed gives the same
// texels bit for bit on every platform, compiler and thread count (inkwell_fur is built with
// -ffp-contract=off: no machine-dependent FMA). make_strands draws 4 uniforms per strand, in
// this order: x = size * u0, y = size * u1, length = 1 - length_variation * u2,
// tint = 1 - color_variation * u3.
#pragma once

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::fur {

// Each parameter's key, range, unit and doc is its line in strand_fields()
// (fur/src/fur_fields.cpp); the defaults are these initializers.
struct StrandParams {
  std::uint64_t seed = 1;  // equal seeds give equal textures bit for bit
  int texture_size = 128;
  float density = 0.25f;
  float thickness_texels = 1.2f;
  float length_variation = 0.4f;
  float color_variation = 0.3f;
};
const gbuffer::FieldTable<StrandParams>& strand_fields();
/// Every field in its range; the Usage error names it: "StrandParams.density = 0 is outside (0, 4]". O(fields).
Status validate(const StrandParams& p);

struct Strands {
  int texture_size = 0;         ///< tile side, texels, [8, 4096] (0 = no strands made yet)
  float thickness_texels = 0;   ///< root radius of every strand, texels, (0, 16]
  std::vector<float> x, y;    ///< root position, texels, [0, texture_size)
  std::vector<float> length;  ///< relative length, (0, 1]
  std::vector<float> tint;    ///< brightness, [0, 1]
};
/// round(density * size^2) strands (half away from zero), deterministic in p; copies
/// texture_size and thickness_texels. Errors: bad params (Usage); `out` is then untouched. O(strands).
Status make_strands(const StrandParams& p, Strands& out);

/// The shell at relative height h in [0, 1]: texture_size^2 texels, 4 channels, straight
/// (not premultiplied) RGBA, r = g = b: alpha = coverage in [0, 1], antialiased by the distance d
/// from the texel centre (x + 0.5, y + 0.5) to the strand root (toroidal):
/// clamp(radius - d + 0.5, 0, 1); the union of strands is the largest coverage, rgb the tint of
/// that strand (the brighter on a tie); rgb = 0 where no strand covers the texel. h = 0 is the
/// skin level: alpha = 1 everywhere, rgb = the strand over the skin, a * tint + (1 - a) * skin_tint
/// (the tint on the roots, `skin_tint` on bare skin). h = 1 is empty (every strand has ended).
/// A valid tile with no strands at all is bald skin, not an error.
/// Errors: h outside [0, 1], skin_tint outside [0, 1], a malformed Strands (texture_size 0 as
/// never filled, sizes that disagree, values out of range; the message names the field) (Usage).
/// O(size^2 + strands * r^2): only the texels within r + 0.5 of each strand are visited.
Status shell_texture(const Strands& s, float h, float skin_tint, PlaneF& out);

/// The stack of a draw with `shells` shells: level 0 = the skin (h = 0), level i = the shell at
/// h = i / shells, i = 1..shells (the lecture's loop: shells evenly spaced up to the fur's
/// length; the last, h = 1, is empty by construction, every strand having ended). So the
/// heights of N shells are among those of 2N (h = float(i) / float(shells): i / N and 2i / 2N round
/// to the same float, so those levels are bit-identical). Levels are independent: computed in
/// parallel (TBB), bit-identical to shell_texture at those h. Errors: shells outside [1, 512],
/// as shell_texture (Usage); `out` is then untouched.
Status shell_stack(const Strands& s, int shells, float skin_tint, std::vector<PlaneF>& out);

/// The fin texture: the strands of a slab of the tile seen from the side. texture_size wide (u
/// along the edge, wrapping) by `height` texels (v from the skin at row height-1 to the tip at
/// row 0: row y is at its centre's height h = (height - y - 0.5) / height); a strand at x_i with
/// y_i < slab_texels covers the texels whose centre u = x + 0.5 is within its radius at that
/// height, while the height is below its length, antialiased as the shells:
/// clamp(radius - |u - x_i| + 0.5, 0, 1). slab_texels = the depth of surface a fin stands for
/// (render_fur: its edges' mean length); 0 or >= texture_size = every strand of the tile.
/// Straight RGBA as shell_texture (no skin row: alpha 0 and rgb 0 where no strand).
/// Errors: height outside [2, 4096], slab_texels negative or not finite, bad strands (Usage).
/// O(height * strands * r).
Status fin_texture(const Strands& s, int height, PlaneF& out, float slab_texels = 0);

/// Shell textures from image files instead: one file per level, level 0 first (the skin), 2 to
/// 513 files (else Usage). Any image OpenImageIO reads (PNG, TIFF, EXR...), by the rules of
/// gbuffer's image reader (which itself returns one channel only): first subimage, integer
/// samples scaled to [0, 1], no colour decode (values as stored), NaN/Inf -> 0. Straight RGBA
/// out: one colour channel is grey; alpha from the file's alpha channel (1 if none), clamped to
/// [0, 1]; associated alpha (EXR) is divided out. All levels must have the same square size, at
/// most 4096. Errors name the file and what was expected (Input); `out` is then untouched.
/// The stack's `shells` is then files.size() - 1.
Status load_shell_stack(const std::vector<std::string>& files, std::vector<PlaneF>& out);

/// How many shell/fin textures this process has generated or loaded (atomic counters): the
/// "only what the scene calls for" tests read them before and after a graph run.
struct TextureStats {
  std::uint64_t shell_levels = 0;
  std::uint64_t fin_textures = 0;
};
TextureStats texture_stats();

}  // namespace inkwell::fur
