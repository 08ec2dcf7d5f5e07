// render_gbuffer and render_gbuffer_textures: one draw of the flattened scene into the mesh-pass
// skeleton's 2-3 colour targets over a float depth buffer; read_back decodes them through
// gbuffer_targets.h (filters::unpack_gbuffer, the one decoder of the packed formats). The CPU
// side (view-space corners, projection) is gbuffer_pass_upload.cpp.
#include "gbuffer_pass_internal.h"
#include "gbuffer_targets.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "mesh_pass.h"
#include "pass_cache.h"
#include "pass_checks.h"

#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/gl/pass_textures.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gl {

namespace {

using detail::GlApi;
using filters::GBufferFormat;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_gbuffer";

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// gbuffer.vert / gbuffer.frag's uniforms.
void set_uniforms(const GlApi& gl, GLuint program, const gbuffer::Camera& cam, const GBufferPassParams& p) {
  const detail::Mat4 proj = detail::projection(cam);
  GLfloat pm[16], rot[9];
  for (int i = 0; i < 16; ++i) pm[i] = static_cast<GLfloat>(proj[i / 4][i % 4]);
  // World normals are rotated into view space for the facing test (view normals: identity).
  for (int i = 0; i < 9; ++i) {
    const int r = i / 3, c = i % 3;
    rot[i] = p.normals == gbuffer::NormalSpace::World ? static_cast<GLfloat>(cam.view[r][c]) : (r == c ? 1.f : 0.f);
  }
  const float near_f = static_cast<float>(cam.near_clip), far_f = static_cast<float>(cam.far_clip);
  // The codec's constants from the same float-rounded range that DepthRange carries.
  const double log_far = std::log(static_cast<double>(far_f)), log_ratio = std::log(static_cast<double>(far_f) / near_f);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_projection"), 1, GL_TRUE, pm);
  gl.UniformMatrix3fv(gl.GetUniformLocation(program, "u_out_to_view"), 1, GL_TRUE, rot);
  gl.Uniform1f(gl.GetUniformLocation(program, "u_near"), near_f);
  gl.Uniform1i(gl.GetUniformLocation(program, "u_packed"), p.format == GBufferFormat::Float32 ? 0 : 1);
  gl.Uniform1f(gl.GetUniformLocation(program, "u_log_far"), static_cast<float>(log_far));
  gl.Uniform1f(gl.GetUniformLocation(program, "u_inv_log_ratio"), static_cast<float>(1.0 / log_ratio));
}

// What the draw knows; read-back adds what the pixels tell (decoded_notes).
void render_notes(const gbuffer::Camera& cam, const GBufferPassParams& p, const detail::SceneVertices& sv,
                  std::vector<std::string>& notes) {
  notes.push_back(std::string(kName) + ": depth = planar view depth (-z in camera space, scene units) at pixel "
                  "centres, from the interpolated view-space z in float; background depth " +
                  num(p.background_depth) + "; clip near " + num(cam.near_clip) + ", far " + num(cam.far_clip));
  if (p.format == GBufferFormat::Float32) {
    notes.push_back(std::string(kName) + ": format float32 (RGBA32F: normal xyz, depth)");
  } else {
    const int bits = filters::gbuffer_format_bits(p.format);
    notes.push_back(std::string(kName) + ": format " + filters::to_string(p.format) + " (" + std::to_string(bits) +
                    "-bit unorm: normal codes round((n+1)/2*N), alpha = ln z linear over [" + num(cam.near_clip) +
                    ", " + num(cam.far_clip) + "]), decoded by filters::unpack_gbuffer");
  }
  notes.push_back(std::string(kName) + ": normals in " + gbuffer::to_string(p.normals) +
                  " space, turned toward the viewer where they faced away");
  for (const std::string& s : sv.notes) notes.push_back(std::string(kName) + ": " + s);
  auto count = [&](size_t k, const std::string& what) {
    if (k) notes.push_back(std::string(kName) + ": " + std::to_string(k) + " " + what);
  };
  count(sv.dropped_non_finite, "triangles dropped: a corner is not finite in view space");
  count(sv.dropped_far_out, "triangles dropped: a corner lies beyond 1e18 units in view space");
  count(sv.dropped_bad_index, "triangles dropped: an index past the vertex count");
  count(sv.zero_normals, "corner normals were zero or not finite (written as 0)");
  // No triangle: nothing is valid, so decoded_notes adds nothing after this one.
  if (sv.vertices.empty())
    notes.push_back(std::string(kName) + ": the scene has no drawable triangles: every pixel is background");
}

void decoded_notes(size_t triangles, size_t non_finite, gbuffer::GBuffer& gb) {
  if (non_finite) {
    gb.notes.push_back(std::string(kName) + ": " + std::to_string(non_finite) +
                       " pixels had a non-finite normal or depth and were made background");
  }
  bool any = false;
  for (std::uint8_t v : gb.valid.data) any = any || v;
  if (triangles && !any)
    gb.notes.push_back(std::string(kName) + ": no triangle covers a pixel centre: every pixel is background");
}

// The pass up to the draw; its targets stay in the cache (names in `names`) or are handed over
// into out's textures. out: everything but the planes.
Status render_targets(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                      const GBufferPassParams& p, detail::TargetUse use, GBufferTextures& out,
                      detail::GBufferTargetNames& names, GBufferPassTimings& t) {
  INKWELL_TRY(validate(p).with_context(kName));
  // The GL limit first: it is the environment's (Input), and on llvmpipe it equals
  // the camera's own 16384 bound, which gbuffer::validate would report as a Usage error.
  INKWELL_TRY(detail::check_target_size(ctx, camera, kName));
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));  // rigid view, clip range, intrinsics
  try {
    auto t0 = Clock::now();
    detail::SceneVertices sv;
    INKWELL_TRY(detail::build_scene_vertices(scene, camera, p.normals, p.ids, sv).with_context(kName));
    if (sv.vertices.size() > static_cast<size_t>(INT_MAX)) {
      return Status::input_error(std::string(kName) + ": " + std::to_string(sv.vertices.size() / 3) +
                                 " triangles exceed one draw's limit of " + std::to_string(INT_MAX / 3));
    }
    t.upload_ms = ms_since(t0);  // CPU flattening; the program build below is not counted
    INKWELL_TRY(ctx.make_current());
    detail::MeshPass pass(ctx, kName);
    detail::GBufferPassCache& cache = ctx.cache().gbuffer;
    const GlApi& gl = pass.gl();
    GLuint program = 0;
    INKWELL_TRY(detail::cached_program(gl, ctx.cache(), p.ids ? "gbuffer" : "gbuffer.coverage", "gbuffer.vert",
                                       "gbuffer.frag", p.ids ? "#define INKWELL_IDS 1\n" : "", program));
    detail::make_scene_vertex_array(gl, cache.vao, cache.vbo);
    INKWELL_TRY(pass.check("program setup"));
    t0 = Clock::now();
    INKWELL_TRY(pass.upload({{cache.vbo, sv.vertices.data(), sv.vertices.size() * sizeof(sv.vertices[0])}}));
    t.upload_ms += ms_since(t0);
    t0 = Clock::now();
    detail::TargetFormat formats[3];
    const int count = detail::gbuffer_target_formats(p, formats);
    INKWELL_TRY(pass.targets(cache.targets, camera.width, camera.height, formats, count));
    pass.begin_draw(cache.targets);
    if (!sv.vertices.empty()) {
      gl.UseProgram(program);
      set_uniforms(gl, program, camera, p);
      gl.BindVertexArray(cache.vao);
      gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(sv.vertices.size()));
    }
    INKWELL_TRY(pass.end_draw());
    t.draw_ms = ms_since(t0);
    t.triangles = sv.vertices.size() / 3;

    GBufferTextures res;
    res.params = p;
    res.range = {static_cast<float>(camera.near_clip), static_cast<float>(camera.far_clip)};
    res.triangles = t.triangles;
    res.meta.width = camera.width;
    res.meta.height = camera.height;
    res.meta.normal_space = p.normals;
    res.meta.intrinsics = {camera.fx, camera.fy, camera.cx, camera.cy};
    render_notes(camera, p, sv, res.meta.notes);
    names = detail::gbuffer_target_names(cache.targets, p.ids);
    if (use == detail::TargetUse::HandOver) detail::hand_over_gbuffer(pass, cache.targets, p.ids, 0, res);
    out = std::move(res);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "G-buffer", scene.triangle_count());
  }
  return {};
}

