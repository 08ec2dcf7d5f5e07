// run_sweep's preparation: checking the axes, planning every combination before any
// pixel work, and running each distinct read_exr configuration once.
#include <inkwell/gbuffer/suggest.h>
#include "sweep_internal.h"

#include <inkwell/gbuffer/gbuffer.h>

#include <algorithm>

namespace inkwell::compositor::detail {
namespace {

/// The declared type of graph output `name`, or nullptr when it does not resolve.
const PortSpec* output_port(const Graph& g, const std::string& name) {
  auto it = g.outputs.find(name);
  if (it == g.outputs.end()) return nullptr;
  const NodeDecl* n = g.find(it->second.node);
  const NodeType* t = n ? find_node_type(n->type) : nullptr;
  return t ? t->output(it->second.port) : nullptr;
}

bool is_mask_output(const Graph& g, const std::string& name) {
  const PortSpec* p = output_port(g, name);
  return p && p->type == ValueType::Mask;
}

std::string label_of(const std::vector<SweepAxis>& axes, const std::vector<std::string>& values) {
  std::string s;
  for (size_t i = 0; i < axes.size(); ++i) s += (i ? ", " : "") + axes[i].key + "=" + values[i];
  return s.empty() ? "(no axes)" : s;
}

Status set_values(Graph& g, const std::vector<SweepAxis>& axes, const std::vector<std::string>& values) {
  for (size_t i = 0; i < axes.size(); ++i) {
    const auto dot = axes[i].key.find('.');
    NodeDecl* node = g.find(axes[i].key.substr(0, dot));
    INKWELL_CHECK(node, "axis node vanished: " + axes[i].key);
    const ParamSpec* spec = find_node_type(node->type)->param(axes[i].key.substr(dot + 1));
    auto v = parse_param_text(*spec, values[i]);
    if (!v) return v.status().with_context("--vary " + axes[i].text);
    node->params[spec->key] = *v;
  }
  return {};
}

/// Identity of a reader's work: node name and every resolved parameter.
std::string reader_key(const PlanStep& s) {
  std::string key = s.node;
  for (const auto& [k, v] : s.params.values()) key += "\n" + k + "=" + format_param(v);
  return key;
}

void add_semantics(std::vector<std::string>& into, const std::vector<std::string>& more) {
  for (const auto& s : more)
    if (std::find(into.begin(), into.end(), s) == into.end()) into.push_back(s);
  const auto& order = gbuffer::semantic_names();
  std::stable_sort(into.begin(), into.end(), [&](const std::string& a, const std::string& b) {
    return std::find(order.begin(), order.end(), a) < std::find(order.begin(), order.end(), b);
  });
}

}  // namespace

Status check_axes(const Graph& g, const std::vector<SweepAxis>& axes) {
  for (size_t i = 0; i < axes.size(); ++i) {
    const SweepAxis& a = axes[i];
    const std::string where = "--vary " + (a.text.empty() ? a.key : a.text);
    for (size_t j = 0; j < i; ++j)
      if (axes[j].key == a.key) return Status::usage_error(where + ": key " + a.key + " is varied twice");
    if (a.values.empty()) return Status::usage_error(where + ": no values");
    const auto dot = a.key.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == a.key.size()) {
      return Status::usage_error(where + ": expects a node.param key");
    }
    const std::string node_name = a.key.substr(0, dot), key = a.key.substr(dot + 1);
    const NodeDecl* node = g.find(node_name);
    if (!node) {
      std::vector<std::string> names;
      for (const auto& n : g.nodes) names.push_back(n.name);
      return Status::usage_error(where + ": " + g.source + " has no node \"" + node_name + "\"" +
                                 (names.empty() ? std::string() : suggestion(node_name, names)));
    }
    const NodeType* type = find_node_type(node->type);
    if (!type) return Status::usage_error(where + ": node \"" + node_name + "\" has unknown type \"" + node->type + "\"");
    const ParamSpec* spec = type->param(key);
    if (!spec) {
      std::vector<std::string> keys;
      for (const auto& p : type->params) keys.push_back(p.key);
      return Status::usage_error(where + ": node \"" + node_name + "\": key \"" + key + "\" is not a parameter of " +
                                 type->name + (keys.empty() ? std::string(" (it has none)") : suggestion(key, keys)));
    }
    for (const std::string& text : a.values) {
      auto v = parse_param_text(*spec, text);
      Status s = v ? check_param(*spec, *v) : v.status();
      if (!s.ok()) return s.with_context(where + ": node \"" + node_name + "\"");
    }
  }
  return {};
}

