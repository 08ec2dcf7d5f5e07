// FurPassParams checks (the pass itself is fur_pass.cpp).
#include <inkwell/gl/fur_pass.h>

#include <cmath>
#include <sstream>
#include <string>

namespace inkwell::gl {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// lo < v <= hi (open_lo) or lo <= v <= hi; NaN fails both.
Status in_range(const char* field, double v, double lo, double hi, bool open_lo = false) {
  const bool ok = (open_lo ? v > lo : v >= lo) && v <= hi;
  if (ok) return {};
  return Status::usage_error(std::string("FurPassParams.") + field + " = " + num(v) + " must be in " +
                             (open_lo ? "(" : "[") + num(lo) + ", " + num(hi) + "]");
}

}  // namespace

Status validate(const FurPassParams& p) {
  INKWELL_TRY(in_range("shells", p.shells, 1, 512));
  INKWELL_TRY(in_range("length", p.length, 0, 1e6, true));
  INKWELL_TRY(in_range("texture_scale", p.texture_scale, 0, 1e6, true));
  INKWELL_TRY(in_range("fin_texture_height", p.fin_texture_height, 2, 4096));
  INKWELL_TRY(in_range("shadow_min", p.shadow_min, 0, 1));
  INKWELL_TRY(in_range("skin_tint", p.skin_tint, 0, 1));
  INKWELL_TRY(in_range("gbuffer_alpha", p.gbuffer_alpha, 0, 1, true));
  INKWELL_TRY(in_range("background_depth", p.background_depth, 0, 3.4e38, true));
  INKWELL_TRY(in_range("lighting.kd", p.lighting.kd, 0, 1e6));
  INKWELL_TRY(in_range("lighting.pd", p.lighting.pd, 0, 1e4));
  INKWELL_TRY(in_range("lighting.ks", p.lighting.ks, 0, 1e6));
  INKWELL_TRY(in_range("lighting.ps", p.lighting.ps, 0, 1e4));
  for (int c = 0; c < 3; ++c) {
    if (!(p.fur_color[c] >= 0 && std::isfinite(p.fur_color[c]))) {
      return Status::usage_error("FurPassParams.fur_color[" + std::to_string(c) + "] = " + num(p.fur_color[c]) +
                                 " must be finite and >= 0");
    }
  }
  if (p.light) {
    const auto& l = *p.light;
    const double len2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    if (!(len2 > 0) || !std::isfinite(len2))
      return Status::usage_error("FurPassParams.light must be finite and non-zero");
  }
  if (p.shell_images.empty()) INKWELL_TRY(fur::validate(p.strands).with_context("FurPassParams.strands"));
  return {};
}

}  // namespace inkwell::gl
