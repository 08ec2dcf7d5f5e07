// render_fur: shells-and-fins fur of a mesh scene (gl::render_fur) as a graph source: its
// colour, coverage and G-buffer (the furry silhouette, so ink_lines outlines the fur). Only
// when called for: the node runs only if a requested output needs it (compile() culls it
// otherwise, so no texture is generated and no shell drawn), and it draws the G-buffer layers
// only when something reads its `gbuffer` port. Needs OpenGL.
#include "ink_backend.h"
#include "node_helpers.h"
#include "scene_source.h"

#include <inkwell/fur/fur_pass_params.h>

#ifdef INKWELL_HAVE_GL
#include <inkwell/gl/fur_pass.h>
#endif

#include <memory>
#include <sstream>

namespace inkwell::compositor {
namespace {

using namespace detail;

std::vector<std::string> split_files(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string f;
  while (std::getline(in, f, ';'))
    if (!f.empty()) out.push_back(f);
  return out;
}

// The FurPassParams fields the node exposes, the strand and lighting ones flattened.
const gbuffer::FieldTable<fur::FurPassParams>& fur_node_fields() {
  using namespace gbuffer;
  using P = fur::FurPassParams;
  const auto& pass = fur::fur_pass_fields();
  const auto& strand = fur::strand_fields();
  const auto& light = fur::fur_lighting_fields();
  static const FieldTable<P> table = {
      pick_field(pass, "shells"),
      pick_field(pass, "fins"),
      pick_field(pass, "cull_fins"),
      pick_field(pass, "length"),
      pick_field(pass, "texture_scale"),
      nested_field(&P::strands, pick_field(strand, "seed")),
      nested_field(&P::strands, pick_field(strand, "density")),
      renamed(nested_field(&P::strands, pick_field(strand, "thickness_texels")), "thickness"),
      nested_field(&P::strands, pick_field(strand, "length_variation")),
      nested_field(&P::strands, pick_field(strand, "color_variation")),
      pick_field(pass, "shadow_min"),
      pick_field(pass, "fur_color"),
      pick_field(pass, "skin"),
      pick_field(pass, "skin_tint"),
      nested_field(&P::lighting, pick_field(light, "kd")),
      nested_field(&P::lighting, pick_field(light, "pd")),
      nested_field(&P::lighting, pick_field(light, "ks")),
      nested_field(&P::lighting, pick_field(light, "ps")),
      pick_field(pass, "gbuffer_alpha"),
  };
  return table;
}

fur::FurPassParams fur_params(const ParamSet& p) {
  fur::FurPassParams f = fill_params(p, fur_node_fields());
  f.shell_images = split_files(p.text("shell_images"));
  return f;
}

Status run_render_fur(NodeContext& ctx) {
#ifdef INKWELL_HAVE_GL
  fur::FurPassParams fp = fur_params(*ctx.params);
  fp.gbuffer = ctx.uses("gbuffer");
  auto context = thread_gl_context("render_fur");
  if (!context) return context.status();
  const std::string& file = ctx.params->text("file");
  scene::Scene loaded;
  gbuffer::Camera camera;
  INKWELL_TRY(load_scene_source(ctx, loaded, camera));
  gl::FurResult res;
  gl::FurTimings t;
  INKWELL_TRY(gl::render_fur(**context, loaded, camera, fp, res, &t).with_context(file));
  ctx.notes.push_back("render_fur: " + file + " (" + std::to_string(camera.width) + "x" +
                      std::to_string(camera.height) + ", " + (*context)->renderer() + "), " +
                      std::to_string(res.draws.size()) + " draws; textures " + std::to_string(t.textures_ms) +
                      " ms, draw " + std::to_string(t.draw_ms) + " ms" +
                      (fp.gbuffer ? ", G-buffer " + std::to_string(t.gbuffer_ms) + " ms"
                                  : std::string(", G-buffer not drawn (no reader)")));
  for (const auto& n : res.notes) ctx.notes.push_back(n);
  ctx.outputs["image"] = Value::of_image(std::move(res.color));
  ctx.outputs["coverage"] = Value::of_mask(std::move(res.coverage));
  ctx.outputs["gbuffer"] = Value::of_gbuffer(std::make_shared<gbuffer::GBuffer>(std::move(res.gbuffer)));
  return {};
#else
  (void)ctx;
  return Status::input_error("render_fur: this inkwell was built without OpenGL (INKWELL_WITH_GL=OFF or no OSMesa)");
#endif
}

}  // namespace

void add_fur_nodes(std::map<std::string, NodeType>& types) {
  NodeType t;
  t.name = "render_fur";
  t.doc = "Draws shells-and-fins fur on a mesh scene on the GPU: colour, coverage and a G-buffer of the furry "
          "surface for the inks.";
  t.outputs = {{"image", ValueType::Image, "fur colour, premultiplied (the skin opaque unless skin=false)"},
               {"coverage", ValueType::Mask, "the image's alpha"},
               {"gbuffer", ValueType::GBuffer, "normal (world), depth, ids, valid of skin + texels >= gbuffer_alpha"}};
  t.params = scene_source_params();
  t.scene_source = true;
  append_params(t.params, param_specs(fur_node_fields()));
  insert_after(t.params, "color_variation",
               {string_param("shell_images", "", "image files for the levels instead, skin first, ';'-separated")});
  t.validate = [](const ParamSet& p) {
    INKWELL_TRY(check_scene_size(p));
    return fur::validate(fur_params(p));
  };
  t.run = run_render_fur;
  types[t.name] = t;
}

}  // namespace inkwell::compositor
