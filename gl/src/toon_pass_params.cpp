// ToonPassParams checks (the pass itself is toon_pass.cpp).
#include <inkwell/gl/toon_pass.h>

#include <cfloat>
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

Status colour_ok(const char* field, const std::array<float, 3>& c) {
  for (float v : c) {
    if (!(v >= 0 && std::isfinite(v))) {
      return Status::usage_error(std::string("ToonPassParams.") + field + " = (" + num(c[0]) + ", " + num(c[1]) +
                                 ", " + num(c[2]) + ") must be finite and >= 0");
    }
  }
  return {};
}

}  // namespace

const char* to_string(ToonShading s) {
  switch (s) {
    case ToonShading::Cel: return "cel";
    case ToonShading::Gooch: return "gooch";
  }
  return "unknown";
}

Status validate(const ToonPassParams& p) {
  if (p.shading != ToonShading::Cel && p.shading != ToonShading::Gooch) {
    return Status::usage_error("ToonPassParams.shading = " + std::to_string(static_cast<int>(p.shading)) +
                               " is not one of cel, gooch");
  }
  INKWELL_TRY(toon::validate(p.cel).with_context("ToonPassParams.cel"));
  INKWELL_TRY(toon::validate(p.gooch).with_context("ToonPassParams.gooch"));
  if (p.light) {
    const auto& l = *p.light;
    const double len2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    if (!(len2 > 0 && std::isfinite(len2))) {
      return Status::usage_error("ToonPassParams.light = (" + num(l[0]) + ", " + num(l[1]) + ", " + num(l[2]) +
                                 ") must be a finite non-zero direction");
    }
  }
  if (!(p.surface_angle >= 0 && p.surface_angle < 1)) {
    return Status::usage_error("ToonPassParams.surface_angle = " + num(p.surface_angle) +
                               " is outside [0, 1) (|V.N| threshold; 0 = off)");
  }
  INKWELL_TRY(colour_ok("silhouette_color", p.silhouette_color));
  INKWELL_TRY(colour_ok("default_base_color", p.default_base_color));
  if (!(p.background_depth > 0 && p.background_depth <= FLT_MAX)) {
    return Status::usage_error("ToonPassParams.background_depth = " + num(p.background_depth) +
                               " must be in (0, FLT_MAX] scene units");
  }
  return {};
}

}  // namespace inkwell::gl
