// render_toon and render_toon_textures: the G-buffer pass's CPU side (detail::build_scene_vertices,
// detail::projection) feeding one draw of toon.vert/toon.frag into the mesh-pass skeleton's
// 4 colour targets (shaded colour, then render_gbuffer's float32 targets with ids) over a float
// depth buffer; read_back decodes the G-buffer half with gbuffer_targets.h, as render_gbuffer.
#include "gbuffer_pass_internal.h"
#include "gbuffer_targets.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "mesh_pass.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "scene_light.h"

#include <inkwell/filters/packed_format.h>
#include <inkwell/gl/pass_textures.h>
#include <inkwell/gl/toon_pass.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <new>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gl {

namespace {

using detail::GlApi;
using Clock = std::chrono::steady_clock;
using Vec3 = detail::Dir3;
using detail::world_to_view;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_toon";
// Material ids past this share default_base_color (a 1D table of 4096 texels is 64 KiB, and
// every GL 3.3 implementation supports that width).
constexpr int kMaxMaterialTable = 4096;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// RGBA texel i = base colour of material id i (unlisted ids: the default colour).
std::vector<float> material_table(const scene::Scene& s, const ToonPassParams& p) {
  int count = 1;
  for (const scene::Material& m : s.materials)
    if (m.id >= 1 && m.id < kMaxMaterialTable) count = std::max(count, m.id + 1);
  std::vector<float> t(static_cast<size_t>(count) * 4);
  for (int i = 0; i < count; ++i) {
    for (int c = 0; c < 3; ++c) t[i * 4 + c] = p.default_base_color[c];
    t[i * 4 + 3] = 1;
  }
  for (const scene::Material& m : s.materials) {
    if (m.id < 1 || m.id >= count) continue;
    for (int c = 0; c < 3; ++c) {
      const float v = m.base_color[c];
      t[m.id * 4 + c] = std::isfinite(v) && v > 0 ? v : 0.f;  // a negative or NaN colour would leak into the image
    }
  }
  return t;
}

void define_1d(const GlApi& gl, GLuint tex, const std::vector<float>& rgba, GLint filter) {
  gl.BindTexture(GL_TEXTURE_1D, tex);
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 0);  // one level: complete without mipmaps
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, static_cast<GLsizei>(rgba.size() / 4), 0, GL_RGBA, GL_FLOAT,
                rgba.data());
}

// toon.vert / toon.frag's uniforms and lookup textures.
void set_uniforms(const GlApi& gl, GLuint program, const detail::ToonPassCache& cache, const gbuffer::Camera& cam,
                  const ToonPassParams& p, const Vec3& light, int ramp_size, int material_count) {
  auto loc = [&](const char* n) { return gl.GetUniformLocation(program, n); };
  auto vec3 = [&](const char* n, float a, float b, float c) {
    const GLfloat v[3] = {a, b, c};
    gl.Uniform3fv(loc(n), 1, v);
  };
  auto rgb = [&](const char* n, const std::array<float, 3>& c) { vec3(n, c[0], c[1], c[2]); };
  const detail::Mat4 proj = detail::projection(cam);
  GLfloat pm[16], rot[9];
  for (int i = 0; i < 16; ++i) pm[i] = static_cast<GLfloat>(proj[i / 4][i % 4]);
  for (int i = 0; i < 9; ++i) rot[i] = static_cast<GLfloat>(cam.view[i / 3][i % 3]);
  gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, pm);
  gl.UniformMatrix3fv(loc("u_out_to_view"), 1, GL_TRUE, rot);
  gl.Uniform1f(loc("u_near"), static_cast<float>(cam.near_clip));
  const Vec3 lv = world_to_view(cam.view, light);
  vec3("u_light_world", float(light[0]), float(light[1]), float(light[2]));
  vec3("u_light_view", float(lv[0]), float(lv[1]), float(lv[2]));
  gl.Uniform1i(loc("u_materials"), 1);
  gl.Uniform1i(loc("u_material_count"), material_count);
  rgb("u_default_kd", p.default_base_color);
  gl.Uniform1i(loc("u_tones"), p.cel.tones);
  gl.Uniform1f(loc("u_dark_below"), p.cel.dark_below);
  gl.Uniform1f(loc("u_highlight_at"), p.cel.highlight_at);
  rgb("u_cel_light", p.cel.light);
  rgb("u_cel_dark", p.cel.dark);
  rgb("u_cel_highlight", p.cel.highlight);
  gl.Uniform1i(loc("u_ramp"), 0);
  gl.Uniform1f(loc("u_ramp_size"), static_cast<float>(ramp_size));
  gl.Uniform1i(loc("u_gooch_highlight"), p.gooch.highlight ? 1 : 0);
  gl.Uniform1f(loc("u_shininess"), p.gooch.shininess);
  gl.Uniform1f(loc("u_surface_angle"), p.surface_angle);
  gl.Uniform1i(loc("u_per_vertex_light"), p.per_vertex_light ? 1 : 0);
  rgb("u_silhouette", p.silhouette_color);
  detail::bind_textures(gl, {{GL_TEXTURE_1D, cache.ramp}, {GL_TEXTURE_1D, cache.materials}});
}

