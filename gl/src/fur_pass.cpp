// render_fur: fur_pass_geometry.cpp's vertex arrays drawn by fur.vert/fur.frag in the lecture's
// order (skin, shells, fins; fur_pass.h) into an RGBA32F colour target over a reversed float
// depth buffer, then, when asked, the same layers once more as an alpha-tested G-buffer.
#include "fur_pass_internal.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "reversed_depth.h"
#include "scene_light.h"

#include <inkwell/gl/fur_pass.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gl {

namespace {

using detail::define_target_texture;
using detail::GlApi;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_fur";

Status gl_check(const GlApi& gl, const char* step) { return detail::gl_check(gl, kName, step); }

std::vector<std::uint8_t> to_bytes(const std::vector<PlaneF>& levels) {
  std::vector<std::uint8_t> out;
  for (const PlaneF& l : levels) {
    for (float v : l.data) {
      const float c = std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f;
      out.push_back(static_cast<std::uint8_t>(std::lround(c * 255.f)));
    }
  }
  return out;
}

struct Textures {
  std::vector<PlaneF> shells;  // level 0 = skin
  PlaneF fin;
  std::vector<std::string> notes;
};

Status make_textures(const FurPassParams& p, Textures& t) {
  fur::Strands strands;
  INKWELL_TRY(fur::make_strands(p.strands, strands));
  if (p.shell_images.empty()) {
    INKWELL_TRY(fur::shell_stack(strands, p.shells, p.skin_tint, t.shells));
  } else {
    INKWELL_TRY(fur::load_shell_stack(p.shell_images, t.shells));
    t.notes.push_back(std::to_string(t.shells.size()) + " shell levels from image files; shells = " +
                      std::to_string(t.shells.size() - 1));
  }
  if (p.fins) INKWELL_TRY(fur::fin_texture(strands, p.fin_texture_height, t.fin));
  return {};
}

class Pass {
 public:
  Pass(const GlApi& gl, detail::FurPassCache& c) : m_gl(gl), m_c(c) {}

  Status programs(detail::PassCache& pc, bool gbuffer) {
    const std::string prelude = std::string(fur::fur_shading_glsl()) + "\n";
    INKWELL_TRY(detail::cached_program(m_gl, pc, "fur.color", "fur.vert", "fur.frag", prelude, m_color));
    if (gbuffer) {
      INKWELL_TRY(detail::cached_program(m_gl, pc, "fur.gbuffer", "fur.vert", "fur.frag",
                                         "#define INKWELL_FUR_GBUFFER 1\n" + prelude, m_gbuffer));
    }
    if (!m_c.base_vao) {
      make_array(m_c.base_vao, m_c.base_vbo);
      make_array(m_c.fin_vao, m_c.fin_vbo);
      m_gl.GenTextures(1, &m_c.shells);
      m_gl.GenTextures(1, &m_c.fin_texture);
    }
    return gl_check(m_gl, "program setup");
  }

