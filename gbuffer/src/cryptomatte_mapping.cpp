// Which Cryptomatte layer feeds object_id and material_id (cryptomatte.h): one the user named
// with --ch, else the one of the view layer read, never one of another view layer unasked.
#include <inkwell/gbuffer/cryptomatte.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <algorithm>

namespace inkwell::gbuffer {

namespace {

// "CryptoObject" of "ViewLayer.CryptoObject".
std::string short_name(const std::string& name) {
  const std::string layer = cryptomatte_view_layer(name);
  return layer.empty() ? name : name.substr(layer.size() + 1);
}

// The layer `spec` names: its full name, else its name without the view layer, inside
// `view_layer` first.
const CryptomatteLayer* resolve(const std::vector<CryptomatteLayer>& layers, const std::string& spec,
                                const std::string& view_layer) {
  if (const CryptomatteLayer* l = find_cryptomatte(layers, spec)) return l;
  const CryptomatteLayer* any = nullptr;
  for (const CryptomatteLayer& l : layers) {
    if (short_name(l.name) != spec) continue;
    if (cryptomatte_view_layer(l.name) == view_layer) return &l;
    if (!any) any = &l;
  }
  return any;
}

}  // namespace

const CryptomatteLayer* find_cryptomatte(const std::vector<CryptomatteLayer>& layers, const std::string& name) {
  for (const CryptomatteLayer& l : layers) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

std::string layer_counting_cryptomatte(const std::vector<std::string>& file_channels, const std::string& preset,
                                       const std::vector<CryptomatteLayer>& layers) {
  if (layers.empty()) return "";
  auto planes_in = [&](const std::string& layer) -> int {
    Expected<PassMapping> m = map_passes(file_channels, preset, {}, layer);
    if (!m) return -1;
    map_cryptomattes(*m, layers, {}, "", semantic_names());
    return static_cast<int>(m->channels.size());
  };
  Expected<PassMapping> chosen = map_passes(file_channels, preset, {}, "");
  if (!chosen || chosen->layer.empty()) return "";
  const int have = planes_in(chosen->layer);
  for (const std::string& layer : layer_names(file_channels)) {
    if (planes_in(layer) > have) return layer;
  }
  return "";
}

std::map<std::string, std::string> take_cryptomatte_overrides(std::map<std::string, std::string>& overrides,
                                                              const std::vector<CryptomatteLayer>& layers) {
  std::map<std::string, std::string> chosen;
  for (const char* s : {kObjectId, kMaterialId}) {
    auto it = overrides.find(s);
    if (it == overrides.end() || !resolve(layers, it->second, "")) continue;
    chosen[s] = it->second;
    overrides.erase(it);
  }
  return chosen;
}

std::vector<std::string> map_cryptomattes(PassMapping& mapping, const std::vector<CryptomatteLayer>& layers,
                                          const std::map<std::string, std::string>& chosen, const std::string& path,
                                          const std::vector<std::string>& planes) {
  std::vector<std::string> notes;
  const std::pair<const char*, const char*> id_planes[] = {{kObjectId, "object"}, {kMaterialId, "material"}};
  for (const auto& [semantic, kind] : id_planes) {
    if (std::find(planes.begin(), planes.end(), semantic) == planes.end()) continue;
    const CryptomatteLayer* pick = nullptr;
    auto given = chosen.find(semantic);
    if (given != chosen.end()) {
      pick = resolve(layers, given->second, mapping.layer);
    } else {
      std::vector<const CryptomatteLayer*> of_kind, in_layer;
      for (const CryptomatteLayer& l : layers) {
        if (cryptomatte_kind(l.name) != kind) continue;
        of_kind.push_back(&l);
        if (cryptomatte_view_layer(l.name) == mapping.layer) in_layer.push_back(&l);
      }
      if (of_kind.empty()) continue;
      if (mapping.channels.count(semantic)) {
        const std::string& name = (in_layer.empty() ? of_kind : in_layer).front()->name;
        notes.push_back(std::string(semantic) + ": read from " + mapping.channels[semantic].front() +
                        "; the file also has Cryptomatte " + name + " (--ch " + semantic + "=" + name + " reads it)");
        continue;
      }
      // A Cryptomatte of another view layer than the planes read is not taken unasked.
      const std::vector<const CryptomatteLayer*>& cands = mapping.layer.empty() ? of_kind : in_layer;
      if (cands.empty()) continue;
      pick = cands.front();
      if (cands.size() > 1) {
        std::string others;
        for (size_t i = 1; i < cands.size(); ++i) others += (i > 1 ? ", " : "") + cands[i]->name;
        notes.push_back("warning: " + path + ": " + semantic + ": several " + kind + " Cryptomattes (" + pick->name +
                        ", " + others + "); read " + pick->name + " (--ch " + semantic + "=" + cands[1]->name +
                        " reads another)");
      }
    }
    if (!pick) continue;
    for (const std::string& problem : pick->problems) notes.push_back("warning: " + path + ": " + problem);
    if (pick->channels.empty()) continue;
    mapping.channels[semantic] = pick->channels;
    PlaneMatch m;
    m.preset = "cryptomatte";
    m.pass = pick->name;
    mapping.matched[semantic] = m;
  }
  return notes;
}

}  // namespace inkwell::gbuffer
