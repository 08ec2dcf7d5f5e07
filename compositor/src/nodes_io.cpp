// G-buffer sources: read_exr (a file), gbuffer_input (the caller's memory), and
// pass (one semantic plane of a G-buffer as an image).
#include "node_helpers.h"

#include <inkwell/compositor/evaluate.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>

#include <optional>
#include <sstream>

namespace inkwell::compositor {
namespace {

using namespace detail;

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

Expected<std::map<std::string, std::string>> parse_channels_param(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';'))
    if (!item.empty()) items.push_back(item);
  return gbuffer::parse_channel_overrides(items);
}

// The ReadParams fields the node exposes (the depth cutoff under its graph name).
const gbuffer::FieldTable<gbuffer::ReadParams>& read_node_fields() {
  using namespace gbuffer;
  using P = ReadParams;
  static const FieldTable<P> table = {
      renamed(nested_field(&P::background, pick_field(background_fields(), "depth_cutoff")), "background_depth"),
      nested_field(&P::limits, pick_field(read_limits_fields(), "max_pixels")),
  };
  static const FieldTable<P> with_depth = [] {
    FieldTable<P> t = table;
    for (const auto& f : gbuffer::nested_fields(&P::depth, gbuffer::depth_fields())) t.push_back(f);
    return t;
  }();
  return with_depth;
}

Status run_read_exr(NodeContext& ctx) {
  const ParamSet& p = *ctx.params;
  gbuffer::ReadParams rp = fill_params(p, read_node_fields());
  rp.preset = p.text("preset");
  rp.layer = p.text("layer");
  auto overrides = parse_channels_param(p.text("channels"));
  if (!overrides) return overrides.status();
  rp.overrides = *overrides;
  rp.semantics = ctx.semantics;
  rp.optional_semantics = ctx.optional_semantics;
  // The camera first: a ray-distance depth is converted with its intrinsics while reading, a
  // world-space position with its view.
  std::optional<gbuffer::Camera> camera;
  if (!p.text("camera").empty()) {
    auto cam = gbuffer::load_camera_json(p.text("camera"), gbuffer::CameraUse::Normals);
    if (!cam) return cam.status();
    camera = *cam;
    rp.camera = *cam;
  }
  auto gb = gbuffer::read_gbuffer(p.text("file"), rp);
  if (!gb) return gb.status();
  std::vector<std::string> planes;
  for (const auto& [name, plane] : gb->planes) planes.push_back(name);
  ctx.notes.push_back("read " + p.text("file") + " (" + std::to_string(gb->width) + "x" +
                      std::to_string(gb->height) + "), planes: " + join(planes));
  for (const auto& n : gb->notes) ctx.notes.push_back(n);
  const bool wants_normal = gb->has(gbuffer::kNormal);
  if (camera && wants_normal && gb->normal_space == gbuffer::NormalSpace::View) {
    // Already in view space (V-Ray's, RenderMan's): only the intrinsics are taken.
    INKWELL_TRY(gbuffer::check_camera_fits(*gb, *camera));
    const gbuffer::Intrinsics k{camera->fx, camera->fy, camera->cx, camera->cy};
    if (k.known()) gb->intrinsics = k;
    ctx.notes.push_back("normals are in view space already; " + p.text("camera") + " gives the intrinsics");
  } else if (camera && wants_normal) {
    if (gb->normal_space == gbuffer::NormalSpace::Unknown) {
      ctx.notes.push_back("warning: " + p.text("file") +
                          ": the normal pass's name does not say its space; read as world space and rotated with " +
                          p.text("camera") + " (--preset RENDERER says which renderer wrote it, and so its space)");
    }
    INKWELL_TRY(gbuffer::normals_to_view(*gb, *camera));
    ctx.notes.push_back("normals rotated to view space with " + p.text("camera"));
  } else if (wants_normal && gb->normal_space != gbuffer::NormalSpace::View) {
    ctx.notes.push_back("no camera: normals kept in the file's space (Blender writes world space); "
                        "crease angles do not depend on it; border lines need view-space normals and stay off");
  }
  ctx.outputs["gbuffer"] = Value::of_gbuffer(std::make_shared<gbuffer::GBuffer>(std::move(*gb)));
  return {};
}

