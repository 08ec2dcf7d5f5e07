// render_file: scene + camera -> gl::render_gbuffer -> gbuffer::write_gbuffer (EXR + camera.json).
// The GL part is compiled only with INKWELL_HAVE_GL (compositor/CMakeLists.txt); without it
// the verb answers with an Input error and everything else in the compositor works.
#include <inkwell/compositor/render.h>
#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/scene/scene.h>

#include "output_path.h"

#ifdef INKWELL_HAVE_GL
#include <inkwell/gl/context.h>
#include <inkwell/gl/gbuffer_pass.h>
#endif

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <new>
#include <sstream>

namespace inkwell::compositor {

namespace {

constexpr int kMaxSide = 16384;        // gbuffer::validate(Camera)'s limit

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string sidecar_path(const RenderRequest& r) {
  if (!r.camera_output.empty()) return r.camera_output;
  return std::filesystem::path(r.output).replace_extension(".camera.json").string();
}

// Both files a render writes go through the outputs' check before any work: neither may be the
// scene or the --camera input (`-o shot.exr --camera shot.camera.json` would replace its own
// camera with the sidecar), and the sidecar's place must take a file.
Status check_render_outputs(const RenderRequest& r) {
  const std::vector<detail::NamedInput> inputs = {{"scene", r.scene}, {"--camera", r.camera}};
  INKWELL_TRY(detail::check_output("-o", r.output, inputs));
  return detail::check_output("camera sidecar", sidecar_path(r), inputs);
}

#ifdef INKWELL_HAVE_GL

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr double kDefaultFovY = 40;    // degrees, the default look-at camera
constexpr int kDefaultWidth = 960, kDefaultHeight = 540;  // its size when no --size is given

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A camera framing the bounding box of every finite world-space vertex: seen from +Z, raised
// 17 degrees and turned 19 degrees about +Y (+Y up, the usual mesh-file convention), 40 degree
// vertical field of view, the bounding sphere filling the narrower field.
Expected<gbuffer::Camera> default_camera(const scene::Scene& s, int w, int h, std::string& note) {
  std::array<double, 3> lo{}, hi{};
  bool any = false;
  for (const scene::MeshInstance& inst : s.meshes) {
    const std::vector<float>& p = inst.mesh.positions;
    for (size_t v = 0; v + 2 < p.size(); v += 3) {
      std::array<double, 3> q{};
      for (int i = 0; i < 3; ++i)
        q[i] = inst.model[i][0] * p[v] + inst.model[i][1] * p[v + 1] + inst.model[i][2] * p[v + 2] + inst.model[i][3];
      if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2])) continue;
      for (int i = 0; i < 3; ++i) {
        lo[i] = any ? std::min(lo[i], q[i]) : q[i];
        hi[i] = any ? std::max(hi[i], q[i]) : q[i];
      }
      any = true;
    }
  }
  if (!any) lo = {-1, -1, -1}, hi = {1, 1, 1};  // nothing to frame: a unit box at the origin
  const std::array<double, 3> c{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double r = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                       (hi[2] - lo[2]) * (hi[2] - lo[2])) / 2;
  if (!(r > 0) || !std::isfinite(r)) r = 1;
  const double pi = 3.14159265358979323846;
  const double half_y = kDefaultFovY * pi / 360, half_x = std::atan(std::tan(half_y) * w / h);
  const double dist = r / std::sin(std::min(half_x, half_y)) * 1.05;
  const double el = 17 * pi / 180, az = 19 * pi / 180;
  const std::array<double, 3> dir{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  const std::array<double, 3> eye{c[0] + dist * dir[0], c[1] + dist * dir[1], c[2] + dist * dir[2]};
  const double near_clip = std::max((dist - r) * 0.5, dist * 1e-4), far_clip = (dist + r) * 1.5;
  auto cam = gbuffer::look_at_camera(eye, c, {0, 1, 0}, kDefaultFovY, w, h, near_clip, far_clip);
  if (!cam) return cam.status();
  cam->source = "default look-at";
  note = "camera: none given, so a default look-at frames the bounding box (centre " + num(c[0]) + " " + num(c[1]) +
         " " + num(c[2]) + ", radius " + num(r) + (any ? "" : "; no finite vertex, unit box assumed") +
         ") from +Z, raised 17 deg, turned 19 deg about +Y, +Y up, 40 deg vertical fov, clip " + num(near_clip) +
         " .. " + num(far_clip);
  return *cam;
}