  Status upload_textures(const Textures& t) {
    const int size = t.shells[0].width;
    const std::vector<std::uint8_t> bytes = to_bytes(t.shells);
    m_gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    m_gl.ActiveTexture(GL_TEXTURE0);
    m_gl.BindTexture(GL_TEXTURE_2D_ARRAY, m_c.shells);
    m_gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, size, size, static_cast<GLsizei>(t.shells.size()), 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, bytes.data());
    m_gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    m_gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    m_gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
    m_gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
    m_gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 1000);
    m_gl.GenerateMipmap(GL_TEXTURE_2D_ARRAY);
    if (!t.fin.data.empty()) {
      const std::vector<std::uint8_t> fin = to_bytes({t.fin});
      m_gl.BindTexture(GL_TEXTURE_2D, m_c.fin_texture);
      m_gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.fin.width, t.fin.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, fin.data());
      m_gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      m_gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      m_gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      m_gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      m_gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
      m_gl.GenerateMipmap(GL_TEXTURE_2D);
    }
    m_gl.Finish();
    return gl_check(m_gl, "texture upload");
  }

  Status upload_geometry(const detail::FurGeometry& g) {
    auto put = [&](GLuint vbo, const std::vector<detail::FurVertex>& v) {
      if (v.empty()) return;
      m_gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
      m_gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(v[0])), v.data(), GL_STREAM_DRAW);
    };
    put(m_c.base_vbo, g.base);
    put(m_c.fin_vbo, g.fins);
    m_gl.Finish();
    return gl_check(m_gl, "vertex upload");
  }

  Status targets(int w, int h, bool gbuffer) {
    if (m_c.width != w || m_c.height != h) {
      m_c.width = m_c.height = 0;
      if (!m_c.fbo) {
        m_gl.GenFramebuffers(1, &m_c.fbo);
        m_gl.GenTextures(2, m_c.tex);
      }
      define_target_texture(m_gl, m_c.tex[0], w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT);
      define_target_texture(m_gl, m_c.tex[1], w, h, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
      INKWELL_TRY(detail::attach_render_targets(m_gl, m_c.fbo, m_c.tex, 1, m_c.tex[1], w, h, kName));
      m_c.width = w, m_c.height = h;
    }
    if (gbuffer && (m_c.gbuffer_width != w || m_c.gbuffer_height != h)) {
      m_c.gbuffer_width = m_c.gbuffer_height = 0;
      if (!m_c.gbuffer_fbo) {
        m_gl.GenFramebuffers(1, &m_c.gbuffer_fbo);
        m_gl.GenTextures(4, m_c.gbuffer_tex);
      }
      define_target_texture(m_gl, m_c.gbuffer_tex[0], w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT);
      define_target_texture(m_gl, m_c.gbuffer_tex[1], w, h, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
      define_target_texture(m_gl, m_c.gbuffer_tex[2], w, h, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
      define_target_texture(m_gl, m_c.gbuffer_tex[3], w, h, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
      INKWELL_TRY(detail::attach_render_targets(m_gl, m_c.gbuffer_fbo, m_c.gbuffer_tex, 3, m_c.gbuffer_tex[3], w, h,
                                                kName));
      m_c.gbuffer_width = w, m_c.gbuffer_height = h;
    }
    return {};
  }

  struct Frame {
    GLfloat proj[16];
    GLfloat view_to_world[9];
    GLfloat light_view[3];
    GLsizei base = 0, fins = 0;
  };

  // The lecture's loop. g_buffer: the same layers, z-write on, no blending, alpha-tested.
  Status draw(const FurPassParams& p, int shells, const Frame& f, bool g_buffer, std::vector<FurDrawRecord>& log) {
    const GLuint prog = g_buffer ? m_gbuffer : m_color;
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, g_buffer ? m_c.gbuffer_fbo : m_c.fbo);
    m_gl.Viewport(0, 0, m_c.width, m_c.height);
    m_gl.Disable(GL_CULL_FACE);
    m_gl.Disable(GL_SCISSOR_TEST);
    m_gl.Disable(GL_POLYGON_OFFSET_FILL);
    m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    m_gl.DepthMask(GL_TRUE);
    const GLfloat zero[4] = {0, 0, 0, 0};
    const GLuint zero_id[4] = {0, 0, 0, 0};
    const GLfloat far_depth = 0;  // reversed
    m_gl.ClearBufferfv(GL_COLOR, 0, zero);
    if (g_buffer) {
      m_gl.ClearBufferuiv(GL_COLOR, 1, zero_id);
      m_gl.ClearBufferuiv(GL_COLOR, 2, zero_id);
    }
    m_gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
    m_gl.Enable(GL_DEPTH_TEST);
    m_gl.DepthFunc(GL_GREATER);
    m_gl.UseProgram(prog);
    auto loc = [&](const char* n) { return m_gl.GetUniformLocation(prog, n); };
    m_gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, f.proj);
    m_gl.UniformMatrix3fv(loc("u_view_to_world"), 1, GL_TRUE, f.view_to_world);
    m_gl.Uniform3fv(loc("u_light_view"), 1, f.light_view);
    m_gl.Uniform4f(loc("u_lighting"), p.lighting.kd, p.lighting.pd, p.lighting.ks, p.lighting.ps);
    m_gl.Uniform3fv(loc("u_fur_color"), 1, p.fur_color.data());
    m_gl.Uniform1f(loc("u_length"), p.length);
    m_gl.Uniform1f(loc("u_shadow_min"), p.shadow_min);
    m_gl.Uniform1f(loc("u_gbuffer_alpha"), p.gbuffer_alpha);
    m_gl.Uniform1i(loc("u_shells"), 0);
    m_gl.Uniform1i(loc("u_fin_texture"), 1);
    m_gl.ActiveTexture(GL_TEXTURE0);
    m_gl.BindTexture(GL_TEXTURE_2D_ARRAY, m_c.shells);
    m_gl.BindSampler(0, 0);
    m_gl.ActiveTexture(GL_TEXTURE1);
    m_gl.BindTexture(GL_TEXTURE_2D, m_c.fin_texture);
    m_gl.BindSampler(1, 0);
    m_gl.ActiveTexture(GL_TEXTURE0);
    const char* tag = g_buffer ? "gbuffer" : nullptr;
    // 1. Skin: level 0, blending off, z-test on, z-write on.
    m_gl.Disable(GL_BLEND);
    if (!g_buffer && !p.skin) m_gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // depth only
    layer(loc, 0, 0, 0.f, 0.f);
    record(tag ? tag : "skin", 0, f.base, log);
    m_gl.BindVertexArray(m_c.base_vao);
    if (f.base > 0) m_gl.DrawArrays(GL_TRIANGLES, 0, f.base);
    m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // 2. Shells: blending on, z-test on, z-write off (the G-buffer keeps z-write, no blending).
    if (!g_buffer) {
      m_gl.Enable(GL_BLEND);
      m_gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over
      m_gl.DepthMask(GL_FALSE);
    }
    for (int i = 1; i <= shells; ++i) {
      const float h = static_cast<float>(i) / static_cast<float>(shells);
      layer(loc, 1, i, p.length * h, p.length * h);
      record(tag ? tag : "shell", i, f.base, log);
      if (f.base > 0) m_gl.DrawArrays(GL_TRIANGLES, 0, f.base);
    }
    // 3. Fins after all shells: same state.
    if (f.fins > 0) {
      m_gl.Uniform1i(loc("u_mode"), 2);
      m_gl.Uniform1i(loc("u_fin"), 1);
      m_gl.Uniform1f(loc("u_offset"), p.length);
      record(tag ? tag : "fin", 0, f.fins, log);
      m_gl.BindVertexArray(m_c.fin_vao);
      m_gl.DrawArrays(GL_TRIANGLES, 0, f.fins);
    }
    m_gl.Finish();
    m_gl.Disable(GL_BLEND);
    m_gl.BlendFunc(GL_ONE, GL_ZERO);
    m_gl.DepthMask(GL_TRUE);
    m_gl.Disable(GL_DEPTH_TEST);  // the context's default for the other passes
    return gl_check(m_gl, g_buffer ? "G-buffer draw" : "draw");
  }

  Status read_color(int w, int h, std::vector<float>& rgba) {
    rgba.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_c.fbo);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
    return gl_check(m_gl, "glReadPixels (colour)");
  }

  Status read_gbuffer(int w, int h, std::vector<float>& surface, std::vector<std::uint32_t>& object,
                      std::vector<std::uint32_t>& material) {
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    surface.resize(n * 4);
    object.resize(n);
    material.resize(n);
    m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_c.gbuffer_fbo);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, surface.data());
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
    m_gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, object.data());
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT2);
    m_gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, material.data());
    return gl_check(m_gl, "glReadPixels (G-buffer)");
  }

 private:
  template <class Loc>
  void layer(const Loc& loc, int mode, int level, float offset, float height) {
    m_gl.Uniform1i(loc("u_mode"), mode);
    m_gl.Uniform1i(loc("u_fin"), 0);
    m_gl.Uniform1f(loc("u_layer"), static_cast<float>(level));
    m_gl.Uniform1f(loc("u_offset"), offset);
    m_gl.Uniform1f(loc("u_height"), height);
  }

  // What GL itself reports, not what this code meant to set.
  void record(const char* what, int level, GLsizei vertices, std::vector<FurDrawRecord>& log) {
    FurDrawRecord r;
    r.what = what;
    r.level = level;
    r.blend = m_gl.IsEnabled(GL_BLEND) == GL_TRUE;
    r.depth_test = m_gl.IsEnabled(GL_DEPTH_TEST) == GL_TRUE;
    GLboolean mask = GL_FALSE;
    m_gl.GetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    r.depth_write = mask == GL_TRUE;
    r.vertices = vertices;
    log.push_back(std::move(r));
  }

  void make_array(GLuint& vao, GLuint& vbo) {
    m_gl.GenVertexArrays(1, &vao);
    m_gl.GenBuffers(1, &vbo);
    m_gl.BindVertexArray(vao);
    m_gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    const GLsizei s = sizeof(detail::FurVertex);
    using V = detail::FurVertex;
    m_gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, s, reinterpret_cast<const void*>(offsetof(V, position)));
    m_gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, s, reinterpret_cast<const void*>(offsetof(V, normal)));
    m_gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, s, reinterpret_cast<const void*>(offsetof(V, uv)));
    m_gl.VertexAttribIPointer(3, 2, GL_UNSIGNED_INT, s, reinterpret_cast<const void*>(offsetof(V, ids)));
    for (GLuint a = 0; a < 4; ++a) m_gl.EnableVertexAttribArray(a);
  }

  const GlApi& m_gl;
  detail::FurPassCache& m_c;
  GLuint m_color = 0, m_gbuffer = 0;
};