// The G-buffer half of the targets: render_gbuffer's float32 layout with ids and world normals.
GBufferPassParams gbuffer_params(const ToonPassParams& p) {
  GBufferPassParams g;
  g.format = filters::GBufferFormat::Float32;
  g.ids = true;
  g.normals = gbuffer::NormalSpace::World;
  g.background_depth = p.background_depth;
  return g;
}

// What the draw knows; read_targets adds the count of non-finite pixels.
void render_notes(const scene::Scene& s, const gbuffer::Camera& cam, const ToonPassParams& p,
                  const detail::SceneVertices& sv, const std::string& light_note, int material_count,
                  std::vector<std::string>& notes) {
  auto note = [&](const std::string& t) { notes.push_back(std::string(kName) + ": " + t); };
  note(std::string(to_string(p.shading)) + " shading, N.L per vertex from corner normals, interpolated; " +
       "planar depth from the interpolated view z, background depth " + num(p.background_depth) + "; clip near " +
       num(cam.near_clip) + ", far " + num(cam.far_clip) + "; normals in world space, turned toward the viewer");
  note(light_note);
  if (p.surface_angle > 0) note("surface-angle silhouette where |V.N| < " + num(p.surface_angle));
  for (const std::string& t : sv.notes) note(t);
  std::set<std::uint32_t> listed, unlisted;
  for (const scene::Material& m : s.materials)
    if (m.id >= 1 && m.id < material_count) listed.insert(static_cast<std::uint32_t>(m.id));
  for (const detail::GBufferVertex& v : sv.vertices)
    if (!listed.count(v.ids[1])) unlisted.insert(v.ids[1]);
  if (!unlisted.empty()) {
    note(std::to_string(unlisted.size()) + " material id(s) without a scene material (first " +
         std::to_string(*unlisted.begin()) + ") shaded with default_base_color");
  }
  auto count = [&](size_t k, const std::string& what) {
    if (k) note(std::to_string(k) + " " + what);
  };
  count(sv.dropped_non_finite, "triangles dropped: a corner is not finite in view space");
  count(sv.dropped_far_out, "triangles dropped: a corner lies beyond 1e18 units in view space");
  count(sv.dropped_bad_index, "triangles dropped: an index past the vertex count");
  count(sv.zero_normals, "corner normals were zero or not finite (written as 0, N.L = 0)");
  // No triangle: nothing is valid, so no count of non-finite pixels follows this one.
  if (sv.vertices.empty()) note("the scene has no drawable triangles: every pixel is background");
}

