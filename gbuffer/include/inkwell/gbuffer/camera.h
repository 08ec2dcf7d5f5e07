// Camera: inkwell's one pinhole camera, and its file, Blender's camera.json sidecar.
//
// The GL passes project with it (`inkwell render`, render_toon, ...); a compositor reads it
// to bring world-space normals into view space. Conventions: camera space looks down -Z with
// +Y up (OpenGL / Blender); matrices are row-major and transform column vectors
// (p_camera = view * [x y z 1]^T); pixel centres at (col + 0.5, row + 0.5), row 0 = top.
// A camera.json read only to rotate normals may leave out resolution and intrinsics: they
// stay 0 (unknown). A camera that renders must pass validate().
#pragma once

#include <inkwell/gbuffer/gbuffer.h>

#include <array>
#include <string>

namespace inkwell::gbuffer {

using Mat4 = std::array<std::array<double, 4>, 4>;  ///< row-major, column vectors
Mat4 identity();

struct Camera {
  int width = 0, height = 0;  // image size in pixels, [1, 16384] to render; 0 = unknown
  double fx = 0, fy = 0;      // focal lengths in pixels, > 0 to render; 0 = unknown
  double cx = 0, cy = 0;      // principal point in pixels
  double near_clip = 0.1;     // scene units, > 0
  double far_clip = 1000;     // scene units, > near_clip
  Mat4 view = identity();     // world -> camera, rigid (rotation orthonormal, det +1)
  std::string source;         // where it came from: "cam.json", "look-at in scene.json", ...
};

/// Usage error naming the field and its value unless the camera can render: size in
/// [1, 16384], fx, fy > 0, finite intrinsics, 0 < near_clip < far_clip, rigid view with last
/// row (0, 0, 0, 1). O(1).
Status validate(const Camera& c);

/// look-at camera: eye, target, up in world space; vertical field of view in degrees (0, 180),
/// principal point at the image centre. Usage error on a degenerate view or a bad field.
Expected<Camera> look_at_camera(const std::array<double, 3>& eye, const std::array<double, 3>& target,
                                const std::array<double, 3>& up, double fov_y_deg, int width, int height,
                                double near_clip, double far_clip);

/// Same camera at another resolution (intrinsics scaled; aspect may change: fx, fy scale apart).
Camera resized(const Camera& c, int width, int height);

/// What a camera.json must hold for the use it is read for.
enum class CameraUse {
  Normals,  ///< view_matrix or camera_to_world; resolution, intrinsics_px, clip_* when present
  Render,   ///< all of resolution, intrinsics_px, view_matrix or camera_to_world, clip_start,
            ///< clip_end, and the camera must validate()
};

/// Load camera.json (keys as Blender's exporter and `inkwell render` write them; others are
/// ignored). view_matrix wins over camera_to_world (then inverted). Input errors name the file
/// and the key (`cam.json: key "intrinsics_px.fx": missing`).
Expected<Camera> load_camera_json(const std::string& path, CameraUse use);

/// Input error naming the camera unless its resolution is unknown (0) or gb's size. O(1).
Status check_camera_fits(const GBuffer& gb, const Camera& camera);

/// Rotate gb's world-space normals into view space (renormalised; zero normals stay zero) and
/// set its intrinsics when the camera knows them. Error if the G-buffer's size differs from
/// the camera's resolution. Sets normal_space = View. Cost: one pass over the normal plane.
Status normals_to_view(GBuffer& gb, const Camera& camera);

}  // namespace inkwell::gbuffer
