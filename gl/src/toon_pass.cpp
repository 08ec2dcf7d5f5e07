// render_toon: the G-buffer pass's CPU side (detail::build_scene_vertices, detail::projection)
// feeding one draw of toon.vert/toon.frag into 4 colour targets (shaded colour, normal+depth,
// object id, material id) and a float depth buffer; the G-buffer planes are decoded through
// filters::unpack_gbuffer like render_gbuffer's float32 path.
#include "gbuffer_pass_internal.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "scene_light.h"
#include "shaders.h"

#include <inkwell/filters/packed_format.h>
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

using detail::define_target_texture;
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

Status gl_check(const GlApi& gl, const char* step) { return detail::gl_check(gl, kName, step); }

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

struct Readback {
  std::vector<float> color, surface;
  std::vector<std::uint32_t> object, material;
};

class Pass {
 public:
  Pass(const GlApi& gl, detail::ToonPassCache& cache) : m_gl(gl), m_c(cache) {}

  Status program(detail::PassCache& pc, ToonShading shading, GLuint& out) {
    const bool gooch = shading == ToonShading::Gooch;
    INKWELL_TRY(detail::cached_program(m_gl, pc, gooch ? "toon.gooch" : "toon.cel", "toon.vert", "toon.frag",
                                       std::string(gooch ? "#define INKWELL_GOOCH 1\n" : "") + toon::shading_glsl() +
                                           "\n",
                                       out));
    detail::make_scene_vertex_array(m_gl, m_c.vao, m_c.vbo);
    return gl_check(m_gl, "program setup");
  }

