// over / multiply / mix: premultiplied RGBA in linear light (blend.h).
#include "node_helpers.h"

#include <inkwell/compositor/blend.h>

#ifdef INKWELL_HAVE_GL
#include "gpu_values.h"

#include <inkwell/gl/blend_gl.h>
#endif

namespace inkwell::compositor {
namespace {

using namespace detail;

using BinaryOp = std::function<Status(const PlaneF&, const PlaneF&, const ParamSet&, PlaneF&)>;
using InPlaceOp = std::function<Status(PlaneF&, const PlaneF&, const ParamSet&)>;

// `in_place` (optional): the same op writing into input `a`, used when the node is a's last
// reader (NodeContext::exclusive_inputs): one image less in memory, the same values.
NodeType binary_node(std::string name, std::string doc, const char* a, const char* b, BinaryOp op,
                     InPlaceOp in_place = {}) {
  NodeType t;
  t.name = std::move(name);
  t.doc = std::move(doc);
  t.inputs = {{a, ValueType::Image, "RGBA premultiplied"}, {b, ValueType::Image, "RGBA premultiplied"}};
  t.outputs = {{"image", ValueType::Image, "RGBA premultiplied"}};
  const std::string pa = a, pb = b;
  t.run = [pa, pb, op, in_place](NodeContext& ctx) {
    PlaneF taken;
    if (in_place && take_input_plane(ctx, pa, taken)) {
      INKWELL_TRY(in_place(taken, input_plane(ctx, pb), *ctx.params));
      ctx.outputs["image"] = Value::of_image(std::move(taken));
      return Status{};
    }
    PlaneF out;
    INKWELL_TRY(op(input_plane(ctx, pa), input_plane(ctx, pb), *ctx.params, out));
    ctx.outputs["image"] = Value::of_image(std::move(out));
    return Status{};
  };
  return t;
}

#ifdef INKWELL_HAVE_GL
// Both images on the GPU (a GL chain): over there, into a new texture; else on the CPU.
bool both_on_gpu(const NodeContext& ctx) {
  return gpu_image(*ctx.inputs.at("fg")) && gpu_image(*ctx.inputs.at("bg"));
}

Status over_on_gpu(NodeContext& ctx) {
  const gl::Texture& fg = *gpu_image(*ctx.inputs.at("fg"))->texture;
  const gl::Texture& bg = *gpu_image(*ctx.inputs.at("bg"))->texture;
  auto out = gl::Texture::make(fg.context(), fg.width(), fg.height(), gl::kTextureRgba32F, "over");
  if (!out) return out.status();
  INKWELL_TRY(gl::over_textures(fg.context(), fg, bg, **out));
  ctx.outputs["image"] = Value::of_gpu(ValueType::Image, std::make_shared<GpuImage>(std::move(*out)));
  return {};
}
#endif

}  // namespace

void add_blend_nodes(std::map<std::string, NodeType>& types) {
  // The default graph's ink image is read by "over" alone, which then writes into it.
  NodeType over_node = binary_node(
      "over", "fg over bg (Porter-Duff)", "fg", "bg",
      [](const PlaneF& f, const PlaneF& b, const ParamSet&, PlaneF& o) { return over(f, b, o); },
      [](PlaneF& f, const PlaneF& b, const ParamSet&) { return over_in_place(f, b); });
#ifdef INKWELL_HAVE_GL
  over_node.takes_gpu_values = both_on_gpu;
  over_node.run = [on_cpu = over_node.run](NodeContext& ctx) { return both_on_gpu(ctx) ? over_on_gpu(ctx) : on_cpu(ctx); };
#endif
  types["over"] = over_node;
  types["multiply"] = binary_node("multiply", "a multiplied with b", "a", "b",
                                  [](const PlaneF& x, const PlaneF& y, const ParamSet&, PlaneF& o) {
                                    return multiply(x, y, o);
                                  });
  NodeType m = binary_node("mix", "a*(1-factor) + b*factor", "a", "b",
                           [](const PlaneF& x, const PlaneF& y, const ParamSet& p, PlaneF& o) {
                             return mix(x, y, fill_params(p, mix_fields()).factor, o);
                           });
  m.params = param_specs(mix_fields());
  types["mix"] = m;
}

}  // namespace inkwell::compositor
