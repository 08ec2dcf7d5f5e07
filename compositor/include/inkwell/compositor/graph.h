// The compositing graph as declared: nodes with a type, raw params and input
// connections, plus the named outputs. Nothing runs here; compile() (evaluate.h)
// checks and plans it.
//
// JSON form (see samples/graphs/default.json):
//   { "nodes":   { "read": {"type": "read_exr", "params": {"file": "in.exr"}},
//                  "ink":  {"type": "ink_lines", "inputs": {"gbuffer": "read.gbuffer"}} },
//     "outputs": { "ink": "ink.coverage" } }
#pragma once

#include <inkwell/compositor/params.h>
#include <inkwell/gbuffer/status.h>

#include <map>
#include <string>
#include <vector>

namespace inkwell::compositor {

/// A node's output port, written "node.port".
struct Source {
  std::string node;
  std::string port;
  std::string str() const { return node + "." + port; }
  bool operator<(const Source& o) const { return node < o.node || (node == o.node && port < o.port); }
  bool operator==(const Source& o) const { return node == o.node && port == o.port; }
};

/// Parse "node.port"; the message names `where` when the text has no dot.
Expected<Source> parse_source(const std::string& text, const std::string& where);

struct NodeDecl {
  std::string name;
  std::string type;
  std::map<std::string, ParamValue> params;  ///< raw; checked against the type at compile
  std::map<std::string, Source> inputs;      ///< input port -> producer
};

struct Graph {
  std::string source = "<graph>";  ///< file name or "<default graph>", for messages
  std::vector<NodeDecl> nodes;
  std::map<std::string, Source> outputs;  ///< output name -> producer

  NodeDecl* find(const std::string& name);
  const NodeDecl* find(const std::string& name) const;
};

/// Parse a graph from JSON text. Errors name `source_name`, the node and the key.
Expected<Graph> parse_graph_json(const std::string& text, const std::string& source_name);
/// Read and parse a graph file.
Expected<Graph> load_graph_file(const std::string& path);
/// True when `path` is a .json file whose top level is an object with a "nodes" key (a graph,
/// not a scene). Unreadable or invalid files are not graphs (their loader reports why).
bool is_graph_file(const std::string& path);
/// Serialise (for --print-graph and round-trip tests).
std::string graph_to_json(const Graph& graph);

/// read_exr -> ink_lines -> over the beauty. Outputs: "image" (inked beauty, RGBA),
/// "ink" (all ink coverage, grey), "ink.silhouette", "ink.border", "ink.crease",
/// "ink.material", "ink.object" (per-type coverage), "beauty".
Graph default_graph();

/// Apply one "node.key=value" assignment (--set); the value is parsed as the key's
/// declared type. Errors name the node and the key.
Status apply_set(Graph& graph, const std::string& assignment);

}  // namespace inkwell::compositor