// The pass up to the draw; its targets stay in the cache (names in color, names) or are handed
// over into out's textures. out: everything but the planes.
Status render_targets(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                      const ToonPassParams& p, detail::TargetUse use, ToonTextures& out, GLuint& color,
                      detail::GBufferTargetNames& names, ToonPassTimings& t) {
  INKWELL_TRY(validate(p).with_context(kName));
  INKWELL_TRY(detail::check_target_size(ctx, camera, kName));
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));
  try {
    auto t0 = Clock::now();
    detail::SceneVertices sv;
    INKWELL_TRY(detail::build_scene_vertices(scene, camera, gbuffer::NormalSpace::World, true, sv).with_context(kName));
    if (sv.vertices.size() > static_cast<size_t>(INT_MAX)) {
      return Status::input_error(std::string(kName) + ": " + std::to_string(sv.vertices.size() / 3) +
                                 " triangles exceed one draw's limit of " + std::to_string(INT_MAX / 3));
    }
    std::string light_note;
    ToonTextures res;
    res.light_world = detail::resolve_light(scene, camera, p.light, light_note);
    const std::vector<float> ramp = toon::gooch_ramp_texels(p.gooch);
    const std::vector<float> materials = material_table(scene, p);
    const int material_count = static_cast<int>(materials.size() / 4);
    t.upload_ms = ms_since(t0);
    INKWELL_TRY(ctx.make_current());
    detail::MeshPass pass(ctx, kName);
    detail::ToonPassCache& cache = ctx.cache().toon;
    const GlApi& gl = pass.gl();
    const bool gooch = p.shading == ToonShading::Gooch;
    GLuint program = 0;
    INKWELL_TRY(detail::cached_program(gl, ctx.cache(), gooch ? "toon.gooch" : "toon.cel", "toon.vert", "toon.frag",
                                       std::string(gooch ? "#define INKWELL_GOOCH 1\n" : "") + toon::shading_glsl() +
                                           "\n",
                                       program));
    detail::make_scene_vertex_array(gl, cache.vao, cache.vbo);
    INKWELL_TRY(pass.check("program setup"));
    t0 = Clock::now();
    if (!cache.ramp) {
      gl.GenTextures(1, &cache.ramp);
      gl.GenTextures(1, &cache.materials);
    }
    define_1d(gl, cache.ramp, ramp, GL_LINEAR);
    define_1d(gl, cache.materials, materials, GL_NEAREST);
    INKWELL_TRY(pass.upload({{cache.vbo, sv.vertices.data(), sv.vertices.size() * sizeof(sv.vertices[0])}},
                            "vertex and lookup texture upload"));
    t.upload_ms += ms_since(t0);
    t0 = Clock::now();
    res.gbuffer.params = gbuffer_params(p);
    detail::TargetFormat formats[4] = {detail::kRgba32f};
    const int count = 1 + detail::gbuffer_target_formats(res.gbuffer.params, formats + 1);
    INKWELL_TRY(pass.targets(cache.targets, camera.width, camera.height, formats, count));
    pass.begin_draw(cache.targets);
    if (!sv.vertices.empty()) {
      gl.UseProgram(program);
      set_uniforms(gl, program, cache, camera, p, res.light_world, static_cast<int>(ramp.size() / 4), material_count);
      gl.BindVertexArray(cache.vao);
      gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(sv.vertices.size()));
    }
    INKWELL_TRY(pass.end_draw());
    t.draw_ms = ms_since(t0);
    t.triangles = sv.vertices.size() / 3;

    GBufferTextures& g = res.gbuffer;
    g.range = {static_cast<float>(camera.near_clip), static_cast<float>(camera.far_clip)};
    g.triangles = t.triangles;
    g.meta.width = camera.width;
    g.meta.height = camera.height;
    g.meta.normal_space = gbuffer::NormalSpace::World;
    g.meta.intrinsics = {camera.fx, camera.fy, camera.cx, camera.cy};
    render_notes(scene, camera, p, sv, light_note, material_count, g.meta.notes);
    color = cache.targets.colour[0];
    names = detail::gbuffer_target_names(cache.targets, true, 1);
    if (use == detail::TargetUse::HandOver) {
      res.color = pass.hand_over(cache.targets, 0);
      detail::hand_over_gbuffer(pass, cache.targets, true, 1, g);
    }
    out = std::move(res);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "toon image", scene.triangle_count());
  }
  return {};
}

