// Camera: the part of a camera sidecar (Blender's camera.json) that inkwell
// needs to bring world-space normals into view space.
//
// view_rotation is the upper-left 3x3 of the view matrix (world -> camera,
// Blender/OpenGL camera space: looking down -Z, +Y up). Normals are rotated
// only (the matrix is orthonormal for the cameras Blender writes; we check).
#pragma once

#include <inkwell/gbuffer/gbuffer.h>

#include <array>
#include <string>

namespace inkwell::gbuffer {

struct Camera {
  std::array<std::array<double, 3>, 3> view_rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  int width = 0, height = 0;  ///< resolution the camera was written for (0 = unknown)
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< pinhole intrinsics in pixels (0 = unknown)
  std::string source;  ///< file it came from
};

/// Load camera.json (keys: view_matrix or camera_to_world, resolution, intrinsics_px).
/// Errors name the file and the key.
Expected<Camera> load_camera_json(const std::string& path);

/// Rotate gb's world-space normals into view space (renormalised; zero normals stay zero).
/// Error if the G-buffer's size differs from the camera's resolution. Sets normal_space = View.
Status normals_to_view(GBuffer& gb, const Camera& camera);

}  // namespace inkwell::gbuffer
