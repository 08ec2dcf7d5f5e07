// What the scene source nodes (render_toon, render_silhouettes) share: the file / camera /
// size params, their cross-field check, and loading the scene with its render camera.
#pragma once

#include "node_helpers.h"

#include <inkwell/scene/scene.h>

#include <vector>

namespace inkwell::compositor::detail {

/// file (required), camera, width, height: the four params every scene source starts with.
std::vector<ParamSpec> scene_source_params();

/// width and height are both 0 (the camera's) or both set.
Status check_scene_size(const ParamSet& p);

/// The scene of p's `file` and its camera (p's `camera` json, `width` x `height`), notes into
/// ctx.notes. Errors name the file. Needs a build with inkwell::gl (render_camera).
Status load_scene_source(NodeContext& ctx, scene::Scene& scene, gbuffer::Camera& camera);

}  // namespace inkwell::compositor::detail