// The one read-back and decode of render_toon's targets (fills t's readback_ms, decode_ms);
// `who` names the caller in errors.
Status read_targets(Context& ctx, GLuint color, const detail::GBufferTargetNames& names, const ToonTextures& in,
                    ToonResult& out, ToonPassTimings& t, const char* who) {
  INKWELL_TRY(ctx.make_current());
  const GBufferTextures& g = in.gbuffer;
  auto t0 = Clock::now();
  ToonResult res;
  res.color = PlaneF(g.meta.width, g.meta.height, 4);
  INKWELL_TRY(detail::read_texels(ctx.api(), ctx.cache(), color, g.meta.width, g.meta.height, detail::kRgba32f,
                                  res.color.data.data(), who));
  detail::GBufferTexels texels;
  INKWELL_TRY(detail::read_gbuffer_targets(ctx.api(), ctx.cache(), names, g, texels, who));
  t.readback_ms = ms_since(t0);
  t0 = Clock::now();
  size_t non_finite = 0;
  INKWELL_TRY(detail::decode_gbuffer_targets(texels, g, res.gbuffer, non_finite, who, &res.color));
  if (non_finite) {
    res.gbuffer.notes.push_back(std::string(kName) + ": " + std::to_string(non_finite) +
                                " pixels had a non-finite normal, depth or colour and were made background");
  }
  res.light_world = in.light_world;
  t.decode_ms = ms_since(t0);
  out = std::move(res);
  return {};
}

}  // namespace

size_t ToonTextures::bytes() const { return (color ? color->bytes() : 0) + gbuffer.bytes(); }

Status render_toon(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                   const ToonPassParams& p, ToonResult& out, ToonPassTimings* timings) {
  ToonPassTimings t;
  ToonTextures targets;
  GLuint color = 0;
  detail::GBufferTargetNames names;
  INKWELL_TRY(render_targets(ctx, scene, camera, p, detail::TargetUse::Keep, targets, color, names, t));
  try {
    INKWELL_TRY(read_targets(ctx, color, names, targets, out, t, kName));
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "toon image", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

Status render_toon_textures(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                            const ToonPassParams& p, ToonTextures& out, ToonPassTimings* timings) {
  ToonPassTimings t;
  GLuint color = 0;
  detail::GBufferTargetNames names;
  INKWELL_TRY(render_targets(ctx, scene, camera, p, detail::TargetUse::HandOver, out, color, names, t));
  if (timings) *timings = t;
  return {};
}

Status read_back(Context& ctx, const ToonTextures& in, ToonResult& out, ToonPassTimings* timings) {
  const GBufferTextures& g = in.gbuffer;
  INKWELL_TRY(detail::check_texture(ctx, in.color.get(), g.meta.width, g.meta.height, GL_RGBA32F, "color", "read_back"));
  INKWELL_TRY(detail::check_gbuffer_textures(ctx, g, "read_back"));
  if (g.params.format != filters::GBufferFormat::Float32 || !g.params.ids)
    return Status::usage_error("read_back: ToonTextures.gbuffer must be float32 with ids (render_toon's layout)");
  ToonPassTimings t;
  try {
    INKWELL_TRY(read_targets(ctx, in.color->name(), detail::gbuffer_target_names(g), in, out, t, "read_back"));
  } catch (const std::bad_alloc&) {
    return Status::input_error("read_back: out of memory for a " + std::to_string(g.meta.width) + "x" +
                               std::to_string(g.meta.height) + " toon image");
  }
  if (timings) timings->readback_ms = t.readback_ms, timings->decode_ms = t.decode_ms;
  return {};
}

}  // namespace inkwell::gl
