// Cryptomatte layers from header attributes, their manifests, and rank-0 ids as integer labels
// (cryptomatte.h has the specification's layout).
#include <inkwell/gbuffer/cryptomatte.h>
#include <inkwell/gbuffer/json_text.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unordered_map>

namespace inkwell::gbuffer {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string hex8(std::uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}

// The channels of set `nn` ("ViewLayer.CryptoObject00.r/g/b/a"), in one of the spellings writers
// use (r/g/b/a, R/G/B/A, red/green/blue/alpha): two (id, coverage) pairs, or one when the set has
// only its first two; empty when the set is not there.
std::vector<std::string> set_channels(const std::string& name, int nn, const std::map<std::string, std::string>& types) {
  const std::string set = name + static_cast<char>('0' + nn / 10) + static_cast<char>('0' + nn % 10);
  static const char* const kSpellings[][4] = {
      {".r", ".g", ".b", ".a"}, {".R", ".G", ".B", ".A"}, {".red", ".green", ".blue", ".alpha"}};
  for (const auto& sp : kSpellings) {
    if (!types.count(set + sp[0]) || !types.count(set + sp[1])) continue;
    std::vector<std::string> out{set + sp[0], set + sp[1]};
    if (types.count(set + sp[2]) && types.count(set + sp[3])) {
      out.push_back(set + sp[2]);
      out.push_back(set + sp[3]);
    }
    return out;
  }
  return {};
}

// The layer's manifest from the header (`manifest`), else from the sidecar file `manif_file` names
// (relative to the EXR's folder); a broken or missing one is a problem of the layer, not an error.
void read_manifest(const std::map<std::string, std::string>& fields, const std::string& what,
                   const std::string& exr_path, CryptomatteLayer& l) {
  if (auto it = fields.find("manifest"); it != fields.end()) {
    auto m = parse_cryptomatte_manifest(it->second, what + "/manifest");
    if (!m) return l.problems.push_back(m.status().message());
    l.manifest = std::move(*m);
    l.manifest_source = "header";
    return;
  }
  auto it = fields.find("manif_file");
  if (it == fields.end()) return;
  const std::filesystem::path sidecar = std::filesystem::path(exr_path).parent_path() / it->second;
  auto text = read_json_file_text(sidecar.string());
  if (!text) return l.problems.push_back(what + "/manif_file: " + text.status().message());
  auto m = parse_cryptomatte_manifest(*text, sidecar.string());
  if (!m) return l.problems.push_back(what + "/manif_file: " + m.status().message());
  l.manifest = std::move(*m);
  l.manifest_source = sidecar.string();
}

bool is_nothing(float id) {
  std::uint32_t b;
  std::memcpy(&b, &id, sizeof b);
  return (b & 0x7fffffffu) == 0 || ((b >> 23) & 0xffu) == 0xffu;
}

}  // namespace

std::string cryptomatte_kind(const std::string& name) {
  std::string last = lower(name.substr(name.rfind('.') == std::string::npos ? 0 : name.rfind('.') + 1));
  last.erase(std::remove_if(last.begin(), last.end(), [](unsigned char c) { return !std::isalnum(c); }), last.end());
  if (last.rfind("crypto", 0) == 0) last = last.substr(6);
  for (const char* kind : {"object", "material", "asset"}) {
    if (last.rfind(kind, 0) == 0) return kind;
  }
  return "";
}

std::string cryptomatte_view_layer(const std::string& name) {
  const size_t dot = name.rfind('.');
  return dot == std::string::npos ? "" : name.substr(0, dot);
}

float cryptomatte_id_float(std::uint32_t hash) {
  float f;
  std::memcpy(&f, &hash, sizeof f);
  return f;
}

Expected<std::vector<std::pair<std::string, std::uint32_t>>> parse_cryptomatte_manifest(const std::string& text,
                                                                                        const std::string& what) {
  INKWELL_TRY(check_json_text(text, what, ErrorKind::Input));
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);  // keeps the file's order
  if (!j.is_object()) return Status::input_error(what + ": a manifest is a JSON object {\"name\": \"8 hex digits\"}");
  std::vector<std::pair<std::string, std::uint32_t>> out;
  out.reserve(j.size());
  for (const auto& [name, value] : j.items()) {
    const std::string hex = value.is_string() ? value.get<std::string>() : "";
    const bool ok = hex.size() == 8 && std::all_of(hex.begin(), hex.end(), [](unsigned char c) { return std::isxdigit(c); });
    if (!ok) {
      return Status::input_error(what + ": entry \"" + name + "\": expected 8 hex digits, got " + value.dump());
    }
    out.emplace_back(name, static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16)));
  }
  return out;
}

