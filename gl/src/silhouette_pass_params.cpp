// SilhouetteParams checks (the pass itself is silhouette_pass.cpp).
#include <inkwell/gl/silhouette_pass.h>

#include "silhouette_pass_internal.h"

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
Status in_range(const char* field, float v, double lo, double hi, bool open_lo) {
  const bool ok = (open_lo ? v > lo : v >= lo) && v <= hi;
  if (ok) return {};
  return Status::usage_error(std::string("SilhouetteParams.") + field + " = " + num(v) + " must be in " +
                             (open_lo ? "(" : "[") + num(lo) + ", " + num(hi) + "]");
}

constexpr SilhouetteMethod kMethods[] = {SilhouetteMethod::SurfaceAngle,  SilhouetteMethod::BackfaceBias,
                                         SilhouetteMethod::Shell,         SilhouetteMethod::EdgeExpansion,
                                         SilhouetteMethod::ImageSpace,    SilhouetteMethod::ExplicitEdges};

std::string method_names() {
  std::string s;
  for (SilhouetteMethod m : kMethods) s += (s.empty() ? "" : ", ") + std::string(to_string(m));
  return s;
}

}  // namespace

const char* to_string(SilhouetteMethod m) {
  switch (m) {
    case SilhouetteMethod::SurfaceAngle: return "surface_angle";
    case SilhouetteMethod::BackfaceBias: return "backface_bias";
    case SilhouetteMethod::Shell: return "shell";
    case SilhouetteMethod::EdgeExpansion: return "edge_expansion";
    case SilhouetteMethod::ImageSpace: return "image_space";
    case SilhouetteMethod::ExplicitEdges: return "explicit_edges";
  }
  return "unknown";
}

Status parse_silhouette_method(const std::string& name, SilhouetteMethod& out) {
  for (SilhouetteMethod m : kMethods) {
    if (name == to_string(m)) {
      out = m;
      return {};
    }
  }
  return Status::usage_error("silhouette method \"" + name + "\" is not one of " + method_names());
}

namespace detail {
filters::InkParams image_space_ink(const SilhouetteParams& p) {
  filters::InkParams ink = p.ink;
  ink.width_px = p.width_px;
  ink.crease_deg = p.crease_deg;
  ink.crease = ink.crease && p.creases;
  ink.material = ink.material && p.creases;
  return ink;
}
}  // namespace detail

Status validate(const SilhouetteParams& p) {
  bool known = false;
  for (SilhouetteMethod m : kMethods) known = known || p.method == m;
  if (!known) {
    return Status::usage_error("SilhouetteParams.method = " + std::to_string(static_cast<int>(p.method)) +
                               " is not one of " + method_names());
  }
  INKWELL_TRY(in_range("width_px", p.width_px, 0, 64, true));
  if (!(p.crease_deg > 0 && p.crease_deg < 180)) {
    return Status::usage_error("SilhouetteParams.crease_deg = " + num(p.crease_deg) + " must be in (0, 180)");
  }
  if (!(p.surface_angle > 0 && p.surface_angle < 1)) {
    return Status::usage_error("SilhouetteParams.surface_angle = " + num(p.surface_angle) + " must be in (0, 1)");
  }
  if (p.method == SilhouetteMethod::ImageSpace)
    INKWELL_TRY(filters::validate(detail::image_space_ink(p)).with_context("SilhouetteParams (image_space)"));
  INKWELL_TRY(in_range("line_depth_bias", p.line_depth_bias, 0, 0.1, false));
  INKWELL_TRY(in_range("offset_factor", p.offset_factor, 0, 1000, false));
  INKWELL_TRY(in_range("offset_units", p.offset_units, 0, 1e6, false));
  return {};
}

}  // namespace inkwell::gl
