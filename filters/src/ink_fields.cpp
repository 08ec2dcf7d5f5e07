// ink_fields(): InkParams' parameter table (ink.h). The width range is the stroke's own clamp
// (ink_rules.glsl), so a parameter cannot ask for a width the stroke would not draw.
#include <inkwell/filters/ink.h>

#include "ink_rules.h"

namespace inkwell::filters {

const gbuffer::FieldTable<InkParams>& ink_fields() {
  using namespace gbuffer;
  using P = InkParams;
  static const FieldTable<P> table = {
      choice_field("kernel", &P::kernel,
                   choices_of({KernelKind::Sobel3, KernelKind::Sobel5, KernelKind::Scharr3, KernelKind::Prewitt3}),
                   "edge kernel"),
      choice_field("format", &P::format, choices_of({GBufferFormat::Float32, GBufferFormat::Rgba16, GBufferFormat::Rgba8}),
                   "G-buffer format the filter sees: float32, or the packed rgba16 / rgba8 (normal in RGB, high "
                   "depth bits in alpha)"),
      bool_field("silhouette", &P::silhouette, "depth jumps and surface/background edges (reads depth)"),
      bool_field("border", &P::border, "borders of open surfaces (needs a camera and object ids)"),
      bool_field("crease", &P::crease, "normal edges (reads normal)"),
      bool_field("material", &P::material, "material id changes (reads material_id when present)"),
      bool_field("object", &P::object, "object id changes (reads object_id when present)"),
      bool_field("ids", &P::ids, "use id passes at all (false = the lecture's normal + depth only)"),
      number_field("depth_rel", &P::depth_rel, open_closed(0, 10), "",
                   "relative 2nd difference of 1/z that is a depth jump"),
      number_field("crease_deg", &P::crease_deg, open(0, 180), "degrees",
                   "angle between the normals either side that is a crease"),
      number_field("crease_span_px", &P::crease_span_px, closed(1, 8), "",
                   "pixels from the centre where each side's normal is sampled"),
      number_field("border_facing", &P::border_facing, closed(0, 1), "",
                   "|N.V| at or above which a same-object jump is a border"),
      number_field("width_px", &P::width_px, closed(rules::kInkMinWidth, rules::kInkMaxWidth), "",
                   "line width in pixels (anti-aliased by coverage)"),
      number_field("width_ref_depth", &P::width_ref_depth, closed_open(0, 1e30), "",
                   "> 0: width scales by width_ref_depth / depth; 0 = constant"),
  };
  return table;
}

}  // namespace inkwell::filters