// Combined: the base colour of each pixel's material (premultiplied, alpha = coverage).
PlaneF combined(const gbuffer::GBuffer& gb, const scene::Scene& s, std::vector<std::string>& notes) {
  std::map<int, std::array<float, 4>> colour;
  for (const scene::Material& m : s.materials) colour[m.id] = m.base_color;
  PlaneF out(gb.width, gb.height, 4);
  const PlaneF& mat = gb.planes.at(gbuffer::kMaterialId);
  std::map<int, size_t> missing;
  for (size_t i = 0; i < gb.valid.data.size(); ++i) {
    if (!gb.valid.data[i]) continue;
    const int id = static_cast<int>(mat.data[i]);
    auto it = colour.find(id);
    const std::array<float, 4> c = it != colour.end() ? it->second : scene::Material{}.base_color;
    if (it == colour.end()) ++missing[id];
    for (int k = 0; k < 3; ++k) out.data[i * 4 + k] = c[k];
    out.data[i * 4 + 3] = 1;
  }
  for (const auto& [id, n] : missing) {
    notes.push_back("Combined: material id " + std::to_string(id) + " has no material in the scene (" +
                    std::to_string(n) + " px): default grey 0.8");
  }
  return out;
}

Status write_outputs(const RenderRequest& r, const gbuffer::GBuffer& gb, const scene::Scene& s,
                     const gbuffer::Camera& cam, const std::string& renderer, RenderReport& rep) {
  const PlaneF beauty = combined(gb, s, rep.notes);
  gbuffer::GBufferFileInfo info;
  info.camera_path = sidecar_path(r);
  info.format = filters::to_string(r.format);
  info.renderer = renderer;
  info.scene_file = r.scene;
  info.notes = rep.notes;
  INKWELL_TRY(gbuffer::write_gbuffer(r.output, gb, beauty, cam, info));
  rep.camera_output = info.camera_path;
  return {};
}

#endif  // INKWELL_HAVE_GL

}  // namespace

