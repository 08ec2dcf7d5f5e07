// scene_source.h: the params and loading shared by render_toon and render_silhouettes.
#include "scene_source.h"

#include <inkwell/compositor/render.h>

namespace inkwell::compositor::detail {

std::vector<ParamSpec> scene_source_params() {
  ParamSpec width = number_param("width", 0, 0, 16384, "output width in pixels; 0 = the camera's");
  width.type = ParamType::Integer;
  ParamSpec height = number_param("height", 0, 0, 16384, "output height in pixels; 0 = the camera's");
  height.type = ParamType::Integer;
  return {string_param("file", "", "scene JSON, Blender export scene.json or mesh file (required)", {}, true),
          string_param("camera", "", "camera.json overriding the scene's camera"), width, height};
}

Status check_scene_size(const ParamSet& p) {
  if ((p.number("width") == 0) != (p.number("height") == 0))
    return Status::usage_error("width and height must both be 0 (the camera's) or both be set");
  return {};
}

Status load_scene_source(NodeContext& ctx, scene::Scene& scene, gbuffer::Camera& camera) {
#ifdef INKWELL_HAVE_GL
  const ParamSet& p = *ctx.params;
  const std::string& file = p.text("file");
  auto loaded = scene::load_scene(file);
  if (!loaded) return loaded.status();
  for (const auto& n : loaded->notes) ctx.notes.push_back(n);
  auto cam = render_camera(*loaded, file, p.text("camera"), static_cast<int>(p.number("width")),
                           static_cast<int>(p.number("height")), ctx.notes);
  if (!cam) return cam.status();
  scene = std::move(*loaded);
  camera = *cam;
  return {};
#else
  (void)ctx, (void)scene, (void)camera;
  return Status::input_error(ctx.node + ": this inkwell was built without OpenGL");
#endif
}

}  // namespace inkwell::compositor::detail
