#include <inkwell/compositor/node_type.h>

#include <algorithm>
#include <mutex>

namespace inkwell::compositor {

// Built-in node types live in nodes_*.cpp; each file exposes one adder.
void add_io_nodes(std::map<std::string, NodeType>& types);
void add_ink_nodes(std::map<std::string, NodeType>& types);
void add_blend_nodes(std::map<std::string, NodeType>& types);
void add_toon_nodes(std::map<std::string, NodeType>& types);
void add_render_nodes(std::map<std::string, NodeType>& types);
void add_render_gbuffer_nodes(std::map<std::string, NodeType>& types);
void add_silhouette_nodes(std::map<std::string, NodeType>& types);
void add_fur_nodes(std::map<std::string, NodeType>& types);

namespace {

std::map<std::string, NodeType>& registry() {
  // Built on first use: no static-initialisation order between shared libraries.
  static std::map<std::string, NodeType> types = [] {
    std::map<std::string, NodeType> t;
    add_io_nodes(t);
    add_ink_nodes(t);
    add_blend_nodes(t);
    add_toon_nodes(t);
    add_render_nodes(t);
    add_render_gbuffer_nodes(t);
    add_silhouette_nodes(t);
    add_fur_nodes(t);
    return t;
  }();
  return types;
}

}  // namespace

bool NodeContext::uses(const std::string& port) const {
  return std::find(used_outputs.begin(), used_outputs.end(), port) != used_outputs.end();
}

const PortSpec* NodeType::input(const std::string& port) const {
  for (const auto& p : inputs)
    if (p.name == port) return &p;
  return nullptr;
}

const PortSpec* NodeType::output(const std::string& port) const {
  for (const auto& p : outputs)
    if (p.name == port) return &p;
  return nullptr;
}

const ParamSpec* NodeType::param(const std::string& key) const {
  for (const auto& p : params)
    if (p.key == key) return &p;
  return nullptr;
}

const NodeType* find_node_type(const std::string& name) {
  auto& r = registry();
  auto it = r.find(name);
  return it == r.end() ? nullptr : &it->second;
}

std::vector<std::string> node_type_names() {
  std::vector<std::string> names;
  for (const auto& [name, type] : registry()) names.push_back(name);
  return names;
}

void register_node_type(NodeType type) {
  const std::string name = type.name;
  registry()[name] = std::move(type);
}

}  // namespace inkwell::compositor
