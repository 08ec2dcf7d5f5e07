// Every graph error is caught by compile(), before any pixel work, and names
// the graph, the node and the key.
#include "test_graphs.h"

#include <gtest/gtest.h>

using namespace inkwell;
using namespace inkwell::compositor;

namespace {

std::string compile_error(const Graph& g, const std::vector<std::string>& outputs = {}) {
  auto plan = compile(g, outputs);
  EXPECT_FALSE(plan.ok());
  if (plan.ok()) return "";
  EXPECT_EQ(plan.status().kind(), ErrorKind::Usage);
  return plan.status().message();
}

Graph parse(const char* text) {
  auto g = parse_graph_json(text, "g.json");
  EXPECT_TRUE(g.ok()) << g.status().message();
  return g.ok() ? *g : Graph{};
}

}  // namespace

TEST(GraphErrors, UnknownNodeTypeSuggestsNearest) {
  Graph g = parse(R"({"nodes": {"i": {"type": "ink_line"}}, "outputs": {"o": "i.coverage"}})");
  EXPECT_EQ(compile_error(g), "g.json: node \"i\": unknown node type \"ink_line\" (did you mean \"ink_lines\"?)");
}

TEST(GraphErrors, MisspelledKeyNamesNodeAndKey) {
  Graph g = test::memory_graph();
  g.find("ink")->params["crease_dg"] = 45.0;
  EXPECT_EQ(compile_error(g),
            "test.json: node \"ink\": key \"crease_dg\" is not a parameter of ink_lines (did you mean \"crease_deg\"?)");
}

TEST(GraphErrors, WrongValueType) {
  Graph g = test::memory_graph();
  g.find("ink")->params["crease"] = std::string("yes");
  EXPECT_EQ(compile_error(g), "test.json: node \"ink\": key \"crease\" expects a bool, got \"yes\"");
  g.find("ink")->params["crease"] = true;
  g.find("ink")->params["crease_deg"] = std::vector<double>{45};  // "got 45" read as the number it wants
  EXPECT_EQ(compile_error(g), "test.json: node \"ink\": key \"crease_deg\" expects a number, got an array [45]");
}

TEST(GraphErrors, ValueOutOfRange) {
  Graph g = test::memory_graph();
  g.find("ink")->params["crease_deg"] = 200.0;
  EXPECT_EQ(compile_error(g), "test.json: node \"ink\": key \"crease_deg\" = 200 is outside (0, 180)");
}

TEST(GraphErrors, RequiredFileMissing) {
  Graph g = default_graph();
  EXPECT_EQ(compile_error(g), "<default graph>: node \"read\": key \"file\" is required");
}

TEST(GraphErrors, CycleIsReportedAsAPath) {
  Graph g = parse(R"({"nodes": {
      "a": {"type": "over", "inputs": {"fg": "b.image", "bg": "c.image"}},
      "b": {"type": "over", "inputs": {"fg": "a.image", "bg": "c.image"}},
      "in": {"type": "gbuffer_input"},
      "c": {"type": "pass", "inputs": {"gbuffer": "in.gbuffer"}}},
    "outputs": {"o": "a.image"}})");
  EXPECT_EQ(compile_error(g), "g.json: cycle: a -> b -> a");
}

TEST(GraphErrors, PortTypeMismatch) {
  Graph g = test::memory_graph();
  g.find("comp")->inputs["fg"] = {"ink", "coverage"};
  EXPECT_EQ(compile_error(g), "test.json: node \"comp\": input \"fg\" expects image but \"ink.coverage\" is mask");
}

TEST(GraphErrors, UnknownProducerPort) {
  Graph g = test::memory_graph();
  g.find("comp")->inputs["fg"] = {"ink", "imag"};
  EXPECT_EQ(compile_error(g),
            "test.json: node \"comp\": input \"fg\" refers to \"ink.imag\", but ink_lines has no output \"imag\" "
            "(did you mean \"image\"?)");
}

TEST(GraphErrors, UnknownProducerNode) {
  Graph g = test::memory_graph();
  g.find("comp")->inputs["bg"] = {"beuty", "image"};
  EXPECT_EQ(compile_error(g), "test.json: node \"comp\": input \"bg\" refers to node \"beuty\", which does not exist");
}

TEST(GraphErrors, UnconnectedInput) {
  Graph g = test::memory_graph();
  g.find("comp")->inputs.erase("bg");
  EXPECT_EQ(compile_error(g), "test.json: node \"comp\": input \"bg\" (image) is not connected");
}

