// View layers: a Blender multilayer EXR holds one set of passes per view layer
// ("Background.Normal.X", "ViewLayer.Normal.X"). Without ReadParams::layer (--layer) the
// blender preset reads the layer that carries the most planes, the first in the file's channel
// order on a tie: with two complete layers that is a guess, and reading the wrong one loses
// every line of the other. The guess is said (a warning naming the layers and the --layer that
// reads another), and so is a --ch that mixes planes of different layers.
#include "exr_common.h"

#include <algorithm>

namespace inkwell::gbuffer::detail {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

}  // namespace

std::vector<std::string> layer_warnings(const std::string& path, const PassMapping& mapping,
                                        const std::vector<std::string>& wanted, const std::set<std::string>& have,
                                        const ReadParams& p) {
  const std::map<std::string, std::string>& overrides = p.overrides;
  std::vector<std::string> planes;  // the wanted planes that come from a layer, and their layers
  std::vector<std::string> layers;
  for (const std::string& s : wanted) {
    auto it = mapping.channels.find(s);
    if (it == mapping.channels.end() || it->second.empty()) continue;
    const std::string layer = layer_of(it->second.front());
    if (layer.empty()) continue;
    planes.push_back(s);
    layers.push_back(layer);
  }
  if (planes.empty()) return {};
  std::vector<std::string> out;
  std::vector<std::string> distinct = layers;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() > 1) {
    std::string which;
    for (size_t i = 0; i < planes.size(); ++i) which += (i ? ", " : "") + planes[i] + " from " + layers[i];
    out.push_back("warning: " + path + ": the planes read come from different layers (" + which + ")" +
                  (overrides.empty() ? "" : ": --ch asked for it"));
    return out;
  }
  auto first = mapping.matched.find(planes.front());
  const bool from_blender = first != mapping.matched.end() && first->second.preset == "blender";
  if (!p.layer.empty() || !overrides.empty() || !from_blender) return out;

  // Every other layer that carries the same planes under its own name.
  const std::string chosen = distinct.front();
  std::vector<std::string> others;
  for (const std::string& name : have) {
    const std::string q = layer_of(name);
    if (q.empty() || q == chosen || std::find(others.begin(), others.end(), q) != others.end()) continue;
    bool complete = true;
    for (const std::string& s : planes) {
      for (const std::string& c : mapping.channels.at(s)) complete = complete && have.count(q + c.substr(chosen.size()));
    }
    if (complete) others.push_back(q);
  }
  if (others.empty()) return out;
  out.push_back("warning: " + path + ": layers " + chosen + ", " + join(others) + " each carry " + join(planes) +
                "; read from " + chosen + " (the one with the most planes, the first in the file on a tie); --layer " + others.front() + " reads the other");
  return out;
}

}  // namespace inkwell::gbuffer::detail
