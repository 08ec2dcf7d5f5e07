// plan_ink: the decisions both backends share before any pixel (ink_plan.h).
#include <inkwell/filters/ink_plan.h>

#include "ink_rules.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace inkwell::filters {

namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

}  // namespace

bool reads_object_id(const InkParams& p) { return p.ids && (p.object || p.border || p.crease || p.material); }
bool reads_material_id(const InkParams& p) { return p.ids && p.material; }

InkPlan plan_ink(const InkParams& p, const InkInputs& in) {
  InkPlan plan;
  // Creases need the jumps too, where depth is given: a turn beside a jump is no crease.
  plan.depth_jumps = p.silhouette || p.border || (p.crease && in.depth);
  plan.depth_orders = in.depth;
  // The normal is looked up for crease (required) or border, the object id for object or border.
  const bool normal = in.normal && (p.crease || p.border);
  const bool object = in.object && reads_object_id(p);
  const bool border = p.border && normal && object && in.intrinsics && in.view_normals;
  plan.runs[static_cast<int>(EdgeType::Silhouette)] = p.silhouette;
  plan.runs[static_cast<int>(EdgeType::Border)] = border;
  plan.runs[static_cast<int>(EdgeType::Crease)] = p.crease;
  plan.runs[static_cast<int>(EdgeType::Material)] = reads_material_id(p) && in.material;
  plan.runs[static_cast<int>(EdgeType::Object)] = p.object && object;
  if (p.border && !border)
    plan.notes.push_back("border: off (needs view-space normals, camera intrinsics and object ids: pass a camera)");
  if (reads_material_id(p) && !in.material) plan.notes.push_back("material: off (no material id plane)");
  if (p.ids && p.object && !object) plan.notes.push_back("object: off (no object id plane)");

  plan.depth_rel = p.depth_rel;
  const float step_floor = kDepthStepMargin * in.depth_step_rel;
  if (plan.depth_jumps && in.depth && step_floor > p.depth_rel) {
    plan.depth_rel = step_floor;
    plan.notes.push_back("depth_rel: " + number_text(step_floor) + " used for " + number_text(p.depth_rel) +
                         " (the depth is quantized in relative steps of " + number_text(in.depth_step_rel) +
                         "; a jump must exceed " + number_text(kDepthStepMargin) + " steps)");
  }

  // A stroke of width w covers pixels nearer than ink_reach(w) to its line: that far, at most.
  plan.scaled_width = p.width_ref_depth > 0 && in.depth;
  double widest = p.width_px;
  if (plan.scaled_width) {
    // Pixels with z <= 0 keep width_px; unknown depth: the widest width there is.
    widest = in.min_depth > 0 ? std::max(std::clamp(double(p.width_px) * p.width_ref_depth / in.min_depth,
                                                    double(rules::kInkMinWidth), double(rules::kInkMaxWidth)),
                                         double(p.width_px))
                              : double(rules::kInkMaxWidth);
  }
  const int max_radius = static_cast<int>(std::ceil(rules::ink_reach(rules::kInkMaxWidth)));
  plan.stroke_radius = std::clamp(static_cast<int>(std::ceil(widest / 2 + 0.5)), 1, max_radius);
  return plan;
}

double crease_cos(float crease_deg) {
  return std::cos(static_cast<double>(crease_deg) * 3.14159265358979323846 / 180.0);
}

InkInputs ink_inputs_of(const gbuffer::GBuffer& gb, const InkPlanes& planes) {
  InkInputs in;
  in.depth = planes.depth != nullptr;
  in.normal = planes.normal != nullptr;
  in.object = planes.object != nullptr;
  in.material = planes.material != nullptr;
  in.intrinsics = gb.intrinsics.known();
  in.view_normals = gb.normal_space == gbuffer::NormalSpace::View;
  in.depth_step_rel = gb.depth_step_rel;
  return in;
}

}  // namespace inkwell::filters