TEST(GraphErrors, OutputNobodyProduces) {
  Graph g = test::memory_graph();
  g.outputs["lines"] = {"inker", "coverage"};
  EXPECT_EQ(compile_error(g, {"lines"}),
            "test.json: output \"lines\" refers to node \"inker\", which does not exist");
  g.outputs["lines"] = {"ink", "width"};
  EXPECT_EQ(compile_error(g, {"lines"}),
            "test.json: output \"lines\" refers to \"ink.width\", which ink_lines does not produce");
}

TEST(GraphErrors, RequestedOutputNotInGraph) {
  Graph g = test::memory_graph();
  EXPECT_EQ(compile_error(g, {"imag"}), "test.json: no output \"imag\" (did you mean \"image\"?)");
}

TEST(GraphErrors, DuplicateNodeName) {
  Graph g = test::memory_graph();
  g.nodes.push_back(g.nodes[0]);
  EXPECT_EQ(compile_error(g), "test.json: node \"in\": defined twice");
}

// A key given twice in one object was accepted, the last winning; a node name given twice is a
// key twice in "nodes". A number beyond a double is named, not "not valid JSON" alone.
TEST(GraphJsonErrors, DuplicateKeysAndOverflowingNumbersAreRefused) {
  auto type_twice = parse_graph_json(R"({"nodes": {"a": {"type": "nope", "type": "over"}}})", "g.json");
  ASSERT_FALSE(type_twice.ok());
  EXPECT_EQ(type_twice.status().kind(), ErrorKind::Usage);
  EXPECT_EQ(type_twice.status().message(),
            "g.json: key \"type\" is given twice in \"nodes.a\" (the last would win silently)");
  auto node_twice = parse_graph_json(R"({"nodes": {"a": {"type": "over"}, "a": {"type": "over"}}})", "g.json");
  EXPECT_EQ(node_twice.status().message(), "g.json: key \"a\" is given twice in \"nodes\" (the last would win silently)");
  auto top_twice = parse_graph_json(R"({"nodes": {"a": {"type": "over"}}, "nodes": {}})", "g.json");
  EXPECT_EQ(top_twice.status().message(), "g.json: key \"nodes\" is given twice in the top object (the last would win silently)");
  auto huge = parse_graph_json(R"({"nodes": {"a": {"type": "over", "params": {"x": 1e999}}}})", "g.json");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.status().message().find("number overflow parsing '1e999'"), std::string::npos) << huge.status().message();
}

// A graph path that is a folder, or a stream without end, is named as such before any parse.
TEST(GraphJsonErrors, FoldersAndEndlessFilesAreRefused) {
  auto folder = load_graph_file(".");
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.status().message(), ".: is a folder, not a JSON file");
  auto endless = load_graph_file("/dev/zero");
  ASSERT_FALSE(endless.ok());
  EXPECT_EQ(endless.status().kind(), ErrorKind::Input);
  EXPECT_EQ(endless.status().message(), "/dev/zero: larger than 16 MiB, the most a JSON file may hold");
}

TEST(GraphJsonErrors, MalformedDocumentsNameTheKey) {
  auto bad_json = parse_graph_json("{nodes:", "g.json");
  ASSERT_FALSE(bad_json.ok());
  EXPECT_NE(bad_json.status().message().find("g.json: not valid JSON"), std::string::npos);

  auto bad_top = parse_graph_json(R"({"nodes": {"a": {"type": "over"}}, "output": {}})", "g.json");
  EXPECT_EQ(bad_top.status().message(), "g.json: unknown top-level key \"output\" (expected nodes, outputs, description)");

  auto no_type = parse_graph_json(R"({"nodes": {"a": {"params": {}}}})", "g.json");
  EXPECT_EQ(no_type.status().message(), "g.json: node \"a\": missing key \"type\"");

  auto bad_key = parse_graph_json(R"({"nodes": {"a": {"type": "over", "param": {}}}})", "g.json");
  EXPECT_EQ(bad_key.status().message(), "g.json: node \"a\": unknown key \"param\" (expected type, params, inputs)");

  auto bad_src = parse_graph_json(R"({"nodes": {"a": {"type": "over", "inputs": {"fg": "b"}}}})", "g.json");
  EXPECT_EQ(bad_src.status().message(), "g.json: node \"a\": input \"fg\": \"b\" is not of the form node.port");

  auto bad_param = parse_graph_json(R"({"nodes": {"a": {"type": "over", "params": {"k": {"x": 1}}}}})", "g.json");
  EXPECT_NE(bad_param.status().message().find("g.json: node \"a\": key \"k\": expects"), std::string::npos);
}
