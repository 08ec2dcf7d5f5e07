// ink_lines: wraps filters::detect_ink (or its GL twin, param backend), colours each edge type
// and stacks them.
#include "ink_backend.h"
#include "node_helpers.h"

#include <inkwell/compositor/blend.h>
#include <inkwell/filters/ink.h>

#ifdef INKWELL_HAVE_GL
#include "gpu_values.h"

#include <inkwell/gl/ink_gl.h>
#endif

#include <algorithm>
#include <iterator>

namespace inkwell::compositor {
namespace {

using namespace detail;
using filters::EdgeType;

constexpr EdgeType kTypes[] = {EdgeType::Silhouette, EdgeType::Border, EdgeType::Crease, EdgeType::Material,
                               EdgeType::Object};

std::string color_key(EdgeType t) { return std::string(filters::to_string(t)) + "_color"; }

// The struct's fields come from its descriptor.
filters::InkParams ink_params(const ParamSet& p) { return fill_params(p, filters::ink_fields()); }

/// The colour of edge type t: the preset's, or the <type>_color param for "custom".
std::vector<double> type_color(const ParamSet& p, EdgeType t) {
  const std::string& preset = p.text("preset");
  if (preset == "toon") return {0, 0, 0};
  if (preset == "gooch") return t == EdgeType::Crease ? std::vector<double>{1, 1, 1} : std::vector<double>{0, 0, 0};
  return p.color(color_key(t));
}

void type_colors(const ParamSet& p, float rgb[][3]) {
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) {
    const auto c = type_color(p, kTypes[t]);
    for (int i = 0; i < 3; ++i) rgb[t][i] = static_cast<float>(c[static_cast<size_t>(i)]);
  }
}

#ifdef INKWELL_HAVE_GL
// A GL chain: the G-buffer pass's targets in, the image texture out, nothing read back. Only
// the image has one texture to go to, and a packed format simulated on the CPU has no GPU twin:
// otherwise the G-buffer is downloaded and inked as planes.
bool ink_on_gpu(const NodeContext& ctx) {
  if (!ctx.gpu_values || ctx.params->text("backend") != "gl") return false;
  const auto in = ctx.inputs.find("gbuffer");
  if (in == ctx.inputs.end() || !gpu_gbuffer(*in->second)) return false;
  for (const std::string& port : ctx.used_outputs)
    if (port != "image") return false;
  return ink_params(*ctx.params).format == filters::GBufferFormat::Float32;
}

Status run_ink_on_gpu(NodeContext& ctx) {
  const gl::GBufferTextures& targets = gpu_gbuffer(*ctx.inputs.at("gbuffer"))->textures;
  gl::Context& context = targets.surface->context();
  gl::InkTextureStyle style;
  type_colors(*ctx.params, style.colors);
  auto image = gl::Texture::make(context, targets.meta.width, targets.meta.height, gl::kTextureRgba32F, "ink_lines");
  if (!image) return image.status();
  std::vector<std::string> notes;
  INKWELL_TRY(gl::detect_ink_textures(context, ink_texture_inputs(targets), ink_params(*ctx.params), (*image)->name(),
                                      style, &notes));
  ctx.notes.push_back("backend: gl (" + context.renderer() + ", " + context.version() +
                      "), on the G-buffer pass's textures");
  for (auto& n : notes) ctx.notes.push_back(std::move(n));
  ctx.outputs["image"] = Value::of_gpu(ValueType::Image, std::make_shared<GpuImage>(std::move(*image)));
  ctx.outputs["coverage"] = Value::of_mask(PlaneF());
  for (EdgeType t : kTypes) ctx.outputs[filters::to_string(t)] = Value::of_mask(PlaneF());
  return {};
}
#endif

Status run_ink(NodeContext& ctx) {
#ifdef INKWELL_HAVE_GL
  if (ink_on_gpu(ctx)) return run_ink_on_gpu(ctx);
#endif
  const gbuffer::GBuffer& gb = input_gbuffer(ctx, "gbuffer");
  // Only what a consumer reads is kept (NodeContext::used_outputs): the centre lines never are
  // outputs, the union only when "coverage" is read; the default graph reads the image alone.
  // The image is allocated first, so that it is not a fresh block after the masks are freed.
  filters::InkParams ip = ink_params(*ctx.params);
  ip.keep_lines = false;
  ip.keep_coverage = ctx.uses("coverage");
  PlaneF image;
  if (ctx.uses("image")) image = PlaneF(gb.width, gb.height, 4, 0.0f);
  float rgb[filters::kEdgeTypeCount][3];
  type_colors(*ctx.params, rgb);
  const bool types_read = std::any_of(std::begin(kTypes), std::end(kTypes),
                                      [&](EdgeType t) { return ctx.uses(filters::to_string(t)); });
  filters::InkMasks masks;
  const std::string& backend = ctx.params->text("backend");
  if (!types_read) {
    // No styled plane is an output: each band of rows is coloured into the image as soon as
    // it is styled, lowest priority first (so a silhouette is drawn on top), while in cache.
    const filters::StyledRowsSink paint = [&](const filters::StyledRows& r) {
      if (image.empty()) return Status{};
      return colorize_rect({r.coverage, r.stride, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0},
                           rgb[static_cast<int>(r.type)], image);
    };
    INKWELL_TRY(detect_ink_on(backend, gb, masks, ip, ctx.notes, paint));
  } else {
    // Each type is coloured into the image as soon as it is styled, lowest priority first, and
    // freed unless its port is read: one styled plane at a time beside the ones kept.
    const filters::StyledSink paint = [&](EdgeType t, PlaneF& styled) {
      if (!image.empty()) {
        ColorLayer l;
        l.coverage = &styled;
        for (int i = 0; i < 3; ++i) l.rgb[i] = rgb[static_cast<int>(t)][i];
        INKWELL_TRY(colorize_stack({l}, image));
      }
      if (!ctx.uses(filters::to_string(t))) styled = PlaneF();
      return Status{};
    };
    INKWELL_TRY(detect_ink_on(backend, gb, masks, ip, ctx.notes, paint));
  }
  for (const auto& n : masks.notes) ctx.notes.push_back(n);
  ctx.outputs["image"] = Value::of_image(std::move(image));
  ctx.outputs["coverage"] = Value::of_mask(std::move(masks.coverage));
  for (int t = 0; t < filters::kEdgeTypeCount; ++t) {
    PlaneF& m = masks.styled[t];
    const bool used = ctx.uses(filters::to_string(kTypes[t]));
    ctx.outputs[filters::to_string(kTypes[t])] =
        Value::of_mask(!used ? PlaneF() : m.empty() ? PlaneF(gb.width, gb.height, 1, 0.0f) : std::move(m));
  }
  return {};
}

}  // namespace

