// Built-in pass-name presets, auto-detection and --ch style overrides.
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/pass_presets.h>

#include <algorithm>
#include <set>

namespace inkwell::gbuffer {

namespace {

using Names = std::vector<std::string>;
// semantic -> candidate channel lists, best first.
using Candidates = std::vector<std::pair<std::string, std::vector<Names>>>;

struct Preset {
  std::string name;
  bool layer_prefix;  ///< names carry a view-layer prefix ("<layer>.Normal.X"), any layer
  Candidates candidates;
};

const std::vector<Preset>& presets() {
  static const std::vector<Preset> table = {
      {"blender", true,
       {{kColor, {{"Combined.R", "Combined.G", "Combined.B", "Combined.A"}, {"Combined.R", "Combined.G", "Combined.B"}}},
        {kNormal, {{"Normal.X", "Normal.Y", "Normal.Z"}}},
        {kDepth, {{"Depth.Z"}}},
        {kObjectId, {{"IndexOB.X"}}},
        {kMaterialId, {{"IndexMA.X"}}}}},
      {"arnold", false,
       {{kColor, {{"R", "G", "B", "A"}, {"R", "G", "B"}}},
        {kNormal, {{"N.R", "N.G", "N.B"}}},
        {kDepth, {{"Z"}}},
        {kObjectId, {{"ID"}}}}},
      {"nuke", false,
       {{kColor,
         {{"rgba.red", "rgba.green", "rgba.blue", "rgba.alpha"}, {"R", "G", "B", "A"}, {"R", "G", "B"}}},
        {kNormal, {{"N.red", "N.green", "N.blue"}, {"normals.X", "normals.Y", "normals.Z"}}},
        {kDepth, {{"depth.Z"}}}}},
      {"generic", false,
       {{kColor, {{"R", "G", "B", "A"}, {"R", "G", "B"}}},
        {kNormal, {{"N.X", "N.Y", "N.Z"}}},
        {kDepth, {{"Z"}}}}},
  };
  return table;
}

bool known_semantic(const std::string& s) {
  const auto& names = semantic_names();
  if (std::find(names.begin(), names.end(), s) != names.end()) return true;
  return s.size() > 6 && s.compare(0, 6, "other:") == 0;
}

std::string join(const Names& names, const char* sep) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? sep : "") + names[i];
  return out;
}

std::map<std::string, Names> apply_preset(const Preset& preset, const std::string& prefix,
                                          const std::set<std::string>& have) {
  std::map<std::string, Names> found;
  for (const auto& [semantic, lists] : preset.candidates) {
    for (const Names& list : lists) {
      Names full;
      for (const std::string& n : list) full.push_back(prefix + n);
      if (std::all_of(full.begin(), full.end(), [&](const std::string& n) { return have.count(n) != 0; })) {
        found[semantic] = full;
        break;
      }
    }
  }
  return found;
}

// For prefixed presets, every "<layer>." in front of a known pass name is a
// candidate layer; the one that yields the most semantics wins (file order on ties).
// `forced`: the one prefix to use ("ViewLayer."), for every preset.
std::map<std::string, Names> match_preset(const Preset& preset, const Names& file_channels,
                                          const std::set<std::string>& have, const std::string& forced) {
  if (!forced.empty()) return apply_preset(preset, forced, have);
  if (!preset.layer_prefix) return apply_preset(preset, "", have);
  Names prefixes;
  for (const std::string& ch : file_channels) {
    for (const auto& [semantic, lists] : preset.candidates) {
      for (const Names& list : lists) {
        const std::string& first = list.front();
        if (ch.size() < first.size() || ch.compare(ch.size() - first.size(), first.size(), first) != 0) continue;
        const std::string prefix = ch.substr(0, ch.size() - first.size());
        if (!prefix.empty() && prefix.back() != '.') continue;
        if (std::find(prefixes.begin(), prefixes.end(), prefix) == prefixes.end()) prefixes.push_back(prefix);
      }
    }
  }
  std::map<std::string, Names> best;
  for (const std::string& prefix : prefixes) {
    auto found = apply_preset(preset, prefix, have);
    if (found.size() > best.size()) best = std::move(found);
  }
  return best;
}

Expected<Names> resolve_override(const std::string& semantic, const std::string& spec,
                                 const std::set<std::string>& have) {
  const int n = semantic_channels(semantic);
  const std::string item = semantic + "=" + spec;
  if (spec.find(',') != std::string::npos) {
    Names list;
    size_t start = 0;
    while (true) {
      const size_t comma = spec.find(',', start);
      list.push_back(spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const bool count_ok = static_cast<int>(list.size()) == n || (semantic == kColor && list.size() == 3);
    if (!count_ok) {
      return Status::usage_error("channel override " + item + ": " + semantic + " takes " + std::to_string(n) +
                                 " channels, got " + std::to_string(list.size()));
    }
    for (const std::string& c : list) {
      if (c.empty()) return Status::usage_error("channel override " + item + ": empty channel name");
      if (!have.count(c)) return Status::input_error("channel override " + item + ": no channel " + c + " in the file");
    }
    return list;
  }
  std::vector<Names> suffixes;
  if (n == 1) {
    suffixes = {{""}, {".Z"}, {".X"}, {".R"}, {".Y"}, {".V"}};
  } else if (n == 3) {
    suffixes = {{".X", ".Y", ".Z"}, {".R", ".G", ".B"}, {".x", ".y", ".z"}, {".red", ".green", ".blue"}};
  } else {
    suffixes = {{".R", ".G", ".B", ".A"}, {".red", ".green", ".blue", ".alpha"}, {".R", ".G", ".B"}};
  }
  Names tried;
  for (const Names& sfx : suffixes) {
    Names full;
    for (const std::string& s : sfx) full.push_back(spec + s);
    if (std::all_of(full.begin(), full.end(), [&](const std::string& c) { return have.count(c) != 0; })) return full;
    tried.push_back(join(full, "/"));
  }
  return Status::input_error("channel override " + item + ": none of " + join(tried, ", ") + " is in the file");
}

}  // namespace

std::string layer_of(const std::string& channel) {
  const size_t dot = channel.find('.');
  if (dot == std::string::npos || channel.find('.', dot + 1) == std::string::npos) return "";
  return channel.substr(0, dot);
}

std::vector<std::string> layer_names(const std::vector<std::string>& file_channels) {
  Names out;
  for (const std::string& c : file_channels) {
    const std::string l = layer_of(c);
    if (!l.empty() && std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
  }
  return out;
}

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Preset& p : presets()) n.push_back(p.name);
    return n;
  }();
  return names;
}