  Status upload(const std::vector<detail::GBufferVertex>& v, const std::vector<float>& ramp,
                const std::vector<float>& materials) {
    if (!m_c.ramp) {
      m_gl.GenTextures(1, &m_c.ramp);
      m_gl.GenTextures(1, &m_c.materials);
    }
    define_1d(m_c.ramp, ramp, GL_LINEAR);
    define_1d(m_c.materials, materials, GL_NEAREST);
    if (!v.empty()) {
      m_gl.BindBuffer(GL_ARRAY_BUFFER, m_c.vbo);
      m_gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(v[0])), v.data(), GL_STREAM_DRAW);
    }
    m_gl.Finish();
    return gl_check(m_gl, "vertex and lookup texture upload");
  }

  Status targets(int w, int h) {
    if (m_c.width == w && m_c.height == h) return {};
    m_c.width = m_c.height = 0;
    if (!m_c.fbo) {
      m_gl.GenFramebuffers(1, &m_c.fbo);
      m_gl.GenTextures(5, m_c.tex);
    }
    define_target_texture(m_gl, m_c.tex[0], w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT);
    define_target_texture(m_gl, m_c.tex[1], w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT);
    define_target_texture(m_gl, m_c.tex[2], w, h, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
    define_target_texture(m_gl, m_c.tex[3], w, h, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
    define_target_texture(m_gl, m_c.tex[4], w, h, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    INKWELL_TRY(detail::attach_render_targets(m_gl, m_c.fbo, m_c.tex, 4, m_c.tex[4], w, h, kName));
    m_c.width = w, m_c.height = h;
    return {};
  }

  Status draw(GLuint program, const gbuffer::Camera& cam, const ToonPassParams& p, const Vec3& light,
              int ramp_size, int material_count, size_t vertex_count) {
    const GLfloat zero_f[4] = {0, 0, 0, 0};
    const GLuint zero_u[4] = {0, 0, 0, 0};
    const GLfloat far_depth = 0;  // reversed: near / z
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, m_c.fbo);
    m_gl.Viewport(0, 0, cam.width, cam.height);
    m_gl.Disable(GL_CULL_FACE);
    m_gl.Disable(GL_BLEND);
    m_gl.Disable(GL_SCISSOR_TEST);
    m_gl.Enable(GL_DEPTH_TEST);
    m_gl.DepthFunc(GL_GREATER);
    m_gl.DepthMask(GL_TRUE);
    m_gl.ClearBufferfv(GL_COLOR, 0, zero_f);
    m_gl.ClearBufferfv(GL_COLOR, 1, zero_f);
    m_gl.ClearBufferuiv(GL_COLOR, 2, zero_u);
    m_gl.ClearBufferuiv(GL_COLOR, 3, zero_u);
    m_gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
    if (vertex_count > 0) {
      m_gl.UseProgram(program);
      auto loc = [&](const char* n) { return m_gl.GetUniformLocation(program, n); };
      auto vec3 = [&](const char* n, float a, float b, float c) {
        const GLfloat v[3] = {a, b, c};
        m_gl.Uniform3fv(loc(n), 1, v);
      };
      auto rgb = [&](const char* n, const std::array<float, 3>& c) { vec3(n, c[0], c[1], c[2]); };
      const detail::Mat4 proj = detail::projection(cam);
      GLfloat pm[16], rot[9];
      for (int i = 0; i < 16; ++i) pm[i] = static_cast<GLfloat>(proj[i / 4][i % 4]);
      for (int i = 0; i < 9; ++i) rot[i] = static_cast<GLfloat>(cam.view[i / 3][i % 3]);
      m_gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, pm);
      m_gl.UniformMatrix3fv(loc("u_out_to_view"), 1, GL_TRUE, rot);
      m_gl.Uniform1f(loc("u_near"), static_cast<float>(cam.near_clip));
      const Vec3 lv = world_to_view(cam.view, light);
      vec3("u_light_world", float(light[0]), float(light[1]), float(light[2]));
      vec3("u_light_view", float(lv[0]), float(lv[1]), float(lv[2]));
      m_gl.Uniform1i(loc("u_materials"), 1);
      m_gl.Uniform1i(loc("u_material_count"), material_count);
      rgb("u_default_kd", p.default_base_color);
      m_gl.Uniform1i(loc("u_tones"), p.cel.tones);
      m_gl.Uniform1f(loc("u_dark_below"), p.cel.dark_below);
      m_gl.Uniform1f(loc("u_highlight_at"), p.cel.highlight_at);
      rgb("u_cel_light", p.cel.light);
      rgb("u_cel_dark", p.cel.dark);
      rgb("u_cel_highlight", p.cel.highlight);
      m_gl.Uniform1i(loc("u_ramp"), 0);
      m_gl.Uniform1f(loc("u_ramp_size"), static_cast<float>(ramp_size));
      m_gl.Uniform1i(loc("u_gooch_highlight"), p.gooch.highlight ? 1 : 0);
      m_gl.Uniform1f(loc("u_shininess"), p.gooch.shininess);
      m_gl.Uniform1f(loc("u_surface_angle"), p.surface_angle);
      rgb("u_silhouette", p.silhouette_color);
      // Units 0 and 1; a sampler object left bound by another pass would override the
      // textures' own filtering, so none is bound here.
      m_gl.ActiveTexture(GL_TEXTURE0);
      m_gl.BindTexture(GL_TEXTURE_1D, m_c.ramp);
      m_gl.BindSampler(0, 0);
      m_gl.ActiveTexture(GL_TEXTURE1);
      m_gl.BindTexture(GL_TEXTURE_1D, m_c.materials);
      m_gl.BindSampler(1, 0);
      m_gl.ActiveTexture(GL_TEXTURE0);
      m_gl.BindVertexArray(m_c.vao);
      m_gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertex_count));
    }
    m_gl.Finish();
    m_gl.Disable(GL_DEPTH_TEST);  // the context's default for the other passes
    return gl_check(m_gl, "draw");
  }

  Status read(int w, int h, Readback& r) {
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_c.fbo);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    r.color.resize(n * 4);
    r.surface.resize(n * 4);
    r.object.resize(n);
    r.material.resize(n);
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, r.color.data());
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
    m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, r.surface.data());
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT2);
    m_gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, r.object.data());
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT3);
    m_gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, r.material.data());
    return gl_check(m_gl, "glReadPixels");
  }

 private:
  void define_1d(GLuint tex, const std::vector<float>& rgba, GLint filter) {
    m_gl.BindTexture(GL_TEXTURE_1D, tex);
    m_gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
    m_gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
    m_gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    m_gl.TexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 0);  // one level: complete without mipmaps
    m_gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    m_gl.TexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, static_cast<GLsizei>(rgba.size() / 4), 0, GL_RGBA, GL_FLOAT,
                    rgba.data());
  }

  const GlApi& m_gl;
  detail::ToonPassCache& m_c;
};

