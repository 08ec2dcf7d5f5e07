// compile() and run(): the graph is evaluated on demand.
//
// compile walks back from the requested outputs, drops every node none of them
// needs, checks every node (known type, known keys, types and ranges, connected
// ports of matching types, no cycles, outputs that exist), counts consumers, and
// tells each G-buffer producer which semantic planes its remaining consumers
// read: nothing else is decoded. run executes the plan in dependency order and
// frees each result after its last consumer; the Trace records each node that
// ran with its wall time and the bytes it allocated.
#pragma once

#include <inkwell/compositor/graph.h>
#include <inkwell/compositor/node_type.h>
#include <inkwell/compositor/value.h>

#include <map>
#include <string>
#include <vector>

namespace inkwell::compositor {

struct PlanStep {
  std::string node;
  const NodeType* type = nullptr;
  ParamSet params;
  std::map<std::string, Source> inputs;
  std::vector<std::string> semantics;  ///< for G-buffer producers: planes consumers need
  std::vector<std::string> optional_semantics;  ///< ... and planes they use when the source has them
};

struct Plan {
  std::string source;  ///< graph source name, for messages
  std::vector<PlanStep> steps;           ///< in dependency order
  std::map<std::string, Source> outputs;  ///< the requested ones only
  std::map<Source, int> consumers;       ///< how many steps/outputs read each result
  std::vector<std::string> culled;       ///< nodes dropped because no requested output needs them
};

/// Plan the graph for `requested` outputs (empty = all outputs of the graph).
/// All errors are Usage errors naming the graph source, the node and the key.
Expected<Plan> compile(const Graph& graph, const std::vector<std::string>& requested = {});

/// G-buffers handed over from the caller's memory, by gbuffer_input node `name` param.
struct RunInputs {
  std::map<std::string, const gbuffer::GBuffer*> gbuffers;
  /// GL nodes leave their results on the GPU for the GL nodes after them (a chain never leaves
  /// the GPU until an output is written); false: each reads its result back at once (the
  /// read-back chain, for comparison).
  bool gpu_values = true;
};

struct TraceEntry {
  std::string node;
  std::string type;
  double milliseconds = 0;
  size_t bytes = 0;  ///< bytes of the results this node allocated
  std::vector<std::string> notes;
};

struct Trace {
  std::vector<TraceEntry> entries;  ///< nodes that ran, in order
  std::vector<std::string> culled;  ///< nodes that did not run
  size_t peak_bytes = 0;            ///< most bytes of results alive at once
  std::string to_text() const;      ///< human-readable, one node per line
  /// The notes that start with "warning: " (a guess or an approximation the user should know
  /// of even without --trace: the CLI prints them on stderr), each once, in order.
  std::vector<std::string> warnings() const;
};

struct Results {
  std::map<std::string, Value> outputs;  ///< by output name
};

/// Run a compiled plan. Errors carry the node name ("node \"read\": ...").
Expected<Results> run(const Plan& plan, const RunInputs& inputs = {}, Trace* trace = nullptr);

}  // namespace inkwell::compositor
