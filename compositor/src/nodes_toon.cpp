// cel_shade / gooch_shade: relight a G-buffer's normal pass with toon::relight_cel /
// relight_gooch (the forward pass shares their shading functions).
#include "node_helpers.h"

#include <inkwell/toon/relight.h>

#include <limits>

namespace inkwell::compositor {
namespace {

using namespace detail;

toon::Rgb rgb(const std::vector<double>& c) {
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

ParamSpec vector_param(std::string key, std::vector<double> def, std::string doc) {
  ParamSpec s = color_param(std::move(key), std::move(def), std::move(doc));
  s.min = -std::numeric_limits<double>::max();
  s.max = std::numeric_limits<double>::max();
  return s;
}

toon::RelightParams relight_params(const ParamSet& p) {
  toon::RelightParams r;
  r.to_light = rgb(p.color("to_light"));
  r.base_color = rgb(p.color("base_color"));
  return r;
}

toon::CelParams cel_params(const ParamSet& p) {
  toon::CelParams c;
  c.tones = static_cast<int>(p.number("tones"));
  c.dark_below = static_cast<float>(p.number("dark_below"));
  c.highlight_at = static_cast<float>(p.number("highlight_at"));
  c.light = rgb(p.color("light"));
  c.dark = rgb(p.color("dark"));
  c.highlight = rgb(p.color("highlight"));
  return c;
}

toon::GoochParams gooch_params(const ParamSet& p) {
  toon::GoochParams g;
  g.b = static_cast<float>(p.number("b"));
  g.y = static_cast<float>(p.number("y"));
  g.alpha = static_cast<float>(p.number("alpha"));
  g.beta = static_cast<float>(p.number("beta"));
  g.highlight = p.flag("highlight");
  g.shininess = static_cast<float>(p.number("shininess"));
  return g;
}

NodeType relight_node(const char* name, const char* doc) {
  NodeType t;
  t.name = name;
  t.doc = doc;
  t.inputs = {{"gbuffer", ValueType::GBuffer, "normal (view space with a camera); material_id unused"}};
  t.outputs = {{"image", ValueType::Image, "shaded colour, premultiplied, alpha 0 on background"}};
  t.params = {vector_param("to_light", {-0.4, 0.5, 0.77}, "direction toward the light in the normals' space, non-zero"),
              color_param("base_color", {0.8, 0.8, 0.8}, "k_d, scene-linear RGB >= 0")};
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
  ParamSpec tones = number_param("tones", 2, 1, 3, "1 flat, 2 light/dark, 3 light/dark/highlight");
  tones.type = ParamType::Integer;
  cel.params.push_back(tones);
  cel.params.push_back(number_param("dark_below", 0.3, -1, 1, "N.L below this is dark, [-1, 1]"));
  cel.params.push_back(number_param("highlight_at", 0.95, -1, 1, "N.L at or above this is the highlight (3 tones)"));
  cel.params.push_back(color_param("light", {1, 1, 1}, "light band = light * base_color"));
  cel.params.push_back(color_param("dark", {0.4, 0.4, 0.45}, "dark band = dark * base_color"));
  cel.params.push_back(color_param("highlight", {1, 1, 1}, "highlight colour, scene-linear"));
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
  gooch.params.push_back(number_param("b", 0.4, 0, 1, "blue of the cool tint"));
  gooch.params.push_back(number_param("y", 0.4, 0, 1, "yellow of the warm tint"));
  gooch.params.push_back(number_param("alpha", 0.2, 0, 1, "share of base_color in the cool colour"));
  gooch.params.push_back(number_param("beta", 0.6, 0, 1, "share of base_color in the warm colour"));
  gooch.params.push_back(bool_param("highlight", false, "white highlight max(N.H,0)^shininess (needs a camera)"));
  gooch.params.push_back(number_param("shininess", 32, 0, 4096, "highlight exponent; 0 = flat highlight"));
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
