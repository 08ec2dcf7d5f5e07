#include "output_path.h"

#include <inkwell/compositor/composite.h>
#include <inkwell/gbuffer/exr_io.h>

#include <filesystem>

namespace inkwell::compositor {
namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

/// The output must be writable and must not be one of the inputs (the graph's files, the graph
/// and camera files); checked before any pixel work.
Status check_output_path(const CompositeRequest& r, const Graph& g) {
  if (r.output.empty()) return Status::usage_error("no output file given (-o OUT.png|OUT.exr)");
  // The flags first: a message names what the user typed before the node it reached.
  std::vector<detail::NamedInput> inputs = {{"G-buffer", r.input}, {"--graph", r.graph_file}, {"--camera", r.camera}};
  for (detail::NamedInput& in : detail::graph_inputs(g)) inputs.push_back(std::move(in));
  return detail::check_output("-o", r.output, inputs);
}

}  // namespace

Expected<Graph> request_graph(const CompositeRequest& r) {
  Graph g;
  if (r.graph_file.empty()) {
    g = default_graph();
  } else {
    auto loaded = load_graph_file(r.graph_file);
    if (!loaded) return loaded.status();
    g = std::move(*loaded);
  }
  // Sources that take the input file: one read_exr (a G-buffer EXR), or every scene source
  // (NodeType::scene_source: they draw the same scene, e.g. toon colour + its lines).
  std::vector<NodeDecl*> readers, scenes;
  for (auto& n : g.nodes) {
    const NodeType* type = find_node_type(n.type);
    if (n.type == "read_exr") readers.push_back(&n);
    if (type && type->scene_source) scenes.push_back(&n);
  }
  if (!r.input.empty()) {
    if (readers.size() == 1 && scenes.empty()) {
      readers[0]->params["file"] = r.input;
    } else if (readers.empty() && !scenes.empty()) {
      for (NodeDecl* n : scenes) {
        n->params["file"] = r.input;
        if (!r.camera.empty()) n->params["camera"] = r.camera;
      }
    } else {
      return Status::usage_error(g.source + ": has " + std::to_string(readers.size()) + " read_exr and " +
                                 std::to_string(scenes.size()) +
                                 " scene nodes (render_*); the input file needs exactly one read_exr "
                                 "or only scene nodes (set files with --set NODE.file=...)");
    }
  }
  // --ch items are checked as `info` checks them: an empty or malformed one is refused, never
  // dropped when the list is joined into the node's parameter.
  if (!r.channels.empty()) {
    auto overrides = gbuffer::parse_channel_overrides(r.channels);
    if (!overrides) return overrides.status();
  }
  for (NodeDecl* n : readers) {
    if (!r.camera.empty()) n->params["camera"] = r.camera;
    if (!r.preset.empty()) n->params["preset"] = r.preset;
    if (!r.layer.empty()) n->params["layer"] = r.layer;
    if (!r.channels.empty()) n->params["channels"] = join(r.channels, ";");
  }
  if (!r.backend.empty())
    for (auto& n : g.nodes)
      if (n.type == "ink_lines") n.params["backend"] = r.backend;  // checked against the node's choices by compile()
  for (const auto& s : r.sets) INKWELL_TRY(apply_set(g, s));
  return g;
}

namespace {

/// "all" = every graph output; "a,b,c" = those; else the one name.
std::vector<std::string> requested_outputs(const CompositeRequest& r, const Graph& g) {
  std::vector<std::string> names;
  if (r.output_name == "all") {
    for (const auto& [name, src] : g.outputs) names.push_back(name);
    return names;
  }
  std::string item;
  for (char c : r.output_name + ",") {
    if (c != ',') {
      item += c;
    } else if (!item.empty()) {
      names.push_back(item);
      item.clear();
    }
  }
  return names;
}

}  // namespace

Status composite_file(const CompositeRequest& r, Trace* trace) {
  auto g = request_graph(r);
  if (!g) return g.status();
  const std::vector<std::string> outputs = requested_outputs(r, *g);
  if (outputs.empty()) return Status::usage_error("--output: no output named");
  auto plan = compile(*g, outputs);
  if (!plan) return plan.status();
  INKWELL_TRY(check_output_path(r, *g));
  gbuffer::WriteParams wp;
  const std::string ext = fs::path(r.output).extension().string();
  const bool exr = ext == ".exr" || ext == ".EXR";
  // The output transform is checked before any pixel is read (the config, every name in it).
  if (exr && r.color.active()) {
    return Status::usage_error(r.output + ": an EXR output stays scene-linear; --display, --view and --colorspace "
                               "apply to PNG and TIFF outputs");
  }
  INKWELL_TRY(gbuffer::check_color_output(r.color));
  wp.color = r.color;
  wp.png_compression = r.png_compression;
  if (r.png_compression < 0 || r.png_compression > 9) {
    return Status::usage_error("--png-compression " + std::to_string(r.png_compression) + ": expects 0..9 (zlib's levels)");
  }
  if (outputs.size() > 1 && !exr) {
    return Status::usage_error("--output " + r.output_name + ": several outputs need an .exr file (one layer each), not " +
                               r.output);
  }
  switch (r.bit_depth) {
    case 0: break;
    case 8: wp.type = gbuffer::SampleType::U8; break;
    case 16: wp.type = exr ? gbuffer::SampleType::Half : gbuffer::SampleType::U16; break;
    case 32: wp.type = gbuffer::SampleType::Float; break;
    default: return Status::usage_error("--bits " + std::to_string(r.bit_depth) + ": expects 8, 16 or 32");
  }
  auto results = run(*plan, {}, trace);
  if (!results) return results.status();
  std::vector<std::pair<std::string, const PlaneF*>> layers;
  for (const auto& name : outputs) {
    const Value& v = results->outputs.at(name);
    if (!v.plane) {
      return Status::usage_error(g->source + ": output \"" + name + "\" is a " + to_string(v.type) +
                                 ", which cannot be written as an image");
    }
    layers.emplace_back(name, v.plane.get());
  }
  if (outputs.size() == 1) return gbuffer::write_image(r.output, *layers[0].second, wp);
  return gbuffer::write_exr_layers(r.output, layers, wp);
}

}  // namespace inkwell::compositor
