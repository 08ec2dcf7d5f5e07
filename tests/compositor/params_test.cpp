#include <inkwell/compositor/graph.h>
#include <inkwell/compositor/node_type.h>
#include <inkwell/compositor/params.h>
#include <inkwell/fur/fur_pass_params.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/toon/shading.h>
#include <inkwell/toon/silhouette_params.h>

#include <gtest/gtest.h>

using namespace inkwell;
using namespace inkwell::compositor;

TEST(Params, TextParsesByDeclaredType) {
  ParamSpec num;
  num.key = "x";
  EXPECT_EQ(std::get<double>(*parse_param_text(num, "0.25")), 0.25);
  EXPECT_FALSE(parse_param_text(num, "0.25abc").ok());
  ParamSpec flag;
  flag.key = "on";
  flag.type = ParamType::Bool;
  EXPECT_EQ(std::get<bool>(*parse_param_text(flag, "false")), false);
  EXPECT_FALSE(parse_param_text(flag, "maybe").ok());
  ParamSpec col;
  col.key = "c";
  col.type = ParamType::Color;
  EXPECT_EQ(std::get<std::vector<double>>(*parse_param_text(col, "1,0.5,0")), (std::vector<double>{1, 0.5, 0}));
}

TEST(Params, RangeIsCheckedWithOpenEnds) {
  ParamSpec s;
  s.key = "crease_deg";
  s.min = 0;
  s.max = 180;
  s.min_exclusive = s.max_exclusive = true;
  EXPECT_TRUE(check_param(s, 60.0).ok());
  Status at_end = check_param(s, 180.0);
  EXPECT_FALSE(at_end.ok());
  EXPECT_NE(at_end.message().find("(0, 180)"), std::string::npos) << at_end.message();
  EXPECT_FALSE(check_param(s, std::string("60")).ok());
}

TEST(Params, IntegerRejectsFractions) {
  ParamSpec s;
  s.key = "n";
  s.type = ParamType::Integer;
  EXPECT_TRUE(check_param(s, 3.0).ok());
  EXPECT_FALSE(check_param(s, 3.5).ok());
}

