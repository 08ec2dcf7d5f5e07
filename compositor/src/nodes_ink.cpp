// ink_lines: wraps filters::detect_ink and colours the coverage.
#include "node_helpers.h"

#include <inkwell/compositor/blend.h>
#include <inkwell/filters/ink.h>

namespace inkwell::compositor {
namespace {

using namespace detail;

filters::InkParams ink_params(const ParamSet& p) {
  filters::InkParams ip;
  filters::parse_kernel_kind(p.text("kernel"), ip.kernel);
  ip.silhouette = p.flag("silhouette");
  ip.crease = p.flag("crease");
  ip.depth_threshold = static_cast<float>(p.number("depth_threshold"));
  ip.crease_deg = static_cast<float>(p.number("crease_deg"));
  return ip;
}

Status run_ink(NodeContext& ctx) {
  const gbuffer::GBuffer& gb = input_gbuffer(ctx, "gbuffer");
  filters::InkMasks masks;
  INKWELL_TRY(filters::detect_ink(gb, masks, ink_params(*ctx.params)));
  const auto& c = ctx.params->color("color");
  const float rgb[3] = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
  PlaneF image;
  INKWELL_TRY(colorize(masks.coverage, rgb, image));
  auto or_empty = [&](PlaneF& m) { return m.empty() ? PlaneF(gb.width, gb.height, 1, 0.0f) : std::move(m); };
  ctx.outputs["image"] = Value::of_image(std::move(image));
  ctx.outputs["coverage"] = Value::of_mask(std::move(masks.coverage));
  ctx.outputs["silhouette"] = Value::of_mask(or_empty(masks.silhouette));
  ctx.outputs["crease"] = Value::of_mask(or_empty(masks.crease));
  return {};
}

}  // namespace

void add_ink_nodes(std::map<std::string, NodeType>& types) {
  NodeType ink;
  ink.name = "ink_lines";
  ink.doc = "Ink lines from depth (silhouette) and normals (crease), composited-ready.";
  ink.inputs = {{"gbuffer", ValueType::GBuffer, "normal, depth"}};
  ink.outputs = {{"image", ValueType::Image, "ink colour, premultiplied by coverage"},
                 {"coverage", ValueType::Mask, "all ink, 1 = ink"},
                 {"silhouette", ValueType::Mask, "silhouette ink"},
                 {"crease", ValueType::Mask, "crease ink"}};
  ink.params = {
      string_param("kernel", "sobel3", "edge kernel", {"sobel3", "sobel5", "scharr3", "prewitt3"}),
      bool_param("silhouette", true, "draw depth and background edges (reads depth)"),
      bool_param("crease", true, "draw normal edges (reads normal)"),
      number_param("depth_threshold", 0.05, 0, 10,
                   "relative depth jump that counts as a silhouette, |grad d|/d per pixel; (0, 10]", true),
      number_param("crease_deg", 60, 0, 180, "angle between neighbouring normals that counts as a crease, degrees",
                   true, true),
      color_param("color", {0, 0, 0}, "ink colour, linear RGB >= 0"),
  };
  ink.validate = [](const ParamSet& p) { return filters::validate(ink_params(p)); };
  ink.needs = [](const ParamSet& p, const std::string&) { return filters::ink_semantics(ink_params(p)); };
  ink.run = run_ink;
  types[ink.name] = ink;
}

}  // namespace inkwell::compositor
