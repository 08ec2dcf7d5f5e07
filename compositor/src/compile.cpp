// compile(): check the whole graph, then plan only what the requested outputs need.
#include <inkwell/gbuffer/suggest.h>

#include <inkwell/compositor/evaluate.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <algorithm>
#include <functional>
#include <set>

namespace inkwell::compositor {
namespace {

using inkwell::suggestion;

std::string node_where(const Graph& g, const std::string& node) { return g.source + ": node \"" + node + "\""; }

/// Fill defaults, check every key against the type's specs, then the type's own validate.
Expected<ParamSet> resolve_params(const Graph& g, const NodeDecl& n, const NodeType& t) {
  const std::string where = node_where(g, n.name);
  std::vector<std::string> keys;
  for (const auto& s : t.params) keys.push_back(s.key);
  for (const auto& [key, value] : n.params) {
    if (!t.param(key)) {
      return Status::usage_error(where + ": key \"" + key + "\" is not a parameter of " + t.name +
                                 (keys.empty() ? std::string(" (it has none)") : suggestion(key, keys)));
    }
  }
  std::map<std::string, ParamValue> values;
  for (const auto& spec : t.params) {
    auto it = n.params.find(spec.key);
    const ParamValue& v = it == n.params.end() ? spec.default_value : it->second;
    Status s = check_param(spec, v);
    if (!s.ok()) return s.with_context(where);
    values[spec.key] = v;
  }
  ParamSet set(std::move(values));
  if (t.validate) {
    Status s = t.validate(set);
    if (!s.ok()) return Status::usage_error(where + ": " + s.message());
  }
  return set;
}

Status check_connections(const Graph& g, const NodeDecl& n, const NodeType& t) {
  const std::string where = node_where(g, n.name);
  std::vector<std::string> ports;
  for (const auto& p : t.inputs) ports.push_back(p.name);
  for (const auto& [port, src] : n.inputs) {
    const PortSpec* in = t.input(port);
    if (!in) {
      return Status::usage_error(where + ": input \"" + port + "\" is not an input of " + t.name +
                                 (ports.empty() ? std::string(" (it has none)") : suggestion(port, ports)));
    }
    const NodeDecl* producer = g.find(src.node);
    if (!producer) {
      return Status::usage_error(where + ": input \"" + port + "\" refers to node \"" + src.node +
                                 "\", which does not exist");
    }
    const NodeType* pt = find_node_type(producer->type);
    if (!pt) continue;  // reported on the producer itself
    const PortSpec* out = pt->output(src.port);
    if (!out) {
      std::vector<std::string> outs;
      for (const auto& o : pt->outputs) outs.push_back(o.name);
      return Status::usage_error(where + ": input \"" + port + "\" refers to \"" + src.str() + "\", but " +
                                 pt->name + " has no output \"" + src.port + "\"" + suggestion(src.port, outs));
    }
    if (out->type != in->type) {
      return Status::usage_error(where + ": input \"" + port + "\" expects " + to_string(in->type) + " but \"" +
                                 src.str() + "\" is " + to_string(out->type));
    }
  }
  for (const auto& p : t.inputs) {
    if (!n.inputs.count(p.name)) {
      return Status::usage_error(where + ": input \"" + p.name + "\" (" + to_string(p.type) +
                                 ") is not connected");
    }
  }
  return {};
}

/// Depth-first topological order of the whole graph; reports the first cycle as a path.
Status topological_order(const Graph& g, std::vector<const NodeDecl*>& order) {
  enum Mark { kNone, kActive, kDone };
  std::map<std::string, Mark> mark;
  std::vector<std::string> stack;
  std::function<Status(const NodeDecl&)> visit = [&](const NodeDecl& n) -> Status {
    if (mark[n.name] == kDone) return {};
    if (mark[n.name] == kActive) {
      auto start = std::find(stack.begin(), stack.end(), n.name);
      std::string path;
      for (auto it = start; it != stack.end(); ++it) path += *it + " -> ";
      return Status::usage_error(g.source + ": cycle: " + path + n.name);
    }
    mark[n.name] = kActive;
    stack.push_back(n.name);
    for (const auto& [port, src] : n.inputs) INKWELL_TRY(visit(*g.find(src.node)));
    stack.pop_back();
    mark[n.name] = kDone;
    order.push_back(&n);
    return {};
  };
  for (const auto& n : g.nodes) INKWELL_TRY(visit(n));
  return {};
}

}  // namespace

Expected<Plan> compile(const Graph& g, const std::vector<std::string>& requested_in) {
  // 1. Every node on its own: known type, unique name, params, connections.
  std::set<std::string> names;
  std::map<std::string, ParamSet> params;
  for (const auto& n : g.nodes) {
    if (!names.insert(n.name).second) return Status::usage_error(node_where(g, n.name) + ": defined twice");
    const NodeType* t = find_node_type(n.type);
    if (!t) {
      return Status::usage_error(node_where(g, n.name) + ": unknown node type \"" + n.type + "\"" +
                                 suggestion(n.type, node_type_names()));
    }
    auto p = resolve_params(g, n, *t);
    if (!p) return p.status();
    params[n.name] = std::move(*p);
  }
  for (const auto& n : g.nodes) INKWELL_TRY(check_connections(g, n, *find_node_type(n.type)));
  std::vector<const NodeDecl*> order;
  INKWELL_TRY(topological_order(g, order));

  // 2. Outputs: the requested ones exist and point at real ports.
  std::vector<std::string> all_outputs;
  for (const auto& [name, src] : g.outputs) all_outputs.push_back(name);
  if (all_outputs.empty()) return Status::usage_error(g.source + ": the graph declares no outputs");
  const std::vector<std::string> requested = requested_in.empty() ? all_outputs : requested_in;
  Plan plan;
  plan.source = g.source;
  for (const auto& name : requested) {
    auto it = g.outputs.find(name);
    if (it == g.outputs.end()) {
      return Status::usage_error(g.source + ": no output \"" + name + "\"" + suggestion(name, all_outputs));
    }
    const NodeDecl* producer = g.find(it->second.node);
    if (!producer) {
      return Status::usage_error(g.source + ": output \"" + name + "\" refers to node \"" + it->second.node +
                                 "\", which does not exist");
    }
    if (!find_node_type(producer->type)->output(it->second.port)) {
      return Status::usage_error(g.source + ": output \"" + name + "\" refers to \"" + it->second.str() +
                                 "\", which " + producer->type + " does not produce");
    }
    plan.outputs[name] = it->second;
    plan.consumers[it->second] += 1;
  }

  // 3. Walk back from the outputs; everything else is culled.
  std::set<std::string> needed;
  std::function<void(const std::string&)> mark = [&](const std::string& node) {
    if (!needed.insert(node).second) return;
    for (const auto& [port, src] : g.find(node)->inputs) mark(src.node);
  };
  for (const auto& [name, src] : plan.outputs) mark(src.node);

  std::map<std::string, size_t> step_of;
  for (const NodeDecl* n : order) {
    if (!needed.count(n->name)) {
      plan.culled.push_back(n->name);
      continue;
    }
    PlanStep step;
    step.node = n->name;
    step.type = find_node_type(n->type);
    step.params = params[n->name];
    step.inputs = n->inputs;
    step_of[n->name] = plan.steps.size();
    plan.steps.push_back(std::move(step));
  }

  // 4. Consumers, and the G-buffer planes each producer must deliver.
  for (const auto& step : plan.steps) {
    for (const auto& [port, src] : step.inputs) {
      plan.consumers[src] += 1;
      if (step.type->input(port)->type != ValueType::GBuffer || !step.type->needs) continue;
      PlanStep& producer = plan.steps[step_of[src.node]];
      for (const PlaneNeed& need : step.type->needs(step.params, port)) {
        auto& list = need.optional ? producer.optional_semantics : producer.semantics;
        if (std::find(list.begin(), list.end(), need.semantic) == list.end()) list.push_back(need.semantic);
      }
    }
  }
  for (auto& step : plan.steps) {
    // A plane one consumer requires and another only wants is required.
    auto& opt = step.optional_semantics;
    opt.erase(std::remove_if(opt.begin(), opt.end(),
                             [&](const std::string& s) {
                               return std::find(step.semantics.begin(), step.semantics.end(), s) !=
                                      step.semantics.end();
                             }),
              opt.end());
  }
  for (auto& step : plan.steps) {
    // Fixed order (color, normal, depth, ...) so traces and reads are reproducible.
    const auto& order_ref = gbuffer::semantic_names();
    auto by_order = [&](const std::string& a, const std::string& b) {
      return std::find(order_ref.begin(), order_ref.end(), a) < std::find(order_ref.begin(), order_ref.end(), b);
    };
    std::stable_sort(step.semantics.begin(), step.semantics.end(), by_order);
    std::stable_sort(step.optional_semantics.begin(), step.optional_semantics.end(), by_order);
  }
  return plan;
}

}  // namespace inkwell::compositor
