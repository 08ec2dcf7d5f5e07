// toon_pass_fields() and validate(ToonPassParams) (toon_pass_params.h).
#include <inkwell/toon/toon_pass_params.h>

#include <cfloat>
#include <cmath>
#include <string>

namespace inkwell::toon {

const char* to_string(ToonShading s) {
  switch (s) {
    case ToonShading::Cel: return "cel";
    case ToonShading::Gooch: return "gooch";
  }
  return "unknown";
}

const gbuffer::FieldTable<ToonPassParams>& toon_pass_fields() {
  using namespace gbuffer;
  using P = ToonPassParams;
  static const FieldTable<P> table = {
      choice_field("shading", &P::shading, choices_of({ToonShading::Cel, ToonShading::Gooch}),
                   "cel (N.L bands) or gooch (warm-to-cool ramp)"),
      number_field("surface_angle", &P::surface_angle, closed_open(0, 1), "",
                   "|V.N| below this is painted as silhouette (0 = off)"),
      bool_field("per_vertex_light", &P::per_vertex_light,
                 "N.L per vertex, interpolated (band edges follow the triangles) instead of per fragment"),
      color_field("silhouette_color", &P::silhouette_color, kColorRange, "surface_angle silhouettes, scene-linear RGB"),
      color_field("default_base_color", &P::default_base_color, kColorRange,
                  "k_d of material ids the scene does not list"),
      number_field("background_depth", &P::background_depth, open_closed(0, FLT_MAX), "scene units",
                   "depth plane value where nothing was hit"),
  };
  return table;
}

Status validate(const ToonPassParams& p) {
  INKWELL_TRY(gbuffer::validate_fields(p, toon_pass_fields(), "ToonPassParams."));
  INKWELL_TRY(validate(p.cel).with_context("ToonPassParams.cel"));
  INKWELL_TRY(validate(p.gooch).with_context("ToonPassParams.gooch"));
  if (p.light) {
    const auto& l = *p.light;
    const double len2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    if (!(len2 > 0 && std::isfinite(len2))) {
      using gbuffer::field_number_text;
      return Status::usage_error("ToonPassParams.light = (" + field_number_text(l[0]) + ", " + field_number_text(l[1]) +
                                 ", " + field_number_text(l[2]) + ") must be a finite non-zero direction");
    }
  }
  return {};
}

}  // namespace inkwell::toon
