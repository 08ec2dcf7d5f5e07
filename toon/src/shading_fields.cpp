// The parameter tables of the shading structs (shading.h, relight.h) and their validate():
// ranges from the tables, cross-field rules written out here.
#include <inkwell/toon/relight.h>
#include <inkwell/toon/shading.h>

#include <cmath>
#include <string>

namespace inkwell::toon {

const gbuffer::FieldTable<CelParams>& cel_fields() {
  using namespace gbuffer;
  using P = CelParams;
  static const FieldTable<P> table = {
      number_field("tones", &P::tones, closed(1, 3), "", "1 flat, 2 light/dark, 3 light/dark/highlight"),
      number_field("dark_below", &P::dark_below, closed(-1, 1), "", "N.L below this is dark"),
      number_field("highlight_at", &P::highlight_at, closed(-1, 1), "",
                   "N.L at or above this is the highlight (3 tones), >= dark_below"),
      color_field("light", &P::light, kColorRange, "light band = light * base_color"),
      color_field("dark", &P::dark, kColorRange, "dark band = dark * base_color"),
      color_field("highlight", &P::highlight, kColorRange, "highlight colour, scene-linear"),
  };
  return table;
}

const gbuffer::FieldTable<GoochParams>& gooch_fields() {
  using namespace gbuffer;
  using P = GoochParams;
  static const FieldTable<P> table = {
      number_field("b", &P::b, closed(0, 1), "", "blue of the cool tint"),
      number_field("y", &P::y, closed(0, 1), "", "yellow of the warm tint"),
      number_field("alpha", &P::alpha, closed(0, 1), "", "share of base_color in the cool colour"),
      number_field("beta", &P::beta, closed(0, 1), "", "share of base_color in the warm colour"),
      bool_field("highlight", &P::highlight, "white highlight max(N.H,0)^shininess (needs a camera)"),
      number_field("shininess", &P::shininess, closed(0, 4096), "", "highlight exponent; 0 = flat highlight"),
      number_field("ramp_size", &P::ramp_size, closed(2, 4096), "texels", "1D ramp texture the GL pass samples"),
  };
  return table;
}

const gbuffer::FieldTable<RelightParams>& relight_fields() {
  using namespace gbuffer;
  using P = RelightParams;
  // to_light: any finite direction; validate() adds non-zero.
  static const FieldTable<P> table = {
      color_field("to_light", &P::to_light, FieldRange{},
                  "direction toward the light in the normals' space, non-zero"),
      color_field("base_color", &P::base_color, kColorRange, "k_d, scene-linear RGB >= 0"),
  };
  return table;
}

Status validate(const CelParams& p) {
  INKWELL_TRY(gbuffer::validate_fields(p, cel_fields(), "cel: "));
  if (!(p.highlight_at >= p.dark_below)) {
    return Status::usage_error("cel: highlight_at = " + gbuffer::field_number_text(p.highlight_at) +
                               " is below dark_below = " + gbuffer::field_number_text(p.dark_below));
  }
  return {};
}

Status validate(const GoochParams& p) { return gbuffer::validate_fields(p, gooch_fields(), "gooch: "); }

Status validate(const RelightParams& p) {
  const double l2 = double(p.to_light[0]) * p.to_light[0] + double(p.to_light[1]) * p.to_light[1] +
                    double(p.to_light[2]) * p.to_light[2];
  if (!(l2 > 1e-12) || !std::isfinite(l2))
    return Status::usage_error("relight: to_light must be a finite non-zero vector");
  INKWELL_TRY(gbuffer::validate_fields(p, relight_fields(), "relight: "));
  for (const auto& [id, c] : p.material_colors) {
    for (float v : c)
      if (!gbuffer::kColorRange.contains(v)) {
        using gbuffer::field_number_text;
        return Status::usage_error("relight: material_colors[" + std::to_string(id) + "] = (" +
                                   field_number_text(c[0]) + ", " + field_number_text(c[1]) + ", " +
                                   field_number_text(c[2]) + ") has a component outside " +
                                   gbuffer::kColorRange.text());
      }
  }
  return {};
}

}  // namespace inkwell::toon