// The G-buffer planes from the alpha-tested draw (depth > 0 marks a hit).
void decode_gbuffer(const std::vector<float>& surface, const std::vector<std::uint32_t>& object,
                    const std::vector<std::uint32_t>& material, const gbuffer::Camera& cam,
                    const FurPassParams& p, gbuffer::GBuffer& gb) {
  const int w = cam.width, h = cam.height;
  PlaneF normal(w, h, 3), depth(w, h, 1), obj(w, h, 1), mat(w, h, 1);
  Mask valid(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // detail::projection puts image row 0 on GL's first row: no flip here.
      const size_t src = static_cast<size_t>(y) * w + x, dst = src;
      const float* s = &surface[src * 4];
      const bool hit = s[3] > 0 && std::isfinite(s[0] + s[1] + s[2] + s[3]);
      depth.data[dst] = hit ? s[3] : p.background_depth;
      for (int c = 0; c < 3; ++c) normal.data[dst * 3 + c] = hit ? s[c] : 0.f;
      obj.data[dst] = hit ? static_cast<float>(object[src]) : 0.f;
      mat.data[dst] = hit ? static_cast<float>(material[src]) : 0.f;
      valid.data[dst] = hit ? 1 : 0;
    }
  }
  gb = gbuffer::GBuffer{};
  gb.width = w, gb.height = h;
  gb.planes[gbuffer::kNormal] = std::move(normal);
  gb.planes[gbuffer::kDepth] = std::move(depth);
  gb.planes[gbuffer::kObjectId] = std::move(obj);
  gb.planes[gbuffer::kMaterialId] = std::move(mat);
  gb.valid = std::move(valid);
  gb.normal_space = gbuffer::NormalSpace::World;
  gb.intrinsics = {cam.fx, cam.fy, cam.cx, cam.cy};
}

}  // namespace