Expected<SweepOutputs> add_sweep_outputs(Graph& g, const SweepRequest& r) {
  SweepOutputs outs;
  outs.requested.push_back(r.base.output_name);
  const PortSpec* main = output_port(g, r.base.output_name);
  if (main && main->type == ValueType::GBuffer) {
    return Status::usage_error(g.source + ": output \"" + r.base.output_name +
                               "\" is a G-buffer, which cannot be drawn on a contact sheet");
  }
  if (!r.reference.empty()) {
    if (!r.score_output.empty()) {
      if (!is_mask_output(g, r.score_output)) {
        return Status::usage_error("--score-output " + r.score_output + ": " + g.source +
                                   " has no mask output of that name");
      }
      outs.scored = r.score_output;
    } else if (is_mask_output(g, r.base.output_name)) {
      outs.scored = r.base.output_name;
    } else if (is_mask_output(g, "ink")) {
      outs.scored = "ink";
    } else {
      return Status::usage_error("--ref " + r.reference + ": output \"" + r.base.output_name +
                                 "\" is not a mask and the graph has no \"ink\" mask output; pick one with --score-output");
    }
    if (outs.scored != r.base.output_name) outs.requested.push_back(outs.scored);
  }
  std::vector<std::pair<std::string, Source>> added;
  for (const auto& n : g.nodes) {
    if (n.type != "ink_lines") continue;
    for (const auto& port : find_node_type(n.type)->outputs) {
      if (port.type != ValueType::Mask) continue;
      std::string name = "sweep:" + n.name + "." + port.name;
      while (g.outputs.count(name)) name += "'";
      added.push_back({name, {n.name, port.name}});
      outs.ink.push_back({name, n.name + "." + port.name});
      outs.requested.push_back(name);
    }
  }
  for (auto& [name, src] : added) g.outputs[name] = src;
  return outs;
}

Status plan_combinations(const Graph& base, const SweepRequest& r, const SweepOutputs& outs,
                         std::vector<Combination>& combos, std::vector<SharedRead>& reads) {
  const size_t n = combination_count(r.axes);
  std::vector<std::string> read_keys;
  combos.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    Combination c;
    c.values = combination_values(r.axes, i);
    const std::string where = "--vary combination " + std::to_string(i + 1) + " (" + label_of(r.axes, c.values) + ")";
    Graph g = base;
    INKWELL_TRY(set_values(g, r.axes, c.values));
    auto declared = compile(g, outs.requested);
    if (!declared) return declared.status().with_context(where);
    c.declared = std::move(*declared);
    for (const PlanStep& step : c.declared.steps) {
      if (step.type->name != "read_exr") continue;
      const std::string key = reader_key(step);
      auto it = std::find(read_keys.begin(), read_keys.end(), key);
      size_t k = static_cast<size_t>(it - read_keys.begin());
      if (it == read_keys.end()) {
        read_keys.push_back(key);
        SharedRead sr;
        sr.step = step;
        sr.step.semantics.clear();
        sr.input_name = "sweep:" + step.node + "#" + std::to_string(k);
        reads.push_back(std::move(sr));
      }
      add_semantics(reads[k].step.semantics, step.semantics);
      NodeDecl* node = g.find(step.node);
      node->type = "gbuffer_input";
      node->params = {{"name", reads[k].input_name}};
    }
    auto runnable = compile(g, outs.requested);
    if (!runnable) return runnable.status().with_context(where + " (with the shared G-buffer)");
    c.runnable = std::move(*runnable);
    combos.push_back(std::move(c));
  }
  return {};
}

Expected<size_t> run_shared_reads(const std::string& source, std::vector<SharedRead>& reads,
                                  std::vector<std::string>& notes) {
  size_t ran = 0;
  for (SharedRead& sr : reads) {
    const Source src{sr.step.node, "gbuffer"};
    Plan p;
    p.source = source;
    p.steps = {sr.step};
    p.outputs["gbuffer"] = src;
    p.consumers[src] = 1;
    Trace t;
    auto res = run(p, {}, &t);
    if (!res) return res.status();
    for (const auto& e : t.entries) {
      if (e.type == "read_exr") ++ran;
      for (const auto& note : e.notes) notes.push_back(e.node + ": " + note);
    }
    sr.gbuffer = res->outputs.at("gbuffer").gbuffer;
    if (!sr.gbuffer) return Status::internal_error(source + ": node \"" + sr.step.node + "\" gave no G-buffer");
  }
  return ran;
}

}  // namespace inkwell::compositor::detail