// The one read-back and decode of render_gbuffer's targets (fills t's readback_ms, decode_ms);
// `who` names the caller in errors.
Status read_targets(Context& ctx, const detail::GBufferTargetNames& names, const GBufferTextures& in,
                    gbuffer::GBuffer& out, GBufferPassTimings& t, const char* who) {
  INKWELL_TRY(ctx.make_current());
  auto t0 = Clock::now();
  detail::GBufferTexels texels;
  INKWELL_TRY(detail::read_gbuffer_targets(ctx.api(), ctx.cache(), names, in, texels, who));
  t.readback_ms = ms_since(t0);
  t0 = Clock::now();
  gbuffer::GBuffer gb;
  size_t non_finite = 0;
  INKWELL_TRY(detail::decode_gbuffer_targets(texels, in, gb, non_finite, who));
  decoded_notes(in.triangles, non_finite, gb);
  t.decode_ms = ms_since(t0);
  out = std::move(gb);
  return {};
}

}  // namespace

Status render_gbuffer(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                      const GBufferPassParams& p, gbuffer::GBuffer& out, GBufferPassTimings* timings) {
  GBufferPassTimings t;
  GBufferTextures targets;
  detail::GBufferTargetNames names;
  INKWELL_TRY(render_targets(ctx, scene, camera, p, detail::TargetUse::Keep, targets, names, t));
  try {
    INKWELL_TRY(read_targets(ctx, names, targets, out, t, kName));
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "G-buffer", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

Status render_gbuffer_textures(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                               const GBufferPassParams& p, GBufferTextures& out, GBufferPassTimings* timings) {
  GBufferPassTimings t;
  detail::GBufferTargetNames names;
  INKWELL_TRY(render_targets(ctx, scene, camera, p, detail::TargetUse::HandOver, out, names, t));
  if (timings) *timings = t;
  return {};
}

Status read_back(Context& ctx, const GBufferTextures& in, gbuffer::GBuffer& out, GBufferPassTimings* timings) {
  INKWELL_TRY(detail::check_gbuffer_textures(ctx, in, "read_back"));
  GBufferPassTimings t;
  try {
    INKWELL_TRY(read_targets(ctx, detail::gbuffer_target_names(in), in, out, t, "read_back"));
  } catch (const std::bad_alloc&) {
    return Status::input_error("read_back: out of memory for a " + std::to_string(in.meta.width) + "x" +
                               std::to_string(in.meta.height) + " G-buffer");
  }
  if (timings) timings->readback_ms = t.readback_ms, timings->decode_ms = t.decode_ms;
  return {};
}

}  // namespace inkwell::gl
