// The furry sphere and camera the fur pass tests share.
#pragma once

#include <inkwell/gbuffer/camera.h>
#include <inkwell/scene/scene.h>

#include <inkwell/test/render_test_util.h>

namespace inkwell::test {

/// A smooth 48x24 sphere of radius 1.2 at 5 units down the view axis.
inline scene::Scene fur_sphere() { return scene_of({uv_sphere({0, 0, -5}, 1.2, 48, 24, true)}); }
/// 160x120, f = 110 px: the sphere fills about half the height.
inline gbuffer::Camera fur_camera() { return simple_camera(160, 120, 110); }

}  // namespace inkwell::test
