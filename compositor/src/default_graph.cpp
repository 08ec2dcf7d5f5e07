#include <inkwell/compositor/graph.h>
#include <inkwell/compositor/node_type.h>

namespace inkwell::compositor {

Graph default_graph() {
  Graph g;
  g.source = "<default graph>";
  g.nodes.push_back({"read", "read_exr", {}, {}});
  g.nodes.push_back({"beauty", "pass", {{"name", std::string("color")}}, {{"gbuffer", {"read", "gbuffer"}}}});
  g.nodes.push_back({"ink", "ink_lines", {}, {{"gbuffer", {"read", "gbuffer"}}}});
  g.nodes.push_back({"comp", "over", {}, {{"fg", {"ink", "image"}}, {"bg", {"beauty", "image"}}}});
  g.outputs["image"] = {"comp", "image"};
  g.outputs["ink"] = {"ink", "coverage"};
  // Named as the EXR layers they become with --output all (downstream compositing styles them apart).
  for (const char* type : {"silhouette", "border", "crease", "material", "object"}) {
    g.outputs[std::string("ink.") + type] = {"ink", type};
  }
  g.outputs["beauty"] = {"beauty", "image"};
  return g;
}

Status apply_set(Graph& graph, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
    return Status::usage_error("--set \"" + assignment + "\": expects node.key=value");
  }
  const std::string node_name = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  NodeDecl* node = graph.find(node_name);
  if (!node) {
    std::string names;
    for (const auto& n : graph.nodes) names += (names.empty() ? "" : ", ") + n.name;
    return Status::usage_error("--set " + assignment + ": " + graph.source + " has no node \"" + node_name +
                               "\" (nodes: " + names + ")");
  }
  const NodeType* type = find_node_type(node->type);
  if (!type) return Status::usage_error("--set " + assignment + ": node \"" + node_name + "\" has unknown type \"" +
                                        node->type + "\"");
  const ParamSpec* spec = type->param(key);
  if (!spec) {
    std::string keys;
    for (const auto& p : type->params) keys += (keys.empty() ? "" : ", ") + p.key;
    return Status::usage_error("--set " + assignment + ": node \"" + node_name + "\": key \"" + key +
                               "\" is not a parameter of " + type->name + " (parameters: " + keys + ")");
  }
  auto value = parse_param_text(*spec, text);
  if (!value) return value.status().with_context("--set " + assignment + ": node \"" + node_name + "\"");
  node->params[key] = *value;
  return {};
}

}  // namespace inkwell::compositor
