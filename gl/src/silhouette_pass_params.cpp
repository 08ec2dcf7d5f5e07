// SilhouetteParams checks (the pass itself is silhouette_pass.cpp).
#include <inkwell/gl/silhouette_pass.h>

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

}  // namespace

const char* to_string(SilhouetteMethod m) {
  switch (m) {
    case SilhouetteMethod::ExplicitEdges: return "explicit_edges";
    case SilhouetteMethod::BackfaceBias: return "backface_bias";
    case SilhouetteMethod::Shell: return "shell";
  }
  return "unknown";
}

Status validate(const SilhouetteParams& p) {
  if (p.method != SilhouetteMethod::ExplicitEdges && p.method != SilhouetteMethod::BackfaceBias &&
      p.method != SilhouetteMethod::Shell) {
    return Status::usage_error("SilhouetteParams.method = " + std::to_string(static_cast<int>(p.method)) +
                               " is not one of explicit_edges, backface_bias, shell");
  }
  INKWELL_TRY(in_range("width_px", p.width_px, 0, 64, true));
  if (!(p.crease_deg > 0 && p.crease_deg < 180)) {
    return Status::usage_error("SilhouetteParams.crease_deg = " + num(p.crease_deg) + " must be in (0, 180)");
  }
  INKWELL_TRY(in_range("line_depth_bias", p.line_depth_bias, 0, 0.1, false));
  INKWELL_TRY(in_range("offset_factor", p.offset_factor, 0, 1000, false));
  INKWELL_TRY(in_range("offset_units", p.offset_units, 0, 1e6, false));
  return {};
}

}  // namespace inkwell::gl
