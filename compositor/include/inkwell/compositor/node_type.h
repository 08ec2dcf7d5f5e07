// Node types: what a node declares (typed ports, parameter specs, which G-buffer
// planes it reads) and the one call it makes. A node wraps one op; the math
// lives in the modules (filters::detect_ink, compositor::over, ...).
//
// Built-in types (`inkwell nodes` lists them with ports and parameters): read_exr,
// gbuffer_input, pass, ink_lines, over, multiply, mix, cel_shade, gooch_shade, render_gbuffer,
// render_toon, render_silhouettes, render_fur.
// A renderer can register its own with register_node_type().
#pragma once

#include <inkwell/compositor/params.h>
#include <inkwell/compositor/value.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace inkwell::compositor {

struct RunInputs;

/// A G-buffer plane a node reads (a gbuffer semantic, e.g. "normal"); an optional one is read
/// when the source has it (ids: a file without them still inks).
struct PlaneNeed {
  std::string semantic;
  bool optional = false;
  bool operator==(const PlaneNeed& o) const { return semantic == o.semantic && optional == o.optional; }
};

struct PortSpec {
  std::string name;
  ValueType type = ValueType::Image;
  std::string doc;
};

/// What a node's run function sees.
struct NodeContext {
  std::string node;                                          ///< node name
  const ParamSet* params = nullptr;                          ///< resolved, checked
  std::map<std::string, std::shared_ptr<const Value>> inputs;  ///< by input port
  std::map<std::string, Value> outputs;                      ///< to fill, by output port
  /// Producers of G-buffers: the semantic planes the remaining consumers read, and those
  /// they read only when the source has them (ids: a file without them still inks).
  std::vector<std::string> semantics;
  std::vector<std::string> optional_semantics;
  const RunInputs* run_inputs = nullptr;
  /// GL nodes may leave their results on the GPU (RunInputs::gpu_values).
  bool gpu_values = true;
  std::vector<std::string> notes;  ///< facts for the trace (channels read, NaN counts, assumptions)
  /// The node's output ports that a later step or a requested output reads; a node may skip
  /// the work of the others (it must still fill every port, e.g. with an empty value).
  std::vector<std::string> used_outputs;
  bool uses(const std::string& port) const;
  /// Input ports whose value no one else holds: this node is its last consumer, it is no
  /// requested output, and no other port of this node reads it. The node may take such a plane
  /// (take_input_plane in node_helpers.h) and write its result into it instead of a new one.
  std::vector<std::string> exclusive_inputs;
};

struct NodeType {
  std::string name;
  std::string doc;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  /// Draws a mesh scene (params file, camera, width, height): the CLI's input file and
  /// --camera go to every such node of a graph.
  bool scene_source = false;
  /// Checks across fields, after each field passed its own spec. May be empty.
  std::function<Status(const ParamSet&)> validate;
  /// The G-buffer planes this node reads from its gbuffer input `port`. May be empty.
  std::function<std::vector<PlaneNeed>(const ParamSet&, const std::string& port)> needs;
  std::function<Status(NodeContext&)> run;
  /// Whether run() takes the inputs as they are when some live on the GPU (Value::gpu), given
  /// its params, inputs and used outputs. Empty or false: the evaluator downloads them first.
  std::function<bool(const NodeContext&)> takes_gpu_values;

  const PortSpec* input(const std::string& port) const;
  const PortSpec* output(const std::string& port) const;
  const ParamSpec* param(const std::string& key) const;
};

/// The type named `name`, or nullptr.
const NodeType* find_node_type(const std::string& name);
/// All registered type names, sorted.
std::vector<std::string> node_type_names();
/// Add (or replace) a node type. Not thread-safe against concurrent compile().
void register_node_type(NodeType type);

}  // namespace inkwell::compositor