Status validate(const RenderRequest& r) {
  if (r.scene.empty()) return Status::usage_error("render: no scene file given");
  if (r.output.empty()) return Status::usage_error("render: no output given (-o out.exr)");
  if (lower_extension(r.output) != ".exr") {
    return Status::usage_error("render: " + r.output + ": the G-buffer is written as EXR (use a .exr output)");
  }
  if ((r.width == 0) != (r.height == 0) || r.width < 0 || r.height < 0 || r.width > kMaxSide || r.height > kMaxSide) {
    return Status::usage_error("render: size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                               " must be both 0 (the camera's) or both in [1, " + std::to_string(kMaxSide) + "]");
  }
  if (filters::gbuffer_format_bits(r.format) == 0) return Status::usage_error("render: unknown format");
  if (!r.camera_output.empty() && r.camera_output == r.output) {
    return Status::usage_error("render: the camera sidecar and the EXR are the same file " + r.output);
  }
  return {};
}

Expected<std::pair<int, int>> parse_size(const std::string& text) {
  const auto bad = Status::usage_error("--size " + text + ": expected WxH with each side in [1, " +
                                       std::to_string(kMaxSide) + "], e.g. 960x540");
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return bad;
  auto side = [&](const std::string& s, int& out) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoi(s);
    return out >= 1 && out <= kMaxSide;
  };
  int w = 0, h = 0;
  if (!side(text.substr(0, x), w) || !side(text.substr(x + 1), h)) return bad;
  return std::pair<int, int>{w, h};
}

std::string RenderReport::to_text() const {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "render: " << width << "x" << height << ", " << triangles << " triangles, camera: " << camera_source << "\n"
    << "  renderer  " << renderer << "\n"
    << "  load      " << load_ms << " ms\n"
    << "  context   " << context_ms << " ms\n"
    << "  upload    " << upload_ms << " ms\n"
    << "  draw      " << draw_ms << " ms\n"
    << "  readback  " << readback_ms << " ms\n"
    << "  decode    " << decode_ms << " ms\n"
    << "  write     " << write_ms << " ms\n";
  for (const std::string& n : notes) s << "  note: " << n << "\n";
  return s.str();
}

#ifdef INKWELL_HAVE_GL
Expected<gbuffer::Camera> render_camera(const scene::Scene& sc, const std::string& scene_file,
                                            const std::string& camera_json, int width, int height,
                                            std::vector<std::string>& notes) {
  gbuffer::Camera cam;
  if (!camera_json.empty()) {
    auto c = gbuffer::load_camera_json(camera_json, gbuffer::CameraUse::Render);
    if (!c) return c.status();
    cam = *c;
  } else if (sc.camera) {
    cam = *sc.camera;
  } else {
    std::string note;
    auto c = default_camera(sc, width ? width : kDefaultWidth, height ? height : kDefaultHeight, note);
    if (!c) return c.status().with_context(scene_file);
    cam = *c;
    notes.push_back(note);
  }
  if (width && (width != cam.width || height != cam.height)) {
    if (static_cast<long long>(width) * cam.height != static_cast<long long>(height) * cam.width) {
      notes.push_back("camera: resized " + std::to_string(cam.width) + "x" + std::to_string(cam.height) + " -> " +
                      std::to_string(width) + "x" + std::to_string(height) +
                      " changes the aspect: fx and fy scale apart (the field of view is kept per axis)");
    }
    const std::string source = cam.source;
    cam = gbuffer::resized(cam, width, height);
    cam.source = source + ", resized";
  }
  return cam;
}
#endif

Status render_file(const RenderRequest& r, RenderReport* report) {
  INKWELL_TRY(validate(r));
  INKWELL_TRY(check_render_outputs(r));
#ifndef INKWELL_HAVE_GL
  (void)report;
  return Status::input_error("render: this inkwell was built without OpenGL (inkwell::gl needs OSMesa: "
                             "libosmesa6-dev); the render verb is not available");
#else
  RenderReport rep;
  try {
    // A GL context first: without one there is no point reading a large scene.
    auto t0 = Clock::now();
    gl::ContextParams cp;
    cp.major = 3, cp.minor = 3;  // the pass's shaders are GLSL 330: softpipe offers 3.3 core only
    auto ctx = gl::create_offscreen_context(cp);
    if (!ctx) return ctx.status().with_context("render");
    rep.context_ms = ms_since(t0);
    rep.renderer = (*ctx)->renderer() + " | " + (*ctx)->version();

    t0 = Clock::now();
    auto loaded = scene::load_scene(r.scene);
    if (!loaded) return loaded.status();
    scene::Scene& sc = *loaded;
    rep.notes = sc.notes;
    auto chosen = render_camera(sc, r.scene, r.camera, r.width, r.height, rep.notes);
    if (!chosen) return chosen.status();
    const gbuffer::Camera cam = *chosen;
    rep.load_ms = ms_since(t0);
    rep.camera_source = cam.source;
    rep.width = cam.width;
    rep.height = cam.height;

    gl::GBufferPassParams p;
    p.format = r.format;
    gbuffer::GBuffer gb;
    gl::GBufferPassTimings t;
    INKWELL_TRY(gl::render_gbuffer(**ctx, sc, cam, p, gb, &t).with_context(r.scene));
    rep.upload_ms = t.upload_ms;
    rep.draw_ms = t.draw_ms;
    rep.readback_ms = t.readback_ms;
    rep.decode_ms = t.decode_ms;
    rep.triangles = t.triangles;
    rep.notes.insert(rep.notes.end(), gb.notes.begin(), gb.notes.end());

    t0 = Clock::now();
    INKWELL_TRY(write_outputs(r, gb, sc, cam, (*ctx)->renderer(), rep));
    rep.write_ms = ms_since(t0);
  } catch (const std::bad_alloc&) {
    return Status::input_error("render: " + r.scene + ": out of memory");
  } catch (const std::exception& e) {  // nlohmann serialisation, filesystem
    return Status::internal_error("render: " + r.scene + ": " + e.what());
  }
  if (report) *report = std::move(rep);
  return {};
#endif
}

}  // namespace inkwell::compositor