Status render_fur(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera, const FurPassParams& p,
                  FurResult& out, FurTimings* timings) {
  INKWELL_TRY(validate(p).with_context(kName));
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));
  INKWELL_TRY(detail::check_target_size(ctx, camera, kName));
  FurTimings t;
  try {
    auto t0 = Clock::now();
    Textures tex;
    INKWELL_TRY(make_textures(p, tex).with_context(kName));
    const int shells = static_cast<int>(tex.shells.size()) - 1;
    const double tex_ms = ms_since(t0);
    t0 = Clock::now();
    detail::FurGeometry g;
    INKWELL_TRY(detail::build_fur_geometry(scene, camera, p.fins, p.texture_scale, g).with_context(kName));
    if (g.base.size() > static_cast<size_t>(INT_MAX) || g.fins.size() > static_cast<size_t>(INT_MAX))
      return Status::input_error(std::string(kName) + ": " + std::to_string(g.base.size() / 3) + " triangles exceed one draw");
    std::string light_note;
    const detail::Dir3 light = detail::resolve_light(scene, camera, p.light, light_note);
    const detail::Dir3 lv = detail::world_to_view(camera.view, light);
    Pass::Frame f;
    // Shells come up to `length` toward the camera: the near plane must stay in front of them.
    detail::reversed_projection(camera, detail::depth_near(camera, g.min_depth - 1.01 * p.length), f.proj);
    for (int i = 0; i < 3; ++i) {
      f.light_view[i] = static_cast<GLfloat>(lv[i]);
      for (int j = 0; j < 3; ++j) f.view_to_world[i * 3 + j] = static_cast<GLfloat>(camera.view[j][i]);
    }
    f.base = static_cast<GLsizei>(g.base.size());
    f.fins = static_cast<GLsizei>(g.fins.size());
    const double geo_ms = ms_since(t0);

    INKWELL_TRY(ctx.make_current());
    Pass pass(ctx.api(), ctx.cache().fur);
    INKWELL_TRY(pass.programs(ctx.cache(), p.gbuffer));
    t0 = Clock::now();
    INKWELL_TRY(pass.upload_textures(tex));
    t.textures_ms = tex_ms + ms_since(t0);
    t0 = Clock::now();
    INKWELL_TRY(pass.upload_geometry(g));
    t.prepare_ms = geo_ms + ms_since(t0);
    t0 = Clock::now();
    FurResult res;
    INKWELL_TRY(pass.targets(camera.width, camera.height, p.gbuffer));
    INKWELL_TRY(pass.draw(p, shells, f, false, res.draws));
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    std::vector<float> rgba;
    INKWELL_TRY(pass.read_color(camera.width, camera.height, rgba));
    const int w = camera.width, h = camera.height;
    res.color = PlaneF(w, h, 4);
    res.coverage = PlaneF(w, h, 1);
    for (int y = 0; y < h; ++y) {
      const float* src = &rgba[static_cast<size_t>(y) * w * 4];  // row 0 on top already
      float* dst = &res.color.data[static_cast<size_t>(y) * w * 4];
      for (int i = 0; i < w * 4; ++i) dst[i] = std::isfinite(src[i]) ? src[i] : 0.f;
      for (int x = 0; x < w; ++x) res.coverage.data[static_cast<size_t>(y) * w + x] = std::clamp(dst[x * 4 + 3], 0.f, 1.f);
    }
    t.readback_ms = ms_since(t0);
    if (p.gbuffer) {
      t0 = Clock::now();
      INKWELL_TRY(pass.draw(p, shells, f, true, res.draws));
      std::vector<float> surface;
      std::vector<std::uint32_t> object, material;
      INKWELL_TRY(pass.read_gbuffer(w, h, surface, object, material));
      decode_gbuffer(surface, object, material, camera, p, res.gbuffer);
      t.gbuffer_ms = ms_since(t0);
    }
    res.fin_edges = g.fin_edges;
    res.notes = std::move(tex.notes);
    for (auto& n : g.notes) res.notes.push_back(std::move(n));
    res.notes.push_back(std::string(kName) + ": " + std::to_string(shells) + " shells, " +
                        (p.fins ? std::to_string(g.fin_edges) + " fins" : std::string("fins off")) + ", length " +
                        std::to_string(p.length) + "; " + light_note);
    if (p.fins && g.fin_edges == 0) res.notes.push_back(std::string(kName) + ": the scene has no edges: no fins");
    if (p.gbuffer) res.gbuffer.notes = res.notes;
    t.triangles = g.base.size() / 3;
    out = std::move(res);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "fur image", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

}  // namespace inkwell::gl
