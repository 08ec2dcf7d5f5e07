// Small helpers shared by the built-in node files (private).
#pragma once

#include <inkwell/compositor/node_type.h>

#include <algorithm>
#include <string>
#include <vector>

namespace inkwell::compositor::detail {

inline ParamSpec number_param(std::string key, double def, double min, double max, std::string doc,
                              bool min_exclusive = false, bool max_exclusive = false) {
  ParamSpec s;
  s.key = std::move(key);
  s.type = ParamType::Number;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.min_exclusive = min_exclusive;
  s.max_exclusive = max_exclusive;
  s.doc = std::move(doc);
  return s;
}

inline ParamSpec bool_param(std::string key, bool def, std::string doc) {
  ParamSpec s;
  s.key = std::move(key);
  s.type = ParamType::Bool;
  s.default_value = def;
  s.doc = std::move(doc);
  return s;
}

inline ParamSpec string_param(std::string key, std::string def, std::string doc,
                              std::vector<std::string> choices = {}, bool required = false) {
  ParamSpec s;
  s.key = std::move(key);
  s.type = ParamType::String;
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  s.choices = std::move(choices);
  s.required = required;
  return s;
}

inline ParamSpec color_param(std::string key, std::vector<double> def, std::string doc) {
  ParamSpec s;
  s.key = std::move(key);
  s.type = ParamType::Color;
  s.default_value = std::move(def);
  // Bounded, not just finite: a colour above a float's range becomes Inf when cast, and
  // Inf x coverage 0 is NaN (found by the graph fuzz).
  s.min = gbuffer::kColorRange.min;
  s.max = gbuffer::kColorRange.max;
  s.doc = std::move(doc);
  return s;
}

/// `more` appended to `params` (a struct's specs after the scene source's, say).
inline void append_params(std::vector<ParamSpec>& params, const std::vector<ParamSpec>& more) {
  params.insert(params.end(), more.begin(), more.end());
}

/// `specs` inserted into `params` right after the one with key `key` (a node's own params
/// placed among a struct's).
inline void insert_after(std::vector<ParamSpec>& params, const char* key, const std::vector<ParamSpec>& specs) {
  auto at = std::find_if(params.begin(), params.end(), [&](const ParamSpec& s) { return s.key == key; });
  INKWELL_CHECK(at != params.end(), std::string("insert_after: no param ") + key);
  params.insert(at + 1, specs.begin(), specs.end());
}

/// The plane of input `port` (Image or Mask); compile() guarantees presence and type.
inline const PlaneF& input_plane(const NodeContext& ctx, const std::string& port) {
  auto it = ctx.inputs.find(port);
  INKWELL_CHECK(it != ctx.inputs.end() && it->second && it->second->plane, "input " + port + " missing");
  return *it->second->plane;
}

/// Moves the plane of input `port` into `out` when this node holds it alone (an owned Image or
/// Mask among NodeContext::exclusive_inputs); false, and `out` untouched, otherwise.
inline bool take_input_plane(NodeContext& ctx, const std::string& port, PlaneF& out) {
  if (std::find(ctx.exclusive_inputs.begin(), ctx.exclusive_inputs.end(), port) == ctx.exclusive_inputs.end()) {
    return false;
  }
  auto it = ctx.inputs.find(port);
  if (it == ctx.inputs.end() || !it->second || !it->second->plane || !it->second->owned) return false;
  if (it->second.use_count() != 1 || it->second->plane.use_count() != 1) return false;
  // Value::of_image / of_mask made the plane as a non-const object, and nothing else holds it.
  out = std::move(const_cast<PlaneF&>(*it->second->plane));
  return true;
}

inline const gbuffer::GBuffer& input_gbuffer(const NodeContext& ctx, const std::string& port) {
  auto it = ctx.inputs.find(port);
  INKWELL_CHECK(it != ctx.inputs.end() && it->second && it->second->gbuffer, "input " + port + " missing");
  return *it->second->gbuffer;
}

}  // namespace inkwell::compositor::detail