// Readback -> colour plane and G-buffer (render_gbuffer's float32 decode: unpack_gbuffer,
// ids, then background and the NaN guard, which also clears the colour of such pixels).
Status decode(Readback& r, const gbuffer::Camera& cam, const ToonPassParams& p, ToonResult& res,
              size_t& non_finite) {
  const int w = cam.width, h = cam.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  filters::PackedGBuffer pk;
  pk.format = filters::GBufferFormat::Float32;
  pk.width = w;
  pk.height = h;
  pk.has_normal = pk.has_depth = true;
  pk.normal_space = gbuffer::NormalSpace::World;
  pk.range = {static_cast<float>(cam.near_clip), static_cast<float>(cam.far_clip)};
  pk.valid = Mask(w, h, 1);
  for (size_t i = 0; i < n; ++i) pk.valid.data[i] = r.object[i] != 0 ? 1 : 0;
  pk.texels_f32 = std::move(r.surface);
  gbuffer::GBuffer& gb = res.gbuffer;
  INKWELL_TRY(filters::unpack_gbuffer(pk, gb, filters::UnpackParams{}).with_context(kName));

  PlaneF& normal = gb.planes[gbuffer::kNormal];
  PlaneF& depth = gb.planes[gbuffer::kDepth];
  PlaneF object(w, h, 1), material(w, h, 1);
  res.color = PlaneF(w, h, 4);
  res.color.data = std::move(r.color);
  non_finite = 0;
  for (size_t i = 0; i < n; ++i) {
    float* c = &res.color.data[i * 4];
    if (gb.valid.data[i]) {
      const float* nv = &normal.data[i * 3];
      const bool ok = std::isfinite(nv[0]) && std::isfinite(nv[1]) && std::isfinite(nv[2]) &&
                      std::isfinite(depth.data[i]) && depth.data[i] > 0 && std::isfinite(c[0]) &&
                      std::isfinite(c[1]) && std::isfinite(c[2]);
      if (ok) {
        object.data[i] = static_cast<float>(r.object[i]);
        material.data[i] = static_cast<float>(r.material[i]);
        continue;
      }
      ++non_finite;
      gb.valid.data[i] = 0;
    }
    normal.data[i * 3] = normal.data[i * 3 + 1] = normal.data[i * 3 + 2] = 0;
    depth.data[i] = p.background_depth;
    c[0] = c[1] = c[2] = c[3] = 0;
  }
  gb.planes[gbuffer::kObjectId] = std::move(object);
  gb.planes[gbuffer::kMaterialId] = std::move(material);
  gb.normal_space = gbuffer::NormalSpace::World;
  gb.intrinsics = {cam.fx, cam.fy, cam.cx, cam.cy};
  return {};
}

void add_notes(const scene::Scene& s, const gbuffer::Camera& cam, const ToonPassParams& p,
               const detail::SceneVertices& sv, const std::string& light_note, size_t non_finite,
               int material_count, gbuffer::GBuffer& gb) {
  auto note = [&](const std::string& t) { gb.notes.push_back(std::string(kName) + ": " + t); };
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
  count(non_finite, "pixels had a non-finite normal, depth or colour and were made background");
  if (sv.vertices.empty()) note("the scene has no drawable triangles: every pixel is background");
}

}  // namespace

Status render_toon(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                   const ToonPassParams& p, ToonResult& out, ToonPassTimings* timings) {
  INKWELL_TRY(validate(p).with_context(kName));
  INKWELL_TRY(detail::check_target_size(ctx, camera, kName));
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));
  ToonPassTimings t;
  try {
    auto t0 = Clock::now();
    detail::SceneVertices sv;
    INKWELL_TRY(detail::build_scene_vertices(scene, camera, gbuffer::NormalSpace::World, true, sv).with_context(kName));
    if (sv.vertices.size() > static_cast<size_t>(INT_MAX)) {
      return Status::input_error(std::string(kName) + ": " + std::to_string(sv.vertices.size() / 3) +
                                 " triangles exceed one draw's limit of " + std::to_string(INT_MAX / 3));
    }
    std::string light_note;
    ToonResult res;
    res.light_world = detail::resolve_light(scene, camera, p.light, light_note);
    const std::vector<float> ramp = toon::gooch_ramp_texels(p.gooch);
    const std::vector<float> materials = material_table(scene, p);
    const int material_count = static_cast<int>(materials.size() / 4);
    t.upload_ms = ms_since(t0);
    INKWELL_TRY(ctx.make_current());
    Pass pass(ctx.api(), ctx.cache().toon);
    GLuint program = 0;
    INKWELL_TRY(pass.program(ctx.cache(), p.shading, program));
    t0 = Clock::now();
    INKWELL_TRY(pass.upload(sv.vertices, ramp, materials));
    t.upload_ms += ms_since(t0);
    t0 = Clock::now();
    INKWELL_TRY(pass.targets(camera.width, camera.height));
    INKWELL_TRY(pass.draw(program, camera, p, res.light_world, static_cast<int>(ramp.size() / 4), material_count,
                          sv.vertices.size()));
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    Readback r;
    INKWELL_TRY(pass.read(camera.width, camera.height, r));
    t.readback_ms = ms_since(t0);
    t0 = Clock::now();
    size_t non_finite = 0;
    INKWELL_TRY(decode(r, camera, p, res, non_finite));
    add_notes(scene, camera, p, sv, light_note, non_finite, material_count, res.gbuffer);
    t.decode_ms = ms_since(t0);
    t.triangles = sv.vertices.size() / 3;
    out = std::move(res);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "toon image", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

}  // namespace inkwell::gl
