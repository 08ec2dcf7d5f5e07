// over / multiply / mix: premultiplied RGBA in linear light (blend.h).
#include "node_helpers.h"

#include <inkwell/compositor/blend.h>

namespace inkwell::compositor {
namespace {

using namespace detail;

NodeType binary_node(std::string name, std::string doc, const char* a, const char* b,
                     std::function<Status(const PlaneF&, const PlaneF&, const ParamSet&, PlaneF&)> op) {
  NodeType t;
  t.name = std::move(name);
  t.doc = std::move(doc);
  t.inputs = {{a, ValueType::Image, "RGBA premultiplied"}, {b, ValueType::Image, "RGBA premultiplied"}};
  t.outputs = {{"image", ValueType::Image, "RGBA premultiplied"}};
  const std::string pa = a, pb = b;
  t.run = [pa, pb, op](NodeContext& ctx) {
    PlaneF out;
    INKWELL_TRY(op(input_plane(ctx, pa), input_plane(ctx, pb), *ctx.params, out));
    ctx.outputs["image"] = Value::of_image(std::move(out));
    return Status{};
  };
  return t;
}

}  // namespace

void add_blend_nodes(std::map<std::string, NodeType>& types) {
  NodeType over_node = binary_node("over", "fg over bg (Porter-Duff)", "fg", "bg",
                                   [](const PlaneF& f, const PlaneF& b, const ParamSet&, PlaneF& o) {
                                     return over(f, b, o);
                                   });
  // The last reader of fg (the default graph's ink image) writes the result into it: one
  // image less in memory, the same values.
  over_node.run = [](NodeContext& ctx) {
    PlaneF fg;
    if (take_input_plane(ctx, "fg", fg)) {
      INKWELL_TRY(over_in_place(fg, input_plane(ctx, "bg")));
      ctx.outputs["image"] = Value::of_image(std::move(fg));
      return Status{};
    }
    PlaneF out;
    INKWELL_TRY(over(input_plane(ctx, "fg"), input_plane(ctx, "bg"), out));
    ctx.outputs["image"] = Value::of_image(std::move(out));
    return Status{};
  };
  types["over"] = over_node;
  types["multiply"] = binary_node("multiply", "a multiplied with b", "a", "b",
                                  [](const PlaneF& x, const PlaneF& y, const ParamSet&, PlaneF& o) {
                                    return multiply(x, y, o);
                                  });
  NodeType m = binary_node("mix", "a*(1-factor) + b*factor", "a", "b",
                           [](const PlaneF& x, const PlaneF& y, const ParamSet& p, PlaneF& o) {
                             return mix(x, y, static_cast<float>(p.number("factor")), o);
                           });
  m.params = {number_param("factor", 0.5, 0, 1, "weight of b, [0, 1]")};
  types["mix"] = m;
}

}  // namespace inkwell::compositor