void add_ink_nodes(std::map<std::string, NodeType>& types) {
  NodeType ink;
  ink.name = "ink_lines";
  ink.doc = "Ink lines per edge type (silhouette, border, crease, material, object), styled and coloured.";
  ink.inputs = {{"gbuffer", ValueType::GBuffer, "depth, normal; ids when present"}};
  ink.outputs = {{"image", ValueType::Image, "coloured ink, premultiplied by coverage"},
                 {"coverage", ValueType::Mask, "all ink, 1 = ink"}};
  for (EdgeType t : kTypes) {
    ink.outputs.push_back({filters::to_string(t), ValueType::Mask, std::string(filters::to_string(t)) + " ink"});
  }
  // InkParams' fields (filters::ink_fields()), with the node's own beside them: where the lines
  // are computed and their colours.
  ink.params = param_specs(filters::ink_fields());
  insert_after(ink.params, "format",
               {string_param("backend", "cpu", "where the lines are computed: cpu (OpenCV), or gl (GLSL on an "
                                               "offscreen OpenGL context; same lines, see tests/gl_ink/README.md)",
                             {"cpu", "gl"}),
                string_param("preset", "custom", "colours: toon = all black; gooch = silhouettes black, creases "
                                                 "white; custom = the *_color params",
                             {"custom", "toon", "gooch"})});
  for (EdgeType t : kTypes) ink.params.push_back(color_param(color_key(t), {0, 0, 0}, "linear RGB >= 0"));
  ink.validate = [](const ParamSet& p) { return filters::validate(ink_params(p)); };
  ink.needs = [](const ParamSet& p, const std::string&) {
    const filters::InkParams ip = ink_params(p);
    // Required planes are what detect_ink cannot do without; the rest are optional, read when
    // the source has them, so a G-buffer without ids still inks.
    std::vector<PlaneNeed> needs;
    if (ip.silhouette || ip.border) needs.push_back({gbuffer::kDepth});
    if (ip.crease) needs.push_back({gbuffer::kNormal});
    for (const auto& s : filters::ink_semantics(ip)) {
      const bool required = std::any_of(needs.begin(), needs.end(), [&](const PlaneNeed& n) { return n.semantic == s; });
      if (!required) needs.push_back({s, true});
    }
    return needs;
  };
  ink.run = run_ink;
#ifdef INKWELL_HAVE_GL
  ink.takes_gpu_values = ink_on_gpu;
#endif
  types[ink.name] = ink;
}

}  // namespace inkwell::compositor
