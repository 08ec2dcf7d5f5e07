// What the ink does before it touches a pixel, decided once for both backends (detect_ink and
// the GLSL passes of inkwell::gl): which edge types run, what the user is told about the ones
// that cannot, and how far a stroke reaches. The per-pixel rules the types then apply, with
// their constants, are one text for both backends too: ink_rules_glsl().
#pragma once

#include <inkwell/filters/ink.h>

#include <string>
#include <vector>

namespace inkwell::filters {

/// What the G-buffer (or the host's textures) offers the ink.
struct InkInputs {
  bool depth = false, normal = false, object = false, material = false;  // planes present
  bool intrinsics = false;    // camera intrinsics known (borders need the view ray)
  bool view_normals = false;  // normals are in view space (borders compare N with the ray)
  float min_depth = 0;        // > 0: the nearest surface depth, scene units (bounds scaled widths); 0 = unknown
  float depth_step_rel = 0;   // the depth's relative quantization step (GBuffer::depth_step_rel); 0 = float
};

/// Quantization steps a depth jump must exceed. Each decoded depth is off by at most half a
/// step s (relative), so the second difference 1, -2, 1 of 1/z is off by at most 4 half steps
/// (the smoothing across averages, never adds): 2 s, and 5 % more for exp(s / 2) - 1 > s / 2 and
/// the neighbours' larger 1/z on a steep surface. Below it a smooth surface draws stair lines.
constexpr float kDepthStepMargin = 2.1f;

/// The decisions of plan_ink.
struct InkPlan {
  bool runs[kEdgeTypeCount] = {};  // type t is computed: on, and what it needs is there
  // The depth jumps are found: for silhouette or border (a border is a split silhouette), and for
  // crease where depth is given (creases stay off jumps).
  bool depth_jumps = false;
  bool depth_orders = false;       // depth orders the pixels of an id pair and scales widths
  bool scaled_width = false;       // width_ref_depth > 0 and depth present
  int stroke_radius = 1;           // px: no styled pixel lies farther from its line pixel
  // The depth-jump threshold used: InkParams::depth_rel, raised to kDepthStepMargin quantization
  // steps of a packed depth (GBuffer::depth_step_rel).
  float depth_rel = 0.01f;
  std::vector<std::string> notes;  // why an asked-for type does not run, in a fixed order
  bool run(EdgeType t) const { return runs[static_cast<int>(t)]; }
};

/// With p.ids, the object id is read when present: for object lines, to tell borders from
/// silhouettes, and to keep creases and material lines off the places two objects meet; the
/// material id for material lines. O(1).
bool reads_object_id(const InkParams& p);
bool reads_material_id(const InkParams& p);

/// The plan for params p on inputs in. O(1).
InkPlan plan_ink(const InkParams& p, const InkInputs& in);

/// The inputs a G-buffer offers (the planes as find_ink_planes finds them for p). O(1).
InkInputs ink_inputs_of(const gbuffer::GBuffer& gb, const InkPlanes& planes);

/// cos(crease_deg) in double: the crease band's threshold on both backends. O(1).
double crease_cos(float crease_deg);

/// filters/shaders/ink_rules.glsl: the rules of every edge type and their constants, in the common
/// subset of GLSL 330 and C++, for a GLSL pass to insert after its #version line.
const char* ink_rules_glsl();

}  // namespace inkwell::filters
