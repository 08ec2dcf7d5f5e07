// render_gbuffer: a mesh scene through the G-buffer pass (gl::render_gbuffer) as a graph source,
// in float32 or the lecture's packed RGBA8 / RGBA16 (normal in RGB, log depth in alpha). In a GL chain
// (RunInputs::gpu_values) its targets stay on the GPU: ink_lines(backend=gl) reads them as they
// are; any other consumer gets render_gbuffer's read-back. Needs OpenGL.
#include "ink_backend.h"
#include "node_helpers.h"
#include "scene_source.h"

#include <inkwell/filters/gbuffer_pass_params.h>
#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/scene/scene.h>

#ifdef INKWELL_HAVE_GL
#include "gpu_values.h"

#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/gl/pass_textures.h>
#endif

#include <memory>

namespace inkwell::compositor {
namespace {

using namespace detail;

// The GBufferPassParams fields the node exposes; the normal space is its own view_normals switch.
const gbuffer::FieldTable<filters::GBufferPassParams>& pass_node_fields() {
  static const auto table = gbuffer::pick_fields(filters::gbuffer_pass_fields(), {"format", "ids", "renormalize"});
  return table;
}

filters::GBufferPassParams pass_params(const ParamSet& p) {
  filters::GBufferPassParams g = fill_params(p, pass_node_fields());
  g.normals = p.flag("view_normals") ? gbuffer::NormalSpace::View : gbuffer::NormalSpace::World;
  return g;
}

Status run_render_gbuffer(NodeContext& ctx) {
#ifdef INKWELL_HAVE_GL
  auto context = thread_gl_context("render_gbuffer");
  if (!context) return context.status();
  const std::string& file = ctx.params->text("file");
  scene::Scene loaded;
  gbuffer::Camera camera;
  INKWELL_TRY(load_scene_source(ctx, loaded, camera));
  const filters::GBufferPassParams gp = pass_params(*ctx.params);
  ctx.notes.push_back("render_gbuffer: " + file + " (" + std::to_string(camera.width) + "x" +
                      std::to_string(camera.height) + " " + filters::to_string(gp.format) + ", camera " +
                      camera.source + ", " + (*context)->renderer() + ")");
  if (ctx.gpu_values) {
    gl::GBufferTextures targets;
    INKWELL_TRY(gl::render_gbuffer_textures(**context, loaded, camera, gp, targets).with_context(file));
    for (const auto& n : targets.meta.notes) ctx.notes.push_back(n);
    ctx.outputs["gbuffer"] = Value::of_gpu(ValueType::GBuffer, std::make_shared<GpuGBuffer>(std::move(targets)));
    return {};
  }
  auto gb = std::make_shared<gbuffer::GBuffer>();
  INKWELL_TRY(gl::render_gbuffer(**context, loaded, camera, gp, *gb).with_context(file));
  for (const auto& n : gb->notes) ctx.notes.push_back(n);
  ctx.outputs["gbuffer"] = Value::of_gbuffer(std::move(gb));
  return {};
#else
  (void)ctx;
  return Status::input_error("render_gbuffer: this inkwell was built without OpenGL (INKWELL_WITH_GL=OFF or no OSMesa)");
#endif
}

}  // namespace

void add_render_gbuffer_nodes(std::map<std::string, NodeType>& types) {
  NodeType t;
  t.name = "render_gbuffer";
  t.doc = "Rasterises a mesh scene (scene JSON, Blender export or mesh file) into a G-buffer on the GPU: float32, "
          "or packed rgba8 / rgba16 (normal in RGB, log depth in alpha); no colour plane (put the ink over render_toon).";
  t.outputs = {{"gbuffer", ValueType::GBuffer, "normal, depth, valid; ids unless ids = false"}};
  t.params = scene_source_params();
  t.scene_source = true;
  append_params(t.params, param_specs(pass_node_fields()));
  insert_after(t.params, "ids",
               {bool_param("view_normals", true,
                           "normals in view space (borders need it); false = world, as Blender's pass")});
  t.validate = [](const ParamSet& p) {
    INKWELL_TRY(check_scene_size(p));
    return filters::validate(pass_params(p));
  };
  t.run = run_render_gbuffer;
  types[t.name] = t;
}

}  // namespace inkwell::compositor
