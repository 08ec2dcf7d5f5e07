// Built-in pass-name presets, auto-detection and --ch style overrides.
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/pass_presets.h>

#include <algorithm>
#include <set>

namespace inkwell::gbuffer {

namespace {

using Names = std::vector<std::string>;

// One pass a renderer writes: its name, and what it holds under that name. The names and
// conventions are cited in docs/gbuffer.md ("Renderers").
struct PassName {
  std::string semantic;
  std::string name;          ///< "" = a beauty's bare R,G,B(,A)
  std::string normal_space;  ///< normals: "world", "view", "view_left_handed"
  std::string depth;         ///< depth: "planar", "inverse", "normalized"
  std::vector<std::vector<std::string>> spelled = {};  ///< spellings(semantic, name), filled once
};

struct Preset {
  std::string name;
  bool layer_prefix;  ///< names carry a view-layer prefix ("<layer>.Normal.X"), any layer
  std::vector<PassName> passes;  ///< best first within a semantic
};

// The channel lists a pass name can be written as, best first.
std::vector<Names> spellings(const std::string& semantic, const std::string& name) {
  static const std::vector<Names> kVector = {
      {"X", "Y", "Z"}, {"R", "G", "B"}, {"x", "y", "z"}, {"r", "g", "b"}, {"red", "green", "blue"}};
  static const std::vector<Names> kColors = {{"R", "G", "B", "A"}, {"r", "g", "b", "a"},
                                             {"red", "green", "blue", "alpha"}, {"R", "G", "B"},
                                             {"r", "g", "b"}, {"red", "green", "blue"}};
  static const Names kScalar = {"", "Z", "X", "R", "Y", "V", "z", "x", "r"};
  std::vector<Names> out;
  const int n = semantic_channels(semantic);
  if (n == 1) {
    for (const std::string& sfx : kScalar) out.push_back({sfx.empty() ? name : name + "." + sfx});
    return out;
  }
  const std::string base = name.empty() ? "" : name + ".";
  for (const Names& sfx : n == 3 ? kVector : kColors) {
    if (name.empty() && sfx.front() != "R") continue;  // a bare beauty is R,G,B(,A)
    Names full;
    for (const std::string& c : sfx) full.push_back(base + c);
    out.push_back(std::move(full));
  }
  return out;
}

PassName pass(const char* semantic, const char* name) { return PassName{semantic, name, "", ""}; }
PassName normal(const char* name, const char* space) { return PassName{kNormal, name, space, ""}; }
PassName depth(const char* name, const char* convention) { return PassName{kDepth, name, "", convention}; }

const std::vector<Preset>& presets() {
  static std::vector<Preset> table = {
      // Cycles and EEVEE write the same pass names (EEVEE has no IndexOB/IndexMA).
      {"blender", true,
       {pass(kColor, "Combined"), normal("Normal", "world"), depth("Depth", "planar"), pass(kObjectId, "IndexOB"),
        pass(kMaterialId, "IndexMA")}},
      {"arnold", false,
       {pass(kColor, ""), pass(kColor, "RGBA"), normal("N", "world"), depth("Z", "planar"), pass(kObjectId, "ID"),
        pass(kMaterialId, "matID")}},
      {"renderman", false, {pass(kColor, "Ci"), normal("Nn", "view_left_handed"), depth("z", "planar")}},
      {"vray", false,
       {pass(kColor, ""), normal("VRayNormals", "view"), depth("VRayZDepth", "normalized"),
        pass(kObjectId, "VRayRenderID"), pass(kMaterialId, "VRayMtlID")}},
      {"redshift", false,
       {pass(kColor, ""), normal("N", "world"), depth("Z", "planar"), pass(kObjectId, "ObjectID"),
        pass(kMaterialId, "MaterialID")}},
      {"karma", false, {pass(kColor, ""), pass(kColor, "C"), normal("N", ""), depth("Pz", "planar")}},
      {"nuke", false, {pass(kColor, "rgba"), normal("N", ""), normal("normals", ""), depth("depth", "inverse")}},
      {"generic", false, {pass(kColor, ""), normal("N", ""), depth("Z", "")}},
  };
  static const bool spelled = [] {
    for (Preset& p : table)
      for (PassName& n : p.passes) n.spelled = spellings(n.semantic, n.name);
    return true;
  }();
  (void)spelled;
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

struct Found {
  const PassName* pass = nullptr;
  Names channels;
};

// What `preset` finds in the file with every name prefixed by `prefix`: semantic -> pass.
std::map<std::string, Found> apply_preset(const Preset& preset, const std::string& prefix,
                                          const std::set<std::string>& have) {
  std::map<std::string, Found> found;
  for (const PassName& pass : preset.passes) {
    if (found.count(pass.semantic)) continue;
    for (const Names& list : pass.spelled) {
      Names full;
      for (const std::string& n : list) full.push_back(prefix + n);
      if (std::all_of(full.begin(), full.end(), [&](const std::string& n) { return have.count(n) != 0; })) {
        found[pass.semantic] = Found{&pass, full};
        break;
      }
    }
  }
  return found;
}

// For prefixed presets, every "<layer>." in front of a known pass name is a candidate layer;
// the one that yields the most semantics wins (file order on ties).
// `forced`: the one prefix to use ("ViewLayer."), for every preset.
std::map<std::string, Found> match_preset(const Preset& preset, const Names& file_channels,
                                          const std::set<std::string>& have, const std::string& forced) {
  if (!forced.empty()) return apply_preset(preset, forced, have);
  if (!preset.layer_prefix) return apply_preset(preset, "", have);
  Names prefixes;
  for (const std::string& ch : file_channels) {
    for (const PassName& pass : preset.passes) {
      for (const Names& list : pass.spelled) {
        const std::string& first = list.front();
        if (ch.size() < first.size() || ch.compare(ch.size() - first.size(), first.size(), first) != 0) continue;
        const std::string prefix = ch.substr(0, ch.size() - first.size());
        if (!prefix.empty() && prefix.back() != '.') continue;
        if (std::find(prefixes.begin(), prefixes.end(), prefix) == prefixes.end()) prefixes.push_back(prefix);
      }
    }
  }
  std::map<std::string, Found> best;
  for (const std::string& prefix : prefixes) {
    auto found = apply_preset(preset, prefix, have);
    if (found.size() > best.size()) best = std::move(found);
  }
  return best;
}

// The value every preset sharing a name agrees on, "" when they differ.
std::string agreed(const std::vector<const PassName*>& sharing, std::string PassName::*field) {
  std::string value = sharing.front()->*field;
  for (const PassName* p : sharing)
    if (p->*field != value) return "";
  return value;
}

// Per plane across `consulted` (table order): the first preset whose name is in the file wins;
// later presets naming the same channels share it, naming others are recorded as `others`.
void match_planes(const std::vector<const Preset*>& consulted, const Names& file_channels,
                  const std::set<std::string>& have, const std::string& forced, PassMapping& mapping) {
  std::vector<std::map<std::string, Found>> per_preset;
  for (const Preset* p : consulted) per_preset.push_back(match_preset(*p, file_channels, have, forced));
  std::map<int, int> explained;  // preset index -> score of the planes whose channels it names
  for (const std::string& semantic : semantic_names()) {
    int first = -1;
    std::vector<const PassName*> sharing;
    PlaneMatch m;
    for (size_t i = 0; i < consulted.size(); ++i) {
      auto it = per_preset[i].find(semantic);
      if (it == per_preset[i].end()) continue;
      const Found& f = it->second;
      if (first < 0) {
        first = static_cast<int>(i);
        mapping.channels[semantic] = f.channels;
        m.preset = consulted[i]->name;
        m.pass = f.pass->name.empty() ? join(f.channels, ",") : f.pass->name;
      } else if (f.channels == mapping.channels[semantic]) {
        m.shared_with.push_back(consulted[i]->name);
      } else {
        m.others.push_back(consulted[i]->name + ": " + join(f.channels, ","));
        continue;
      }
      sharing.push_back(f.pass);
      explained[static_cast<int>(i)] += semantic == kNormal || semantic == kDepth ? 101 : 1;
    }
    if (first < 0) continue;
    m.normal_space = semantic == kNormal ? agreed(sharing, &PassName::normal_space) : "";
    m.depth = semantic == kDepth ? agreed(sharing, &PassName::depth) : "";
    mapping.matched[semantic] = std::move(m);
  }
  // The preset that explains the most (geometry first); table order on a tie.
  int best = -1, best_score = 0;
  for (const auto& [i, score] : explained) {
    if (score > best_score) {
      best = i;
      best_score = score;
    }
  }
  mapping.preset = best < 0 ? "" : consulted[best]->name;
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
  std::vector<const Preset*> consulted;
  for (const Preset& p : presets()) {
    if (preset.empty() || p.name == preset) consulted.push_back(&p);
  }
  if (consulted.empty()) {
    return Status::usage_error("unknown preset \"" + preset + "\" (known: " + join(preset_names(), ", ") + ")");
  }
  for (const Preset* p : consulted) mapping.tried.push_back(p->name);
  match_planes(consulted, file_channels, have, forced, mapping);

  for (const auto& [semantic, spec] : overrides) {
    if (!known_semantic(semantic)) {
      return Status::usage_error("channel override " + semantic + "=" + spec + ": unknown semantic \"" + semantic +
                                 "\" (known: " + join(semantic_names(), ", ") + ", other:<name>)");
    }
    if (spec.empty()) return Status::usage_error("channel override " + semantic + "=: empty channel list");
    Expected<Names> names = resolve_override(semantic, spec, have);
    if (!names) return names.status();
    mapping.channels[semantic] = std::move(*names);
    PlaneMatch m;
    m.preset = "override";
    m.pass = spec;
    mapping.matched[semantic] = std::move(m);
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
  if (!mapping.layer.empty()) msg += " in layer " + mapping.layer;
  msg += " (found: " + (file_channels.empty() ? std::string("no channels") : join(file_channels, ","));
  if (!mapping.tried.empty()) {
    msg += std::string("; tried preset") + (mapping.tried.size() > 1 ? "s " : " ") + join(mapping.tried, ", ");
  }
  msg += ")";
  return Status::input_error(msg);
}

std::vector<std::string> find_position_pass(const std::vector<std::string>& file_channels, const std::string& layer,
                                            const std::string& name, std::vector<std::string>* tried) {
  const std::set<std::string> have(file_channels.begin(), file_channels.end());
  const Names names = name.empty() ? Names{"Position", "P", "__Pworld", "Pworld", "Pcam"} : Names{name};
  std::vector<std::string> prefixes = {layer.empty() ? "" : layer + "."};
  // Blender's Position pass sits in a view layer: without --layer, every layer is looked in.
  if (layer.empty() && name.empty())
    for (const std::string& l : layer_names(file_channels)) prefixes.push_back(l + ".");
  for (const std::string& prefix : prefixes) {
    for (const std::string& n : names) {
      for (const Names& list : spellings(kNormal, prefix + n)) {  // a normal's spellings: any 3-vector
        if (std::all_of(list.begin(), list.end(), [&](const std::string& c) { return have.count(c) != 0; })) return list;
      }
      if (tried) tried->push_back(prefix + n);
    }
  }
  return {};
}

std::vector<std::string> describe_mapping(const PassMapping& mapping) {
  std::vector<std::string> out;
  for (const auto& [semantic, names] : mapping.channels) {
    auto it = mapping.matched.find(semantic);
    const bool crypto = it != mapping.matched.end() && it->second.preset == "cryptomatte";
    std::string line = semantic + " <- " +
                       (crypto ? names.front() + " ... " + names.back() + " (" + std::to_string(names.size() / 2) +
                                     " id/coverage pairs)"
                               : join(names, ", "));
    if (it != mapping.matched.end()) {
      const PlaneMatch& m = it->second;
      if (m.preset == "override") {
        line += ": --ch " + semantic + "=" + m.pass;
      } else if (m.preset == "cryptomatte") {
        line += ": Cryptomatte " + m.pass + ", the id covering most of each pixel, as integer labels";
      } else {
        line += ": " + m.preset + "'s " + m.pass;
        if (!m.shared_with.empty()) {
          line += " (also ";
          for (size_t i = 0; i < m.shared_with.size(); ++i) line += (i ? ", " : "") + m.shared_with[i] + "'s";
          line += ")";
        }
      }
      if (semantic == kNormal && m.preset != "override") {
        line += m.normal_space.empty() ? "; space not known from the name" : "; " + m.normal_space + " space";
      }
      if (semantic == kDepth && m.preset != "override") {
        line += m.depth.empty() ? "; convention not known from the name (planar assumed)" : "; " + m.depth + " depth";
      }
      if (!m.others.empty()) line += "; the file also has " + join(m.others, ", ");
    }
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> mapping_warnings(const std::string& file, const PassMapping& mapping,
                                          const std::vector<std::string>& planes) {
  std::vector<std::string> out;
  for (const std::string& s : planes) {
    auto it = mapping.matched.find(s);
    if (it == mapping.matched.end() || it->second.others.empty()) continue;
    const PlaneMatch& m = it->second;
    const std::string other = m.others.front().substr(m.others.front().find(": ") + 2);
    out.push_back("warning: " + file + ": " + s + " could be " + join(mapping.channels.at(s), ",") + " (" +
                  m.preset + "'s " + m.pass + ") or " + join(m.others, "; ") + "; read the first (--ch " + s +
                  "=" + other + " reads the other)");
  }
  return out;
}

}  // namespace inkwell::gbuffer
