// The camera's keys of a camera.json, as load_camera_json reads them back. Private to
// inkwell_gbuffer (nlohmann-json stays inside): write_gbuffer adds the G-buffer's keys after them.
#pragma once

#include <inkwell/gbuffer/camera.h>

#include <nlohmann/json.hpp>

namespace inkwell::gbuffer::detail {

/// resolution, intrinsics_px, clip_start, clip_end, camera_to_world, view_matrix and the
/// conventions they follow, in the order Blender's exporter writes them.
nlohmann::ordered_json camera_json(const Camera& c);

}  // namespace inkwell::gbuffer::detail