Status run_gbuffer_input(NodeContext& ctx) {
  const std::string& name = ctx.params->text("name");
  auto it = ctx.run_inputs->gbuffers.find(name);
  if (it == ctx.run_inputs->gbuffers.end() || !it->second) {
    return Status::usage_error("no G-buffer named \"" + name + "\" was handed to run()");
  }
  const gbuffer::GBuffer* gb = it->second;
  for (const auto& s : ctx.semantics)
    if (!gb->has(s)) return Status::input_error("the G-buffer \"" + name + "\" has no " + s + " plane");
  // Borrowed: the caller owns the memory and outlives run().
  Value v = Value::of_gbuffer(std::shared_ptr<const gbuffer::GBuffer>(gb, [](const gbuffer::GBuffer*) {}));
  v.owned = false;
  ctx.outputs["gbuffer"] = v;
  std::vector<std::string> used = ctx.semantics;
  for (const auto& s : ctx.optional_semantics)
    if (gb->has(s)) used.push_back(s);
  ctx.notes.push_back("caller's G-buffer \"" + name + "\", planes used: " + join(used));
  return {};
}

Status run_pass(NodeContext& ctx) {
  const gbuffer::GBuffer& gb = input_gbuffer(ctx, "gbuffer");
  const PlaneF* color = gb.find(gbuffer::kColor);
  if (!color) return Status::input_error("the G-buffer has no color plane");
  // The beauty is the G-buffer's own plane, shared rather than copied (32 MiB at 1080p): the
  // G-buffer stays alive while the image is referenced, and is counted once (owned = false).
  Value v;
  v.type = ValueType::Image;
  v.plane = std::shared_ptr<const PlaneF>(ctx.inputs.at("gbuffer")->gbuffer, color);
  v.owned = false;
  ctx.outputs["image"] = std::move(v);
  return {};
}

}  // namespace

void add_io_nodes(std::map<std::string, NodeType>& types) {
  NodeType read;
  read.name = "read_exr";
  read.doc = "Reads a G-buffer from an EXR file; decodes only the planes its consumers need.";
  read.outputs = {{"gbuffer", ValueType::GBuffer, "the G-buffer"}};
  read.params = {
      string_param("file", "", "EXR file to read (required)", {}, true),
      string_param("camera", "", "camera.json sidecar; brings world-space normals into view space"),
      string_param("preset", "", "pass-name preset; empty = auto-detect",
                   {"", "blender", "arnold", "renderman", "vray", "redshift", "karma", "nuke", "generic"}),
      string_param("channels", "", "overrides, oiiotool --ch style, ';'-separated: normal=Layer.N;depth=Z"),
      string_param("layer", "", "view layer to read (ViewLayer of ViewLayer.Normal.X); empty = the one with "
                                "the most planes, a tie warned about"),
  };
  append_params(read.params, param_specs(read_node_fields()));
  read.run = run_read_exr;
  types[read.name] = read;

  NodeType input;
  input.name = "gbuffer_input";
  input.doc = "A G-buffer handed over from the caller's memory (RunInputs::gbuffers[name]).";
  input.outputs = {{"gbuffer", ValueType::GBuffer, "the caller's G-buffer"}};
  input.params = {string_param("name", "gbuffer", "key in RunInputs::gbuffers")};
  input.run = run_gbuffer_input;
  types[input.name] = input;

  NodeType pass;
  pass.name = "pass";
  pass.doc = "One plane of a G-buffer as an image (the beauty: color).";
  pass.inputs = {{"gbuffer", ValueType::GBuffer, "source G-buffer"}};
  pass.outputs = {{"image", ValueType::Image, "RGBA, linear, premultiplied"}};
  pass.params = {string_param("name", "color", "which plane", {"color"})};
  pass.needs = [](const ParamSet& p, const std::string&) { return std::vector<PlaneNeed>{{p.text("name")}}; };
  pass.run = run_pass;
  types[pass.name] = pass;
}

}  // namespace inkwell::compositor
