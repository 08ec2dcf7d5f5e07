// The parameters of the shells-and-fins pass (gl::render_fur, gl/fur_pass.h, which describes
// the draws). They live here, beside the textures and shading they configure, so that a build
// without OpenGL still knows them: the render_fur node lists and checks them either way.
#pragma once

#include <inkwell/fur/fur_shading.h>
#include <inkwell/fur/fur_textures.h>
#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/status.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace inkwell::fur {

// Each scalar parameter's key, range, unit and doc is its line in fur_pass_fields()
// (fur/src/fur_fields.cpp); the defaults are these initializers.
struct FurPassParams {
  int shells = 16;  // Cost ~ shells x fur area (fill rate)
  bool fins = true;
  // Draw only the fins whose fade can be above zero somewhere on them (the surface within 26 deg
  // of edge-on at a corner, or turning across it); false draws every edge's fin. docs/fur.md has
  // the measured time and the difference (none).
  bool cull_fins = true;
  float length = 0.05f;
  float texture_scale = 2.f;
  StrandParams strands;                   // the procedural texture (ignored when shell_images is set)
  std::vector<std::string> shell_images;  // optional: one image per level, skin first (shells = count - 1)
  int fin_texture_height = 32;
  // Depth of the tile one fin shows side-on, texels (the strands standing within it); 0 = the
  // strand diameter, a slice across the fur as a shell is one along it. The whole tile
  // (texture_size) piles every strand onto each fin and over-covers the silhouette.
  float fin_slab_texels = 0;
  FurLighting lighting;
  float shadow_min = 0.35f;
  std::array<float, 3> fur_color{0.62f, 0.46f, 0.30f};
  float skin_tint = 0.45f;
  bool skin = true;  // false: depth only, so the fur composites over another pass of the same mesh
  std::optional<std::array<double, 3>> light;  // toward the light, world; unset: as render_toon
  bool gbuffer = true;
  float gbuffer_alpha = 0.5f;
  float background_depth = 1e10f;
};
const gbuffer::FieldTable<FurPassParams>& fur_pass_fields();
/// Every field in its range (lighting, and strands unless shell_images is set, by their own
/// tables), light finite and non-zero; the Usage error names the field:
/// "FurPassParams.shells = 0 is outside [1, 512]". O(fields).
Status validate(const FurPassParams& p);

}  // namespace inkwell::fur
