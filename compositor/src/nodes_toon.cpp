// cel_shade / gooch_shade: relight a G-buffer's normal pass with toon::relight_cel /
// relight_gooch (the forward pass shares their shading functions).
#include "node_helpers.h"

#include <inkwell/toon/relight.h>

namespace inkwell::compositor {
namespace {

using namespace detail;

toon::RelightParams relight_params(const ParamSet& p) { return fill_params(p, toon::relight_fields()); }

toon::CelParams cel_params(const ParamSet& p) { return fill_params(p, toon::cel_fields()); }

// ramp_size is left out: the CPU evaluates the ramp exactly, without a texture.
const gbuffer::FieldTable<toon::GoochParams>& gooch_node_fields() {
  static const auto table =
      gbuffer::pick_fields(toon::gooch_fields(), {"b", "y", "alpha", "beta", "highlight", "shininess"});
  return table;
}

toon::GoochParams gooch_params(const ParamSet& p) { return fill_params(p, gooch_node_fields()); }

NodeType relight_node(const char* name, const char* doc) {
  NodeType t;
  t.name = name;
  t.doc = doc;
  t.inputs = {{"gbuffer", ValueType::GBuffer, "normal (view space with a camera); material_id unused"}};
  t.outputs = {{"image", ValueType::Image, "shaded colour, premultiplied, alpha 0 on background"}};
  t.params = param_specs(toon::relight_fields());
  t.needs = [](const ParamSet&, const std::string&) { return std::vector<PlaneNeed>{{gbuffer::kNormal}}; };
  return t;
}

Status run_into(NodeContext& ctx, const std::function<Status(const gbuffer::GBuffer&, PlaneF&)>& op) {
  PlaneF out;
  INKWELL_TRY(op(input_gbuffer(ctx, "gbuffer"), out));
  ctx.outputs["image"] = Value::of_image(std::move(out));
  return {};
}

}  // namespace

void add_toon_nodes(std::map<std::string, NodeType>& types) {
  NodeType cel = relight_node("cel_shade", "Cel shading (1, 2 or 3 tones by N.L thresholds) of the normal pass.");
  append_params(cel.params, param_specs(toon::cel_fields()));
  cel.validate = [](const ParamSet& p) {
    INKWELL_TRY(toon::validate(cel_params(p)));
    return toon::validate(relight_params(p));
  };
  cel.run = [](NodeContext& ctx) {
    return run_into(ctx, [&](const gbuffer::GBuffer& gb, PlaneF& out) {
      return toon::relight_cel(gb, cel_params(*ctx.params), relight_params(*ctx.params), out, &ctx.notes);
    });
  };
  types[cel.name] = cel;

  NodeType gooch = relight_node("gooch_shade", "Gooch warm-to-cool shading (Gooch et al. 1998) of the normal pass.");
  append_params(gooch.params, param_specs(gooch_node_fields()));
  gooch.validate = [](const ParamSet& p) {
    INKWELL_TRY(toon::validate(gooch_params(p)));
    return toon::validate(relight_params(p));
  };
  gooch.run = [](NodeContext& ctx) {
    return run_into(ctx, [&](const gbuffer::GBuffer& gb, PlaneF& out) {
      return toon::relight_gooch(gb, gooch_params(*ctx.params), relight_params(*ctx.params), out, &ctx.notes);
    });
  };
  types[gooch.name] = gooch;
}

}  // namespace inkwell::compositor
