// render_toon: a mesh scene drawn by the toon forward pass (gl::render_toon) as a graph
// source. It gives the shaded image and the pass's own G-buffer (normal, depth, ids, valid,
// and the shaded colour as the color plane), so inks, relighting and blending work on it as
// on an EXR. Needs OpenGL: without it, an Input error naming the node (the rest still works).
#include "ink_backend.h"
#include "node_helpers.h"
#include "scene_source.h"

#include <inkwell/compositor/render.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/scene/scene.h>
#include <inkwell/toon/toon_pass_params.h>

#ifdef INKWELL_HAVE_GL
#include "gpu_values.h"

#include <inkwell/gl/pass_textures.h>
#include <inkwell/gl/toon_pass.h>
#endif

#include <memory>

namespace inkwell::compositor {
namespace {

using namespace detail;

// The ToonPassParams fields the node exposes, the cel ones flattened.
const gbuffer::FieldTable<toon::ToonPassParams>& toon_node_fields() {
  using namespace gbuffer;
  using P = toon::ToonPassParams;
  const auto& pass = toon::toon_pass_fields();
  const auto& cel = toon::cel_fields();
  static const FieldTable<P> table = {
      pick_field(pass, "shading"),
      nested_field(&P::cel, pick_field(cel, "tones")),
      nested_field(&P::cel, pick_field(cel, "dark_below")),
      nested_field(&P::cel, pick_field(cel, "highlight_at")),
      renamed(nested_field(&P::gooch, pick_field(toon::gooch_fields(), "highlight")), "gooch_highlight",
              "gooch: add the white Phong highlight (at GoochParams' default shininess)"),
      pick_field(pass, "surface_angle"),
      pick_field(pass, "per_vertex_light"),
  };
  return table;
}

toon::ToonPassParams toon_params(const ParamSet& p) { return fill_params(p, toon_node_fields()); }

Status run_render_toon(NodeContext& ctx) {
#ifdef INKWELL_HAVE_GL
  const ParamSet& p = *ctx.params;
  auto context = thread_gl_context("render_toon");
  if (!context) return context.status();
  const std::string& file = p.text("file");
  scene::Scene loaded;
  gbuffer::Camera camera;
  INKWELL_TRY(load_scene_source(ctx, loaded, camera));
  const std::string what = "render_toon: " + file + " (" + std::to_string(camera.width) + "x" +
                           std::to_string(camera.height) + ", camera " + camera.source + ", " +
                           (*context)->renderer() + ")";
  if (ctx.gpu_values && !ctx.uses("gbuffer")) {  // a GL chain: the image stays on the GPU
    auto targets = std::make_shared<gl::ToonTextures>();
    INKWELL_TRY(gl::render_toon_textures(**context, loaded, camera, toon_params(p), *targets).with_context(file));
    ctx.notes.push_back(what);
    for (const auto& n : targets->gbuffer.meta.notes) ctx.notes.push_back(n);
    ctx.outputs["image"] = Value::of_gpu(
        ValueType::Image, std::make_shared<GpuImage>(std::shared_ptr<const gl::ToonTextures>(std::move(targets))));
    ctx.outputs["gbuffer"] = Value::of_gbuffer(std::make_shared<gbuffer::GBuffer>());
    return {};
  }
  gl::ToonResult res;
  INKWELL_TRY(gl::render_toon(**context, loaded, camera, toon_params(p), res).with_context(file));
  auto gb = std::make_shared<gbuffer::GBuffer>(std::move(res.gbuffer));
  gb->planes[gbuffer::kColor] = res.color;
  if (p.flag("view_normals")) INKWELL_TRY(gbuffer::normals_to_view(*gb, camera).with_context(file));
  ctx.notes.push_back(what);
  for (const auto& n : gb->notes) ctx.notes.push_back(n);
  ctx.outputs["image"] = Value::of_image(std::move(res.color));
  ctx.outputs["gbuffer"] = Value::of_gbuffer(std::move(gb));
  return {};
#else
  (void)ctx;
  return Status::input_error("render_toon: this inkwell was built without OpenGL (INKWELL_WITH_GL=OFF or no OSMesa)");
#endif
}

}  // namespace

void add_render_nodes(std::map<std::string, NodeType>& types) {
  NodeType t;
  t.name = "render_toon";
  t.doc = "Draws a mesh scene (scene JSON, Blender export or mesh file) with cel or Gooch shading on the GPU; "
          "gives the image and the pass's own G-buffer.";
  t.outputs = {{"image", ValueType::Image, "shaded colour, premultiplied, alpha 0 on background"},
               {"gbuffer", ValueType::GBuffer, "normal (view space by default), depth, ids, valid; color = the image"}};
  t.params = scene_source_params();
  t.scene_source = true;
  append_params(t.params, param_specs(toon_node_fields()));
  t.params.push_back(
      bool_param("view_normals", true, "rotate the G-buffer's normals into view space (borders need it)"));
  t.validate = [](const ParamSet& p) {
    INKWELL_TRY(check_scene_size(p));
    return toon::validate(toon_params(p));
  };
  t.run = run_render_toon;
  types[t.name] = t;
}

}  // namespace inkwell::compositor
