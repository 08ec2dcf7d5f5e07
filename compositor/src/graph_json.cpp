// JSON <-> Graph. nlohmann-json stays private to this file.
#include <inkwell/compositor/graph.h>

#include <inkwell/gbuffer/json_text.h>

#include <nlohmann/json.hpp>


namespace inkwell::compositor {
namespace {

using nlohmann::json;

Expected<ParamValue> json_to_param(const json& j, const std::string& where) {
  if (j.is_boolean()) return ParamValue{j.get<bool>()};
  if (j.is_number()) return ParamValue{j.get<double>()};
  if (j.is_string()) return ParamValue{j.get<std::string>()};
  if (j.is_array()) {
    std::vector<double> v;
    for (const auto& e : j) {
      if (!e.is_number()) return Status::usage_error(where + ": arrays may hold numbers only");
      v.push_back(e.get<double>());
    }
    return ParamValue{v};
  }
  return Status::usage_error(where + ": expects a number, bool, string or array of numbers, got " +
                             std::string(j.type_name()));
}

json param_to_json(const ParamValue& v) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* b = std::get_if<bool>(&v)) return *b;
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  return std::get<std::vector<double>>(v);
}

// An object of "name": "node.port" entries (a node's inputs, the graph's outputs), the value of
// `key`, into `out`; `entry` names one entry in messages ("input", "output").
Status parse_sources(const json& j, const std::string& where, const char* key, const char* entry,
                     std::map<std::string, Source>& out) {
  if (!j.is_object()) return Status::usage_error(where + ": key \"" + key + "\" expects an object");
  for (auto e = j.begin(); e != j.end(); ++e) {
    const std::string at = where + ": " + entry + " \"" + e.key() + "\"";
    if (!e->is_string()) return Status::usage_error(at + " expects \"node.port\"");
    auto s = parse_source(e->get<std::string>(), at);
    if (!s) return s.status();
    out[e.key()] = *s;
  }
  return {};
}

Status parse_node(const std::string& src, const std::string& name, const json& j, NodeDecl& node) {
  const std::string where = src + ": node \"" + name + "\"";
  if (!j.is_object()) return Status::usage_error(where + ": expects an object");
  node.name = name;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key == "type") {
      if (!it->is_string()) return Status::usage_error(where + ": key \"type\" expects a string");
      node.type = it->get<std::string>();
    } else if (key == "params") {
      if (!it->is_object()) return Status::usage_error(where + ": key \"params\" expects an object");
      for (auto p = it->begin(); p != it->end(); ++p) {
        auto value = json_to_param(*p, where + ": key \"" + p.key() + "\"");
        if (!value) return value.status();
        node.params[p.key()] = *value;
      }
    } else if (key == "inputs") {
      INKWELL_TRY(parse_sources(*it, where, "inputs", "input", node.inputs));
    } else {
      return Status::usage_error(where + ": unknown key \"" + key + "\" (expected type, params, inputs)");
    }
  }
  if (node.type.empty()) return Status::usage_error(where + ": missing key \"type\"");
  return {};
}

}  // namespace

Expected<Source> parse_source(const std::string& text, const std::string& where) {
  const auto dot = text.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) {
    return Status::usage_error(where + ": \"" + text + "\" is not of the form node.port");
  }
  return Source{text.substr(0, dot), text.substr(dot + 1)};
}

NodeDecl* Graph::find(const std::string& name) {
  for (auto& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}

const NodeDecl* Graph::find(const std::string& name) const {
  for (const auto& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}

Expected<Graph> parse_graph_json(const std::string& text, const std::string& source_name) {
  INKWELL_TRY(gbuffer::check_json_text(text, source_name, ErrorKind::Usage));
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    // Not only parse_error: a number beyond double's range ("1e999") throws
    // out_of_range (found by tests/fuzz, regressions/graph_json/number_overflow_*).
    return Status::usage_error(source_name + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) return Status::usage_error(source_name + ": expects a JSON object at the top");
  Graph g;
  g.source = source_name;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it.key() == "nodes") {
      if (!it->is_object()) return Status::usage_error(source_name + ": key \"nodes\" expects an object");
      for (auto n = it->begin(); n != it->end(); ++n) {
        NodeDecl node;
        INKWELL_TRY(parse_node(source_name, n.key(), *n, node));
        g.nodes.push_back(std::move(node));
      }
    } else if (it.key() == "outputs") {
      INKWELL_TRY(parse_sources(*it, source_name, "outputs", "output", g.outputs));
    } else if (it.key() == "description") {
      if (!it->is_string()) return Status::usage_error(source_name + ": key \"description\" expects a string");
    } else {
      return Status::usage_error(source_name + ": unknown top-level key \"" + it.key() +
                                 "\" (expected nodes, outputs, description)");
    }
  }
  if (g.nodes.empty()) return Status::usage_error(source_name + ": the graph has no nodes");
  return g;
}

Expected<Graph> load_graph_file(const std::string& path) {
  auto text = gbuffer::read_json_file_text(path);
  if (!text) return text.status();
  return parse_graph_json(*text, path);
}

std::string graph_to_json(const Graph& graph) {
  json root;
  root["nodes"] = json::object();
  for (const auto& n : graph.nodes) {
    json jn;
    jn["type"] = n.type;
    if (!n.params.empty()) {
      jn["params"] = json::object();
      for (const auto& [k, v] : n.params) jn["params"][k] = param_to_json(v);
    }
    if (!n.inputs.empty()) {
      jn["inputs"] = json::object();
      for (const auto& [k, v] : n.inputs) jn["inputs"][k] = v.str();
    }
    root["nodes"][n.name] = jn;
  }
  root["outputs"] = json::object();
  for (const auto& [k, v] : graph.outputs) root["outputs"][k] = v.str();
  return root.dump(2);
}

bool is_graph_file(const std::string& path) {
  if (path.size() < 5 || path.compare(path.size() - 5, 5, ".json") != 0) return false;
  auto text = gbuffer::read_json_file_text(path);
  if (!text) return false;
  const json j = json::parse(*text, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("nodes");
}

}  // namespace inkwell::compositor