Expected<std::map<std::string, std::string>> parse_channel_overrides(const std::vector<std::string>& items) {
  std::map<std::string, std::string> out;
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      return Status::usage_error("channel override \"" + item + "\": expected semantic=channels (e.g. normal=N)");
    }
    const std::string semantic = item.substr(0, eq);
    if (!known_semantic(semantic)) {
      return Status::usage_error("channel override \"" + item + "\": unknown semantic \"" + semantic +
                                 "\" (known: " + join(semantic_names(), ", ") + ", other:<name>)");
    }
    if (!out.emplace(semantic, item.substr(eq + 1)).second) {
      return Status::usage_error("channel override \"" + item + "\": semantic " + semantic + " given twice");
    }
  }
  return out;
}

Expected<PassMapping> map_passes(const std::vector<std::string>& file_channels, const std::string& preset,
                                 const std::map<std::string, std::string>& overrides, const std::string& layer) {
  const std::set<std::string> have(file_channels.begin(), file_channels.end());
  PassMapping mapping;
  const std::string forced = layer.empty() ? "" : layer + ".";
  if (!layer.empty()) {
    const Names layers = layer_names(file_channels);
    if (std::find(layers.begin(), layers.end(), layer) == layers.end()) {
      return Status::input_error("no layer \"" + layer + "\" (layers: " +
                                 (layers.empty() ? std::string("none") : join(layers, ", ")) + ")");
    }
  }
  if (preset.empty()) {
    // Auto-detect: a preset that finds geometry (normal or depth) beats one
    // that does not; then more semantics win; then table order.
    int best_score = -1;
    for (const Preset& p : presets()) {
      mapping.tried.push_back(p.name);
      auto found = match_preset(p, file_channels, have, forced);
      const bool geometry = found.count(kNormal) || found.count(kDepth);
      const int score = (geometry ? 100 : 0) + static_cast<int>(found.size());
      if (score > best_score) {
        best_score = score;
        mapping.preset = p.name;
        mapping.channels = std::move(found);
      }
    }
  } else {
    auto it = std::find_if(presets().begin(), presets().end(), [&](const Preset& p) { return p.name == preset; });
    if (it == presets().end()) {
      return Status::usage_error("unknown preset \"" + preset + "\" (known: " + join(preset_names(), ", ") + ")");
    }
    mapping.preset = it->name;
    mapping.tried = {it->name};
    mapping.channels = match_preset(*it, file_channels, have, forced);
  }

  for (const auto& [semantic, spec] : overrides) {
    if (!known_semantic(semantic)) {
      return Status::usage_error("channel override " + semantic + "=" + spec + ": unknown semantic \"" + semantic +
                                 "\" (known: " + join(semantic_names(), ", ") + ", other:<name>)");
    }
    if (spec.empty()) return Status::usage_error("channel override " + semantic + "=: empty channel list");
    Expected<Names> names = resolve_override(semantic, spec, have);
    if (!names) return names.status();
    mapping.channels[semantic] = std::move(*names);
  }
  if (!overrides.empty() && mapping.channels.size() == overrides.size()) mapping.preset = "override";
  mapping.layer = layer;
  for (const auto& [semantic, names] : mapping.channels) {
    if (mapping.layer.empty() && !names.empty()) mapping.layer = layer_of(names.front());
  }
  return mapping;
}

Status require_semantics(const std::string& file, const PassMapping& mapping,
                         const std::vector<std::string>& file_channels, const std::vector<std::string>& needed) {
  Names missing;
  for (const std::string& s : needed) {
    if (!mapping.channels.count(s) && std::find(missing.begin(), missing.end(), s) == missing.end()) {
      missing.push_back(s);
    }
  }
  if (missing.empty()) return {};
  std::string msg = file + ": no " + join(missing, ", ") + (missing.size() == 1 ? " pass" : " passes");
  msg += " (found: " + (file_channels.empty() ? std::string("no channels") : join(file_channels, ","));
  if (!mapping.tried.empty()) {
    msg += std::string("; tried preset") + (mapping.tried.size() > 1 ? "s " : " ") + join(mapping.tried, ", ");
  }
  msg += ")";
  return Status::input_error(msg);
}

}  // namespace inkwell::gbuffer
