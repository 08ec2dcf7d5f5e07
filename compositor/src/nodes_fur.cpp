// render_fur: shells-and-fins fur of a mesh scene (gl::render_fur) as a graph source: its
// colour, coverage and G-buffer (the furry silhouette, so ink_lines outlines the fur). Only
// when called for: the node runs only if a requested output needs it (compile() culls it
// otherwise, so no texture is generated and no shell drawn), and it draws the G-buffer layers
// only when something reads its `gbuffer` port. Needs OpenGL.
#include "ink_backend.h"
#include "node_helpers.h"
#include "scene_source.h"

#ifdef INKWELL_HAVE_GL
#include <inkwell/gl/fur_pass.h>
#endif

#include <memory>
#include <sstream>

namespace inkwell::compositor {
namespace {

using namespace detail;

#ifdef INKWELL_HAVE_GL
std::vector<std::string> split_files(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string f;
  while (std::getline(in, f, ';'))
    if (!f.empty()) out.push_back(f);
  return out;
}

gl::FurPassParams fur_params(const ParamSet& p) {
  gl::FurPassParams f;
  f.shells = static_cast<int>(p.number("shells"));
  f.fins = p.flag("fins");
  f.length = static_cast<float>(p.number("length"));
  f.texture_scale = static_cast<float>(p.number("texture_scale"));
  f.strands.seed = static_cast<std::uint64_t>(p.number("seed"));
  f.strands.density = static_cast<float>(p.number("density"));
  f.strands.thickness_texels = static_cast<float>(p.number("thickness"));
  f.strands.length_variation = static_cast<float>(p.number("length_variation"));
  f.strands.color_variation = static_cast<float>(p.number("color_variation"));
  f.shell_images = split_files(p.text("shell_images"));
  f.shadow_min = static_cast<float>(p.number("shadow_min"));
  const std::vector<double> c = p.color("fur_color");
  f.fur_color = {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
  f.skin = p.flag("skin");
  f.skin_tint = static_cast<float>(p.number("skin_tint"));
  f.lighting.kd = static_cast<float>(p.number("kd"));
  f.lighting.pd = static_cast<float>(p.number("pd"));
  f.lighting.ks = static_cast<float>(p.number("ks"));
  f.lighting.ps = static_cast<float>(p.number("ps"));
  f.gbuffer_alpha = static_cast<float>(p.number("gbuffer_alpha"));
  return f;
}
#endif

Status run_render_fur(NodeContext& ctx) {
#ifdef INKWELL_HAVE_GL
  gl::FurPassParams fp = fur_params(*ctx.params);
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
  ParamSpec shells = number_param("shells", 16, 1, 512, "shell count (cost ~ shells x fur area)");
  shells.type = ParamType::Integer;
  ParamSpec seed = number_param("seed", 1, 0, 9007199254740992.0, "texture seed (equal seeds: equal textures)");
  seed.type = ParamType::Integer;
  t.params = scene_source_params();
  t.scene_source = true;
  t.params.insert(t.params.end(), {
      shells,
      bool_param("fins", true, "draw the fins (hair seen side-on at the silhouette)"),
      number_param("length", 0.05, 0, 1e6, "fur length, scene units", true),
      number_param("texture_scale", 2, 0, 1e6, "shell texture tiles per scene unit", true),
      seed,
      number_param("density", 0.25, 0, 4, "strands per texel of the 128x128 tile", true),
      number_param("thickness", 1.2, 0, 16, "strand radius at the root, texels", true),
      number_param("length_variation", 0.4, 0, 1, "share of the strand length that varies", false, true),
      number_param("color_variation", 0.3, 0, 1, "share of the strand brightness that varies"),
      string_param("shell_images", "", "image files for the levels instead, skin first, ';'-separated"),
      number_param("shadow_min", 0.35, 0, 1, "shell shadow at the skin (1 at the tips)"),
      color_param("fur_color", {0.62, 0.46, 0.30}, "fur colour, scene-linear RGB"),
      bool_param("skin", true, "draw the skin's colour; false: depth only, to put the fur over a render_toon image"),
      number_param("skin_tint", 0.45, 0, 1, "brightness of the skin between the roots"),
      number_param("kd", 0.8, 0, 1e6, "diffuse weight of sin(N,L)^pd"),
      number_param("pd", 2, 0, 1e4, "diffuse exponent"),
      number_param("ks", 0.2, 0, 1e6, "specular weight of sin(N,H)^ps"),
      number_param("ps", 32, 0, 1e4, "specular exponent"),
      number_param("gbuffer_alpha", 0.5, 0, 1, "texels at or above this alpha are surface in the G-buffer", true),
  });
#ifdef INKWELL_HAVE_GL
  t.validate = [](const ParamSet& p) {
    INKWELL_TRY(check_scene_size(p));
    return gl::validate(fur_params(p));
  };
#endif
  t.run = run_render_fur;
  types[t.name] = t;
}

}  // namespace inkwell::compositor
