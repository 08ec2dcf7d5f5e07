// The whole `inkwell render` job as one library call: load a scene (inkwell or Blender-export
// JSON, or a bare mesh file), pick its camera, rasterise a G-buffer on the GPU
// (gl::render_gbuffer through an offscreen OSMesa context) and write it with
// gbuffer::write_gbuffer (<inkwell/gbuffer/exr_io.h>: the channels, in Blender's layout, and the
// camera.json sidecar are listed there), so that `inkwell composite out.exr --camera
// out.camera.json` inks it like a Cycles render. The beauty (Combined) is the material base
// colour, unlit, premultiplied, alpha = coverage: a beauty for the default graph.
// Built without inkwell::gl, render_file answers with an Input error.
#pragma once

#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/scene/scene.h>

#include <string>
#include <utility>
#include <vector>

namespace inkwell::compositor {

struct RenderRequest {
  std::string scene;    // scene JSON (inkwell's or a Blender export's) or a mesh (.obj .ply .off .stl)
  std::string camera;   // camera.json overriding the scene's camera; empty = the scene's, else a default look-at
  int width = 0;        // output width in pixels, [1, 16384]; 0 (with height 0) = the camera's
  int height = 0;       // output height in pixels, [1, 16384]; intrinsics scale with the size
  filters::GBufferFormat format = filters::GBufferFormat::Float32;  // render target: float32 | rgba16 | rgba8
  std::string output;   // .exr path
  std::string camera_output;  // camera sidecar; empty = the output's path with .exr -> .camera.json
};
/// Usage error naming the field (missing paths, a non-.exr output, a half-given size). O(1).
Status validate(const RenderRequest& r);

/// The camera a render uses: `camera_json` if given, else the scene's, else a look-at framing
/// the scene's bounding box (noted); then resized to width x height when those are non-zero
/// (a changed aspect is noted). Shared by render_file and the render_toon node. Errors name the
/// file. Defined only in builds with inkwell::gl (INKWELL_HAVE_GL); render_file says so otherwise.
Expected<gbuffer::Camera> render_camera(const scene::Scene& sc, const std::string& scene_file,
                                            const std::string& camera_json, int width, int height,
                                            std::vector<std::string>& notes);

/// What one render did, for `--trace` and for programs.
struct RenderReport {
  std::string renderer;        ///< "llvmpipe (...) | 4.5 (Core Profile) Mesa 22.3.6"
  std::string camera_source;   ///< where the camera came from ("camera.json", "default look-at", ...)
  std::string camera_output;   ///< the sidecar written
  int width = 0, height = 0;
  size_t triangles = 0;        ///< triangles drawn
  double load_ms = 0;          ///< scene and camera files
  double context_ms = 0;       ///< offscreen context creation (driver start-up)
  double upload_ms = 0, draw_ms = 0, readback_ms = 0, decode_ms = 0;  ///< gl::GBufferPassTimings
  double write_ms = 0;         ///< EXR and camera.json
  std::vector<std::string> notes;  ///< the scene's, the camera choice, the G-buffer's
  /// Multi-line summary (timings, then notes) for stderr.
  std::string to_text() const;
};

/// "960x540" -> {960, 540}; Usage error naming the text otherwise. Each side in [1, 16384].
Expected<std::pair<int, int>> parse_size(const std::string& text);

/// Render request.scene to request.output (see above). Errors: bad request (Usage), unreadable
/// scene / camera, no OpenGL ("render: OpenGL: ..."), sizes beyond the GL limit, unwritable
/// output (Input). Cost: the scene load, one draw, 2-3 readbacks, an EXR of 9 float channels.
Status render_file(const RenderRequest& request, RenderReport* report = nullptr);

}  // namespace inkwell::compositor
