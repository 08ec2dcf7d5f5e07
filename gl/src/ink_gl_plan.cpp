// What detect_ink decides before it touches a pixel (filters/src/ink.cpp), for the GL twin:
// which types run, the notes in the same words and order, and the stroke search radius.
#include "ink_gl_internal.h"

#include <algorithm>
#include <cmath>

namespace inkwell::gl::detail {

bool InkPlan::type_on(int t) const {
  switch (static_cast<filters::EdgeType>(t)) {
    case filters::EdgeType::Silhouette: return silhouette;
    case filters::EdgeType::Border: return border_ok;
    case filters::EdgeType::Crease: return crease;
    case filters::EdgeType::Material: return material;
    case filters::EdgeType::Object: return object;
  }
  return false;
}

InkPlan make_ink_plan(const filters::InkParams& p, const InkInputsPresent& in) {
  InkPlan plan;
  plan.sil_or_border = p.silhouette || p.border;
  plan.silhouette = p.silhouette;
  plan.crease = p.crease;
  plan.has_depth = in.depth;
  // detect_ink looks the normal up for crease (required) or border, the object id for object or border.
  const bool normal = in.normal && (p.crease || p.border);
  const bool object = in.object && (p.object || p.border);
  if (plan.sil_or_border) {
    plan.border_ok = p.border && normal && object && in.intrinsics && in.view_normals;
    if (p.border && !plan.border_ok) {
      plan.notes.push_back("border: off (needs view-space normals, camera intrinsics and object ids: pass a camera)");
    }
  }
  plan.material = p.material && in.material;
  if (p.material && !plan.material) plan.notes.push_back("material: off (no material id plane)");
  plan.object = p.object && object;
  if (p.object && !plan.object) plan.notes.push_back("object: off (no object id plane)");

  // A stroke of width w covers pixels nearer than w/2 + 1/2 to its line: search that far.
  plan.scaled = p.width_ref_depth > 0 && in.depth;
  double widest = p.width_px;
  if (plan.scaled) {
    // Widths are clamped to [0.5, 64]; pixels with z <= 0 keep width_px. Unknown depth: 64.
    widest = in.min_depth > 0 ? std::max(std::clamp(double(p.width_px) * p.width_ref_depth / in.min_depth, 0.5, 64.0),
                                         double(p.width_px))
                              : 64.0;
  }
  plan.stroke_radius = std::clamp(static_cast<int>(std::ceil(widest / 2 + 0.5)), 1, 33);
  return plan;
}

}  // namespace inkwell::gl::detail
