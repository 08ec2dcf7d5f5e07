// The parameter tables of fur's structs (StrandParams, FurLighting, FurPassParams) and their
// validate(): ranges from the tables, cross-field rules written out here.
#include <inkwell/fur/fur_pass_params.h>

#include <cfloat>
#include <cmath>

namespace inkwell::fur {

const gbuffer::FieldTable<StrandParams>& strand_fields() {
  using namespace gbuffer;
  using P = StrandParams;
  // The seed ends at 2^53: every integer up to there is a double, as JSON and --set give it.
  static const FieldTable<P> table = {
      number_field("seed", &P::seed, closed(0, 9007199254740992.0), "", "texture seed (equal seeds: equal textures)"),
      number_field("texture_size", &P::texture_size, closed(8, 4096), "texels", "shell tile side"),
      number_field("density", &P::density, open_closed(0, 4), "", "strands per texel of the tile"),
      number_field("thickness_texels", &P::thickness_texels, open_closed(0, 16), "texels", "strand radius at the root"),
      number_field("length_variation", &P::length_variation, closed_open(0, 1), "",
                   "share of the strand length that varies"),
      number_field("color_variation", &P::color_variation, closed(0, 1), "",
                   "share of the strand brightness that varies"),
  };
  return table;
}

const gbuffer::FieldTable<FurLighting>& fur_lighting_fields() {
  using namespace gbuffer;
  using P = FurLighting;
  static const FieldTable<P> table = {
      number_field("kd", &P::kd, closed(0, 1e6), "", "diffuse weight of sin(N,L)^pd"),
      number_field("pd", &P::pd, closed(0, 1e4), "", "diffuse exponent"),
      number_field("ks", &P::ks, closed(0, 1e6), "", "specular weight of sin(N,H)^ps"),
      number_field("ps", &P::ps, closed(0, 1e4), "", "specular exponent"),
  };
  return table;
}

const gbuffer::FieldTable<FurPassParams>& fur_pass_fields() {
  using namespace gbuffer;
  using P = FurPassParams;
  static const FieldTable<P> table = {
      number_field("shells", &P::shells, closed(1, 512), "", "shell count (cost ~ shells x fur area)"),
      bool_field("fins", &P::fins, "draw the fins (hair seen side-on at the silhouette)"),
      bool_field("cull_fins", &P::cull_fins, "draw only the fins near the silhouette (false: every edge's fin)"),
      number_field("length", &P::length, open_closed(0, 1e6), "scene units", "fur length"),
      number_field("texture_scale", &P::texture_scale, open_closed(0, 1e6), "", "shell texture tiles per scene unit, at the object's size (the fur is fixed to the object)"),
      number_field("fin_texture_height", &P::fin_texture_height, closed(2, 4096), "texels", "fin texture rows"),
      number_field("fin_slab_texels", &P::fin_slab_texels, closed(0, 4096), "texels",
                   "depth of the tile a fin shows side-on (0 = the strand diameter: a slice)"),
      number_field("shadow_min", &P::shadow_min, closed(0, 1), "", "shell shadow at the skin (1 at the tips)"),
      color_field("fur_color", &P::fur_color, kColorRange, "fur colour, scene-linear RGB"),
      bool_field("skin", &P::skin,
                 "draw the skin's colour; false: depth only, to put the fur over a render_toon image"),
      number_field("skin_tint", &P::skin_tint, closed(0, 1), "", "brightness of the skin between the roots"),
      bool_field("gbuffer", &P::gbuffer, "also draw the G-buffer planes (one more draw of every layer)"),
      number_field("gbuffer_alpha", &P::gbuffer_alpha, open_closed(0, 1), "",
                   "texels at or above this alpha are surface in the G-buffer"),
      number_field("background_depth", &P::background_depth, open_closed(0, FLT_MAX), "scene units",
                   "depth plane value where nothing was hit"),
  };
  return table;
}

Status validate(const StrandParams& p) { return gbuffer::validate_fields(p, strand_fields(), "StrandParams."); }

Status validate(const FurLighting& p) { return gbuffer::validate_fields(p, fur_lighting_fields(), "FurLighting."); }

Status validate(const FurPassParams& p) {
  INKWELL_TRY(gbuffer::validate_fields(p, fur_pass_fields(), "FurPassParams."));
  INKWELL_TRY(gbuffer::validate_fields(p.lighting, fur_lighting_fields(), "FurPassParams.lighting."));
  if (p.light) {
    const auto& l = *p.light;
    const double len2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    if (!(len2 > 0) || !std::isfinite(len2))
      return Status::usage_error("FurPassParams.light must be finite and non-zero");
  }
  if (p.shell_images.empty()) INKWELL_TRY(validate(p.strands).with_context("FurPassParams.strands"));
  return {};
}

}  // namespace inkwell::fur