std::vector<CryptomatteLayer> find_cryptomattes(const std::map<std::string, std::string>& attributes,
                                                const std::map<std::string, std::string>& channel_types,
                                                const std::string& exr_path) {
  // cryptomatte/<key>/<field> -> per key, its fields.
  std::map<std::string, std::map<std::string, std::string>> keys;
  for (const auto& [attr, value] : attributes) {
    if (attr.rfind("cryptomatte/", 0) != 0) continue;
    const size_t slash = attr.find('/', 12);
    if (slash == std::string::npos) continue;
    keys[attr.substr(12, slash - 12)][attr.substr(slash + 1)] = value;
  }
  std::vector<CryptomatteLayer> out;
  for (const auto& entry : keys) {
    const std::string& key = entry.first;
    const std::map<std::string, std::string>& fields = entry.second;  // named: a lambda captures it (C++17)
    auto field = [&](const char* f) {
      auto it = fields.find(f);
      return it == fields.end() ? std::string() : it->second;
    };
    CryptomatteLayer l;
    l.key = key;
    l.name = field("name");
    if (l.name.empty()) continue;  // not a layer: nothing names its channels
    l.hash = field("hash");
    l.conversion = field("conversion");
    const std::string what = "cryptomatte/" + key;
    if (l.hash != "MurmurHash3_32" || l.conversion != "uint32_to_float32") {
      l.problems.push_back(what + ": hash \"" + l.hash + "\", conversion \"" + l.conversion +
                           "\" (the specification has MurmurHash3_32 and uint32_to_float32 only): the manifest's "
                           "names may not match the ids");
    }
    read_manifest(fields, what, exr_path, l);
    for (int nn = 0; nn < 100; ++nn) {  // two digits, as the specification numbers them
      const std::vector<std::string> set = set_channels(l.name, nn, channel_types);
      l.channels.insert(l.channels.end(), set.begin(), set.end());
      if (set.size() < 4) break;
    }
    if (l.channels.empty()) {
      l.problems.push_back(what + ": no channels " + l.name + "00.r, " + l.name +
                           "00.g (or .R/.G, .red/.green): the header names a layer the file does not carry");
    } else if ((l.id_type = channel_types.at(l.channels.front())) != "float") {
      l.problems.push_back(l.channels.front() + " is " + l.id_type +
                           ": Cryptomatte ids are 32-bit float hashes, so ids are approximate (two objects may "
                           "share one) and the manifest's names cannot be matched");
    }
    out.push_back(std::move(l));
  }
  return out;
}

PlaneF cryptomatte_top_ids(const PlaneF& ranks) {
  const int n = ranks.channels / 2;
  PlaneF out(ranks.width, ranks.height, 1, 0.0f);
  for (size_t i = 0; i < out.pixel_count(); ++i) {
    const float* px = &ranks.data[i * ranks.channels];
    float best = 0.0f, best_cover = 0.0f;
    for (int r = 0; r < n; ++r) {
      const float id = px[2 * r];
      if (is_nothing(id) || !(px[2 * r + 1] > 0.0f)) continue;
      bool seen = false;  // an id listed at a lower rank was summed there
      for (int q = 0; q < r; ++q) seen = seen || px[2 * q] == id;
      if (seen) continue;
      float cover = 0.0f;
      for (int q = r; q < n; ++q) {
        if (px[2 * q] == id && px[2 * q + 1] > 0.0f) cover += px[2 * q + 1];
      }
      if (cover > best_cover) {
        best = id;
        best_cover = cover;
      }
    }
    out.data[i] = best;
  }
  return out;
}

std::vector<std::string> cryptomatte_ids_to_labels(PlaneF& ids, const CryptomatteLayer& layer) {
  // Labels first for every manifest name, present in this frame or not, so that a sequence keeps
  // one label per name while objects come and go.
  std::vector<std::pair<std::string, std::uint32_t>> named = layer.manifest;
  std::sort(named.begin(), named.end());
  std::unordered_map<std::uint32_t, float> label;
  std::vector<std::string> names{""};
  for (const auto& [name, hash] : named) {
    if (label.emplace(hash, static_cast<float>(names.size())).second) names.push_back(name);
  }
  // Then the ids the manifest lacks, in hash order; 0 (nothing) and non-finite bits stay 0.
  auto bits_of = [](float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  std::vector<std::uint32_t> unnamed;
  float last = 0.0f;  // ids come in runs: look each run up once
  for (const float v : ids.data) {
    if (v == last || is_nothing(v)) continue;
    last = v;
    if (!label.count(bits_of(v))) unnamed.push_back(bits_of(v));
  }
  std::sort(unnamed.begin(), unnamed.end());
  unnamed.erase(std::unique(unnamed.begin(), unnamed.end()), unnamed.end());
  for (const std::uint32_t b : unnamed) {
    label.emplace(b, static_cast<float>(names.size()));
    names.push_back("hash " + hex8(b));
  }
  float last_label = 0.0f;
  last = 0.0f;
  for (float& v : ids.data) {
    if (is_nothing(v)) {
      v = 0.0f;
      continue;
    }
    if (v != last) {
      last = v;
      last_label = label.at(bits_of(v));
    }
    v = last_label;
  }
  return names;
}

std::string describe_labels(const CryptomatteLayer& layer, const std::vector<std::string>& labels, size_t max_names) {
  std::string out = "labels from Cryptomatte " + layer.name + " (the id covering most of each pixel, over " +
                    std::to_string(layer.ranks()) + " ranks):";
  for (size_t i = 1; i < labels.size() && i <= max_names; ++i) out += (i > 1 ? ", " : " ") + std::to_string(i) + " " + labels[i];
  if (labels.size() > max_names + 1) out += ", ... (" + std::to_string(labels.size() - 1 - max_names) + " more)";
  if (labels.size() == 1) out += " none (no id in the image)";
  out += layer.manifest_source.empty() ? "; no manifest, so no names"
         : layer.manifest_source == "header" ? "; names from the header's manifest"
                                             : "; names from " + layer.manifest_source;
  return out;
}

}  // namespace inkwell::gbuffer