TEST(GraphJson, RoundTripsThroughText) {
  Graph g = default_graph();
  g.find("ink")->params["crease_deg"] = 45.0;
  auto back = parse_graph_json(graph_to_json(g), "roundtrip.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back->nodes.size(), g.nodes.size());
  EXPECT_EQ(std::get<double>(back->find("ink")->params.at("crease_deg")), 45.0);
  EXPECT_EQ(back->outputs.at("ink").str(), "ink.coverage");
}

TEST(ApplySet, ParsesAsDeclaredType) {
  Graph g = default_graph();
  ASSERT_TRUE(apply_set(g, "ink.crease_deg=30").ok());
  ASSERT_TRUE(apply_set(g, "ink.crease=false").ok());
  ASSERT_TRUE(apply_set(g, "ink.crease_color=1,0,0").ok());
  EXPECT_EQ(std::get<double>(g.find("ink")->params.at("crease_deg")), 30.0);
  EXPECT_EQ(std::get<bool>(g.find("ink")->params.at("crease")), false);
}

TEST(ApplySet, ErrorsNameNodeAndKey) {
  Graph g = default_graph();
  Status no_node = apply_set(g, "inc.crease_deg=30");
  EXPECT_NE(no_node.message().find("no node \"inc\""), std::string::npos) << no_node.message();
  Status no_key = apply_set(g, "ink.widht=3");
  EXPECT_NE(no_key.message().find("key \"widht\" is not a parameter of ink_lines"), std::string::npos)
      << no_key.message();
  Status bad_value = apply_set(g, "ink.crease_deg=wide");
  EXPECT_NE(bad_value.message().find("expects a number"), std::string::npos) << bad_value.message();
  Status no_eq = apply_set(g, "ink.crease_deg");
  EXPECT_EQ(no_eq.kind(), ErrorKind::Usage);
}

namespace {

const ParamSpec& spec_of(const char* type, const char* key) {
  const NodeType* t = find_node_type(type);
  EXPECT_NE(t, nullptr) << type;
  for (const ParamSpec& s : t->params)
    if (s.key == key) return s;
  ADD_FAILURE() << type << " has no param " << key;
  static const ParamSpec none;
  return none;
}

// Every declared param at its default, then `changes`.
ParamSet defaults_of(const char* type, std::map<std::string, ParamValue> changes) {
  std::map<std::string, ParamValue> values;
  for (const ParamSpec& s : find_node_type(type)->params) values[s.key] = s.default_value;
  for (auto& [k, v] : changes) values[k] = v;
  return ParamSet(values);
}

}  // namespace

TEST(NodeParams, DefaultsAndRangesAreTheStructsOwn) {
  // Built with or without GL: the scene nodes' params come from toon/ and fur/.
  const ParamSpec& thickness = spec_of("render_fur", "thickness");
  EXPECT_EQ(std::get<double>(thickness.default_value), double(fur::StrandParams{}.thickness_texels));
  EXPECT_TRUE(thickness.min_exclusive);
  EXPECT_EQ(thickness.max, 16);
  EXPECT_EQ(std::get<double>(spec_of("render_fur", "kd").default_value), double(fur::FurLighting{}.kd));
  const ParamSpec& tones = spec_of("render_toon", "tones");
  EXPECT_EQ(tones.type, ParamType::Integer);
  EXPECT_EQ(std::get<double>(tones.default_value), toon::CelParams{}.tones);
  EXPECT_NE(tones.doc.find("[1, 3]"), std::string::npos) << tones.doc;
  EXPECT_EQ(spec_of("render_toon", "shading").choices, (std::vector<std::string>{"cel", "gooch"}));
  EXPECT_EQ(std::get<std::string>(spec_of("render_silhouettes", "method").default_value), "explicit_edges");
  EXPECT_EQ(spec_of("render_silhouettes", "method").choices.size(), 6u);
  // The node exposes every field of the library's table, so none of its params is out of reach.
  for (const auto& f : toon::silhouette_fields()) spec_of("render_silhouettes", f.key);
  EXPECT_EQ(std::get<double>(spec_of("render_silhouettes", "offset_units").default_value),
            double(toon::SilhouetteParams{}.offset_units));
  EXPECT_EQ(spec_of("render_silhouettes", "format").choices, (std::vector<std::string>{"float32", "rgba16", "rgba8"}));
  EXPECT_EQ(std::get<double>(spec_of("gooch_shade", "shininess").default_value), double(toon::GoochParams{}.shininess));
  EXPECT_EQ(spec_of("cel_shade", "light").max, 65504);
  EXPECT_EQ(spec_of("render_gbuffer", "format").choices, (std::vector<std::string>{"float32", "rgba16", "rgba8"}));
  EXPECT_EQ(std::get<double>(spec_of("mix", "factor").default_value), 0.5);
  EXPECT_EQ(std::get<double>(spec_of("read_exr", "background_depth").default_value),
            gbuffer::BackgroundParams{}.depth_cutoff);
}

TEST(NodeParams, SceneNodesCheckCrossFieldRulesWithoutRunning) {
  const ParamSet bands = defaults_of("render_toon", {{"file", std::string("x.json")}, {"highlight_at", 0.1}});
  const Status st = find_node_type("render_toon")->validate(bands);
  EXPECT_EQ(st.kind(), ErrorKind::Usage);
  EXPECT_NE(st.message().find("highlight_at = 0.1 is below dark_below = 0.3"), std::string::npos) << st.message();
  const ParamSet fur_defaults = defaults_of("render_fur", {{"file", std::string("x.json")}});
  EXPECT_TRUE(find_node_type("render_fur")->validate(fur_defaults).ok());
}
