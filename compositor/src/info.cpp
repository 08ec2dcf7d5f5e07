// info_text(): what a file holds and what the default graph can do with it.
#include <inkwell/compositor/composite.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/cryptomatte.h>
#include <inkwell/gbuffer/exr_io.h>

#include <algorithm>
#include <sstream>

namespace inkwell::compositor {

namespace {

// What each Cryptomatte holds, by name (the manifest is the only place the names are), and which
// plane reads it.
void describe_cryptomattes(const std::vector<gbuffer::CryptomatteLayer>& layers, const gbuffer::PassMapping& mapping,
                           std::ostream& os) {
  if (layers.empty()) return;
  os << "cryptomatte (" << layers.size() << "):\n";
  for (const gbuffer::CryptomatteLayer& c : layers) {
    const std::string kind = gbuffer::cryptomatte_kind(c.name);
    os << "  " << c.name << " (" << (kind.empty() ? "kind not known from the name" : kind) << "; " << c.ranks()
       << " ranks";
    for (const auto& [sem, m] : mapping.matched) {
      if (m.preset == "cryptomatte" && m.pass == c.name) os << "; read as " << sem;
    }
    os << "): ";
    if (c.manifest.empty()) {
      os << (c.manifest_source.empty() ? "no manifest" : "empty manifest");
    } else {
      os << c.manifest.size() << " names from " << (c.manifest_source == "header" ? "the header" : c.manifest_source)
         << ":";
      for (size_t i = 0; i < c.manifest.size() && i < 40; ++i) os << (i ? ", " : " ") << c.manifest[i].first;
      if (c.manifest.size() > 40) os << ", ... (" << c.manifest.size() - 40 << " more)";
    }
    os << "\n";
    for (const std::string& problem : c.problems) os << "    problem: " << problem << "\n";
  }
}

}  // namespace

Expected<std::string> info_text(const std::string& path, const std::string& preset,
                                const std::vector<std::string>& channels, const std::string& camera,
                                const std::string& layer) {
  auto info = gbuffer::probe_exr(path);
  if (!info) return info.status();
  auto overrides = gbuffer::parse_channel_overrides(channels);
  if (!overrides) return overrides.status();
  const std::vector<std::string> names = info->channel_names();
  const auto chosen_crypto = gbuffer::take_cryptomatte_overrides(*overrides, info->cryptomattes);
  const std::string read_layer =
      layer.empty() ? gbuffer::layer_counting_cryptomatte(names, preset, info->cryptomattes) : layer;
  auto mapping = gbuffer::map_passes(names, preset, *overrides, read_layer);
  if (!mapping) return mapping.status().with_context(path);
  const std::vector<std::string> crypto_notes =
      gbuffer::map_cryptomattes(*mapping, info->cryptomattes, chosen_crypto, path, gbuffer::semantic_names());
  const std::vector<std::string> layers = gbuffer::layer_names(names);

  std::ostringstream os;
  os << path << ": " << info->width << "x" << info->height << " (display window origin " << info->display_x << ","
     << info->display_y << "), " << info->parts << (info->parts == 1 ? " part" : " parts")
     << (info->tiled ? ", tiled" : ", scanline") << "\n";
  os << "channels (" << info->channels.size() << "):\n";
  for (const auto& c : info->channels) {
    os << "  " << c.name << "  " << c.type;
    if (info->parts > 1) os << "  part " << c.part;
    os << "\n";
  }
  if (!layers.empty()) {
    // Each layer with the planes the preset finds in it: which one to pass to --layer.
    os << "layers (" << layers.size() << "):\n";
    for (const std::string& l : layers) {
      auto in_layer = gbuffer::map_passes(names, preset, {}, l);
      os << "  " << l << ":";
      if (in_layer) {
        gbuffer::map_cryptomattes(*in_layer, info->cryptomattes, {}, path, gbuffer::semantic_names());
        for (const auto& [sem, chans] : in_layer->channels) os << " " << sem;
        if (in_layer->channels.empty()) os << " (no plane the preset knows)";
      }
      os << (l == mapping->layer ? "  <- read" : "") << "\n";
    }
    if (layers.size() > 1 && layer.empty()) {
      os << "layer: " << (mapping->layer.empty() ? std::string("none") : mapping->layer)
         << " (the one with the most planes, Cryptomatte ids counted, the first in the file on a tie; --layer NAME reads another)\n";
    }
  }
  os << "preset: " << (mapping->preset.empty() ? std::string("none matched") : mapping->preset)
     << (preset.empty() ? " (auto-detected: the one whose names explain the most planes)" : "") << "\n";
  os << "mapping (each plane on its own: the first preset, in the order blender, arnold, ..., generic, whose "
        "name for it is in the file):\n";
  for (const std::string& line : gbuffer::describe_mapping(*mapping)) os << "  " << line << "\n";
  for (const auto& sem : gbuffer::semantic_names()) {
    if (!mapping->channels.count(sem)) os << "  " << sem << " <- (missing)\n";
  }
  for (const std::string& w : gbuffer::mapping_warnings(path, *mapping, gbuffer::semantic_names())) os << w << "\n";
  for (const std::string& n : crypto_notes) os << n << "\n";
  describe_cryptomattes(info->cryptomattes, *mapping, os);
  if (mapping->channels.count(gbuffer::kDepth)) {
    // What the depth values are read as needs the values: decode the depth plane alone.
    gbuffer::ReadParams rp;
    rp.preset = preset;
    rp.layer = layer;
    rp.overrides = *overrides;
    rp.semantics = {gbuffer::kDepth};
    auto depth = gbuffer::read_gbuffer(path, rp);
    if (!depth) {
      os << "depth: cannot be read as it is: " << depth.status().message() << "\n";
    } else {
      bool said = false;
      for (const std::string& n : depth->notes) {
        if (n.find("depth") == std::string::npos || n.rfind("passes: ", 0) == 0) continue;
        os << n << "\n";
        said = true;
      }
      if (!said) os << "depth: planar camera depth, as the pass name documents\n";
    }
  }

  // What the default graph's nodes read, and whether this file can feed them.
  auto plan = compile([&] {
    Graph g = default_graph();
    g.find("read")->params["file"] = path;
    return g;
  }());
  if (!plan) return plan.status();
  os << "default graph needs:\n";
  for (const auto& step : plan->steps) {
    for (const auto& [port, src] : step.inputs) {
      if (step.type->input(port)->type != ValueType::GBuffer || !step.type->needs) continue;
      for (const PlaneNeed& need : step.type->needs(step.params, port)) {
        const bool optional = need.optional;
        const std::string& sem = need.semantic;
        const bool found = mapping->channels.count(sem) != 0;
        os << "  " << step.node << " (" << step.type->name << ") " << (optional ? "uses " : "needs ") << sem
           << ": " << (found ? "found" : optional ? "absent (those lines are skipped)" : "MISSING") << "\n";
      }
    }
  }
  if (camera.empty()) {
    os << "camera: none given; normals are used in the file's space (Blender's Normal pass is world space). "
          "Crease angles do not depend on it; border lines need view-space normals: pass --camera camera.json.\n";
  } else {
    auto cam = gbuffer::load_camera_json(camera, gbuffer::CameraUse::Normals);
    if (!cam) return cam.status();
    os << "camera: " << camera << " (normals rotated world -> view)";
    if (cam->width && (cam->width != info->width || cam->height != info->height)) {
      os << " WARNING: camera resolution " << cam->width << "x" << cam->height << " differs from the image";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace inkwell::compositor
