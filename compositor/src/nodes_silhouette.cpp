// render_silhouettes: a mesh scene's lines by any of the lecture's silhouette methods
// (gl::render_silhouettes; `method` selects), as a graph source. Gives the ink as an image in
// the Gooch convention (silhouettes and borders in line_color, black; creases in crease_color,
// white; material boundaries in material_color, black; intersection curves in
// intersection_color; a pixel takes one class: silhouette, intersection, crease, material) and
// the coverage masks, so it goes over a render_toon image with `over`.
// Its params are SilhouetteParams' whole table. Needs OpenGL: without it, an Input error
// naming the node.
#include "ink_backend.h"
#include "node_helpers.h"
#include "scene_source.h"

#include <inkwell/toon/silhouette_params.h>

#ifdef INKWELL_HAVE_GL
#include <inkwell/gl/silhouette_pass.h>
#endif

#include <algorithm>

namespace inkwell::compositor {
namespace {

using namespace detail;

Status silhouette_params(const ParamSet& p, toon::SilhouetteParams& out) {
  const toon::SilhouetteParams s = fill_params(p, toon::silhouette_fields());
  INKWELL_TRY(toon::validate(s));
  out = s;
  return {};
}

Status run_render_silhouettes(NodeContext& ctx) {
#ifdef INKWELL_HAVE_GL
  const ParamSet& p = *ctx.params;
  toon::SilhouetteParams sp;
  INKWELL_TRY(silhouette_params(p, sp));
  auto context = thread_gl_context("render_silhouettes");
  if (!context) return context.status();
  const std::string& file = p.text("file");
  scene::Scene loaded;
  gbuffer::Camera camera;
  INKWELL_TRY(load_scene_source(ctx, loaded, camera));
  gl::SilhouetteResult res;
  INKWELL_TRY(gl::render_silhouettes(**context, loaded, camera, sp, res).with_context(file));
  const std::vector<double> line = p.color("line_color"), crease = p.color("crease_color"),
                            material = p.color("material_color"), cut = p.color("intersection_color");
  PlaneF image(camera.width, camera.height, 4), coverage(camera.width, camera.height, 1);
  for (size_t i = 0; i < res.lines.data.size(); ++i) {
    // Disjoint by contract (the min keeps the sum <= 1 whatever happens).
    const float l = res.lines.data[i], x = std::min(res.intersections.data[i], 1.f - l),
                c = std::min(res.creases.data[i], 1.f - l - x), m = std::min(res.materials.data[i], 1.f - l - x - c);
    for (int k = 0; k < 3; ++k)
      image.data[i * 4 + k] = static_cast<float>(l * line[k] + x * cut[k] + c * crease[k] + m * material[k]);
    image.data[i * 4 + 3] = coverage.data[i] = l + x + c + m;
  }
  ctx.notes.push_back("render_silhouettes: " + file + " (" + std::to_string(camera.width) + "x" +
                      std::to_string(camera.height) + ", camera " + camera.source + ", " + (*context)->renderer() + ")");
  for (const auto& n : res.notes) ctx.notes.push_back(n);
  ctx.outputs["image"] = Value::of_image(std::move(image));
  ctx.outputs["coverage"] = Value::of_mask(std::move(coverage));
  ctx.outputs["lines"] = Value::of_mask(std::move(res.lines));
  ctx.outputs["creases"] = Value::of_mask(std::move(res.creases));
  ctx.outputs["materials"] = Value::of_mask(std::move(res.materials));
  ctx.outputs["intersections"] = Value::of_mask(std::move(res.intersections));
  return {};
#else
  (void)ctx;
  return Status::input_error(
      "render_silhouettes: this inkwell was built without OpenGL (INKWELL_WITH_GL=OFF or no OSMesa)");
#endif
}

}  // namespace

void add_silhouette_nodes(std::map<std::string, NodeType>& types) {
  NodeType t;
  t.name = "render_silhouettes";
  t.doc = "Draws a mesh scene's silhouettes, borders, creases, material boundaries and intersection curves on the "
          "GPU by one of the "
          "lecture's methods (surface_angle, backface_bias, shell, edge_expansion, image_space, explicit_edges).";
  t.outputs = {{"image", ValueType::Image,
                "the ink, premultiplied: lines in line_color, creases in crease_color, materials in material_color, "
                "intersections in intersection_color"},
               {"coverage", ValueType::Mask, "lines + intersections + creases + materials"},
               {"lines", ValueType::Mask, "silhouettes and borders"},
               {"creases", ValueType::Mask, "creases that are not silhouettes (explicit_edges, image_space)"},
               {"materials", ValueType::Mask,
                "material boundaries that are neither silhouettes nor creases (explicit_edges, image_space)"},
               {"intersections", ValueType::Mask,
                "curves where two surfaces pass through each other, not silhouettes (explicit_edges)"}};
  t.params = scene_source_params();
  t.scene_source = true;
  append_params(t.params, param_specs(toon::silhouette_fields()));
  append_params(t.params,
                {color_param("line_color", {0, 0, 0}, "silhouettes and borders, scene-linear RGB (Gooch: black)"),
                 color_param("crease_color", {1, 1, 1}, "creases, scene-linear RGB (Gooch: white)"),
                 color_param("material_color", {0, 0, 0},
                             "material boundaries, scene-linear RGB (black, as borders)"),
                 color_param("intersection_color", {0, 0, 0},
                             "intersection curves, scene-linear RGB (black: where one surface hides another)")});
  t.validate = [](const ParamSet& p) {
    INKWELL_TRY(check_scene_size(p));
    toon::SilhouetteParams s;
    return silhouette_params(p, s);
  };
  t.run = run_render_silhouettes;
  types[t.name] = t;
}

}  // namespace inkwell::compositor
