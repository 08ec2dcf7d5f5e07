// render_gbuffer: one draw of the flattened scene into a framebuffer of 2-3 colour targets and a
// float depth buffer, read back and decoded through filters::unpack_gbuffer (the one decoder of
// the packed formats). The CPU side (view-space corners, projection) is gbuffer_pass_upload.cpp.
#include "gbuffer_pass_internal.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "shaders.h"

#include <inkwell/gl/gbuffer_pass.h>

#include <chrono>
#include <cfloat>
#include <climits>
#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gl {

namespace {

using detail::define_target_texture;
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

Status gl_check(const GlApi& gl, const char* step) { return detail::gl_check(gl, kName, step); }

struct SurfaceFormat {
  GLint internal;
  GLenum type;
};

SurfaceFormat surface_format(GBufferFormat f) {
  switch (f) {
    case GBufferFormat::Rgba16: return {GL_RGBA16, GL_UNSIGNED_SHORT};
    case GBufferFormat::Rgba8: return {GL_RGBA8, GL_UNSIGNED_BYTE};
    case GBufferFormat::Float32: break;
  }
  return {GL_RGBA32F, GL_FLOAT};
}

// What glReadPixels returned, per target.
struct Readback {
  std::vector<float> surface_f32;          // float32
  std::vector<std::uint16_t> surface_u16;  // rgba16 (and rgba8, widened)
  std::vector<std::uint8_t> surface_u8;    // rgba8
  std::vector<std::uint32_t> object, material;
  std::vector<std::uint8_t> coverage;      // ids off
};

class Pass {
 public:
  Pass(const GlApi& gl, detail::GBufferPassCache& cache) : m_gl(gl), m_c(cache) {}

  // Builds the program variant on its first use on this context.
  Status program(detail::PassCache& pc, bool ids, GLuint& out) {
    INKWELL_TRY(detail::cached_program(m_gl, pc, ids ? "gbuffer" : "gbuffer.coverage", "gbuffer.vert", "gbuffer.frag",
                                       ids ? "#define INKWELL_IDS 1\n" : "", out));
    detail::make_scene_vertex_array(m_gl, m_c.vao, m_c.vbo);
    return gl_check(m_gl, "program setup");
  }

  Status upload(const std::vector<detail::GBufferVertex>& v) {
    if (v.empty()) return {};
    m_gl.BindBuffer(GL_ARRAY_BUFFER, m_c.vbo);
    m_gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(v[0])), v.data(), GL_STREAM_DRAW);
    m_gl.Finish();
    return gl_check(m_gl, "vertex upload");
  }

  // (Re)defines the targets when the size, format or ids setting changed.
  Status targets(int w, int h, GBufferFormat f, bool ids) {
    if (m_c.width == w && m_c.height == h && m_c.format == static_cast<int>(f) && m_c.ids == ids) return {};
    m_c.width = m_c.height = 0;  // until every target is defined and the framebuffer complete
    if (!m_c.fbo) {
      m_gl.GenFramebuffers(1, &m_c.fbo);
      m_gl.GenTextures(4, m_c.tex);
    }
    const SurfaceFormat sf = surface_format(f);
    define_target_texture(m_gl, m_c.tex[0], w, h, sf.internal, GL_RGBA, sf.type);
    if (ids) {
      define_target_texture(m_gl, m_c.tex[1], w, h, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
      define_target_texture(m_gl, m_c.tex[2], w, h, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
    } else {
      define_target_texture(m_gl, m_c.tex[1], w, h, GL_R8, GL_RED, GL_UNSIGNED_BYTE);
    }
    define_target_texture(m_gl, m_c.tex[3], w, h, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, m_c.fbo);
    m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_c.tex[0], 0);
    m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, m_c.tex[1], 0);
    m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, ids ? m_c.tex[2] : 0, 0);
    m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m_c.tex[3], 0);
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    m_gl.DrawBuffers(ids ? 3 : 2, buffers);
    INKWELL_TRY(detail::check_target_allocation(m_gl, kName, w, h));
    const GLenum s = m_gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (s != GL_FRAMEBUFFER_COMPLETE) {
      std::ostringstream msg;
      msg << kName << ": " << filters::to_string(f) << (ids ? " + ids" : "") << " framebuffer incomplete (status 0x"
          << std::hex << s << ")";
      return Status::internal_error(msg.str());
    }
    m_c.width = w, m_c.height = h, m_c.format = static_cast<int>(f), m_c.ids = ids;
    return {};
  }

  Status draw(GLuint program, const gbuffer::Camera& cam, const GBufferPassParams& p, size_t vertex_count) {
    const GLfloat zero_f[4] = {0, 0, 0, 0};
    const GLuint zero_u[4] = {0, 0, 0, 0};
    const GLfloat far_depth = 0;  // reversed: near / z, nothing is farther than 0
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, m_c.fbo);
    m_gl.Viewport(0, 0, cam.width, cam.height);
    m_gl.Disable(GL_CULL_FACE);  // winding must not matter
    m_gl.Disable(GL_BLEND);
    m_gl.Disable(GL_SCISSOR_TEST);  // GL defaults, set anyway: the clear and the draw cover every pixel
    m_gl.Enable(GL_DEPTH_TEST);
    m_gl.DepthFunc(GL_GREATER);
    m_gl.DepthMask(GL_TRUE);
    m_gl.ClearBufferfv(GL_COLOR, 0, zero_f);
    if (p.ids) {
      m_gl.ClearBufferuiv(GL_COLOR, 1, zero_u);
      m_gl.ClearBufferuiv(GL_COLOR, 2, zero_u);
    } else {
      m_gl.ClearBufferfv(GL_COLOR, 1, zero_f);
    }
    m_gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
    if (vertex_count > 0) {
      m_gl.UseProgram(program);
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
      const double inv_near = 1.0 / near_f, inv_far = 1.0 / far_f;
      m_gl.UniformMatrix4fv(m_gl.GetUniformLocation(program, "u_projection"), 1, GL_TRUE, pm);
      m_gl.UniformMatrix3fv(m_gl.GetUniformLocation(program, "u_out_to_view"), 1, GL_TRUE, rot);
      m_gl.Uniform1f(m_gl.GetUniformLocation(program, "u_near"), near_f);
      m_gl.Uniform1i(m_gl.GetUniformLocation(program, "u_packed"), p.format == GBufferFormat::Float32 ? 0 : 1);
      m_gl.Uniform1f(m_gl.GetUniformLocation(program, "u_inv_far"), static_cast<float>(inv_far));
      m_gl.Uniform1f(m_gl.GetUniformLocation(program, "u_inv_span"), static_cast<float>(1.0 / (inv_near - inv_far)));
      m_gl.BindVertexArray(m_c.vao);
      m_gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertex_count));
    }
    m_gl.Finish();
    m_gl.Disable(GL_DEPTH_TEST);  // the context's default for the other passes
    return gl_check(m_gl, "draw");
  }

  Status read(int w, int h, const GBufferPassParams& p, Readback& r) {
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_c.fbo);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    switch (p.format) {
      case GBufferFormat::Float32:
        r.surface_f32.resize(n * 4);
        m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, r.surface_f32.data());
        break;
      case GBufferFormat::Rgba16:
        r.surface_u16.resize(n * 4);
        m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_SHORT, r.surface_u16.data());
        break;
      case GBufferFormat::Rgba8:
        r.surface_u8.resize(n * 4);
        m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, r.surface_u8.data());
        break;
    }
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
    if (p.ids) {
      r.object.resize(n);
      r.material.resize(n);
      m_gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, r.object.data());
      m_gl.ReadBuffer(GL_COLOR_ATTACHMENT2);
      m_gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, r.material.data());
    } else {
      r.coverage.resize(n);
      m_gl.ReadPixels(0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, r.coverage.data());
    }
    return gl_check(m_gl, "glReadPixels");
  }

 private:
  const GlApi& m_gl;
  detail::GBufferPassCache& m_c;
};

// Readback -> GBuffer: unpack_gbuffer for normal and depth, then ids, background and NaN guard.
Status decode(Readback& r, const gbuffer::Camera& cam, const GBufferPassParams& p, gbuffer::GBuffer& gb,
              size_t& non_finite) {
  const int w = cam.width, h = cam.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  filters::PackedGBuffer pk;
  pk.format = p.format;
  pk.width = w;
  pk.height = h;
  pk.has_normal = pk.has_depth = true;
  pk.normal_space = p.normals;
  pk.range = {static_cast<float>(cam.near_clip), static_cast<float>(cam.far_clip)};
  pk.valid = Mask(w, h, 1);
  for (size_t i = 0; i < n; ++i) pk.valid.data[i] = (p.ids ? r.object[i] != 0 : r.coverage[i] != 0) ? 1 : 0;
  if (p.format == GBufferFormat::Float32) pk.texels_f32 = std::move(r.surface_f32);
  else if (p.format == GBufferFormat::Rgba16) pk.texels = std::move(r.surface_u16);
  else pk.texels.assign(r.surface_u8.begin(), r.surface_u8.end());
  filters::UnpackParams u;
  u.renormalize = p.renormalize;
  INKWELL_TRY(filters::unpack_gbuffer(pk, gb, u).with_context(kName));

  PlaneF& normal = gb.planes[gbuffer::kNormal];
  PlaneF& depth = gb.planes[gbuffer::kDepth];
  PlaneF object, material;
  if (p.ids) object = PlaneF(w, h, 1), material = PlaneF(w, h, 1);
  non_finite = 0;
  for (size_t i = 0; i < n; ++i) {
    if (gb.valid.data[i]) {
      float* nv = &normal.data[i * 3];
      const bool ok = std::isfinite(nv[0]) && std::isfinite(nv[1]) && std::isfinite(nv[2]) &&
                      std::isfinite(depth.data[i]) && depth.data[i] > 0;
      if (ok) {
        if (p.ids) object.data[i] = static_cast<float>(r.object[i]), material.data[i] = static_cast<float>(r.material[i]);
        continue;
      }
      ++non_finite;
      gb.valid.data[i] = 0;
    }
    normal.data[i * 3] = normal.data[i * 3 + 1] = normal.data[i * 3 + 2] = 0;
    depth.data[i] = p.background_depth;
  }
  if (p.ids) {
    gb.planes[gbuffer::kObjectId] = std::move(object);
    gb.planes[gbuffer::kMaterialId] = std::move(material);
  }
  gb.normal_space = p.normals;
  gb.intrinsics = {cam.fx, cam.fy, cam.cx, cam.cy};
  return {};
}

void add_notes(const gbuffer::Camera& cam, const GBufferPassParams& p, const detail::SceneVertices& sv,
               size_t non_finite, gbuffer::GBuffer& gb) {
  std::vector<std::string>& notes = gb.notes;
  notes.push_back(std::string(kName) + ": depth = planar view depth (-z in camera space, scene units) at pixel "
                  "centres, from the interpolated view-space z in float; background depth " +
                  num(p.background_depth) + "; clip near " + num(cam.near_clip) + ", far " + num(cam.far_clip));
  if (p.format == GBufferFormat::Float32) {
    notes.push_back(std::string(kName) + ": format float32 (RGBA32F: normal xyz, depth)");
  } else {
    const int bits = filters::gbuffer_format_bits(p.format);
    notes.push_back(std::string(kName) + ": format " + filters::to_string(p.format) + " (" + std::to_string(bits) +
                    "-bit unorm: normal codes round((n+1)/2*N), alpha = 1/z linear over [" + num(cam.near_clip) +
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
  count(non_finite, "pixels had a non-finite normal or depth and were made background");
  if (sv.vertices.empty()) {
    notes.push_back(std::string(kName) + ": the scene has no drawable triangles: every pixel is background");
  } else {
    bool any = false;
    for (std::uint8_t v : gb.valid.data) any = any || v;
    if (!any) notes.push_back(std::string(kName) + ": no triangle covers a pixel centre: every pixel is background");
  }
}

}  // namespace

Status validate(const GBufferPassParams& p) {
  if (filters::gbuffer_format_bits(p.format) == 0) {
    return Status::usage_error("GBufferPassParams.format = " + std::to_string(static_cast<int>(p.format)) +
                               " is not one of float32, rgba16, rgba8");
  }
  if (p.normals != gbuffer::NormalSpace::World && p.normals != gbuffer::NormalSpace::View) {
    return Status::usage_error(std::string("GBufferPassParams.normals = ") + gbuffer::to_string(p.normals) +
                               " must be world or view");
  }
  if (!(p.background_depth > 0 && p.background_depth <= FLT_MAX)) {
    return Status::usage_error("GBufferPassParams.background_depth = " + num(p.background_depth) +
                               " must be in (0, FLT_MAX] scene units");
  }
  return {};
}

Status render_gbuffer(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                      const GBufferPassParams& p, gbuffer::GBuffer& out, GBufferPassTimings* timings) {
  INKWELL_TRY(validate(p).with_context(kName));
  // The GL limit first: it is the environment's (Input), and on llvmpipe it equals
  // the camera's own 16384 bound, which gbuffer::validate would report as a Usage error.
  INKWELL_TRY(detail::check_target_size(ctx, camera, kName));
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));  // rigid view, clip range, intrinsics
  GBufferPassTimings t;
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
    Pass pass(ctx.api(), ctx.cache().gbuffer);
    GLuint program = 0;
    INKWELL_TRY(pass.program(ctx.cache(), p.ids, program));
    t0 = Clock::now();
    INKWELL_TRY(pass.upload(sv.vertices));
    t.upload_ms += ms_since(t0);
    t0 = Clock::now();
    INKWELL_TRY(pass.targets(camera.width, camera.height, p.format, p.ids));
    INKWELL_TRY(pass.draw(program, camera, p, sv.vertices.size()));
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    Readback r;
    INKWELL_TRY(pass.read(camera.width, camera.height, p, r));
    t.readback_ms = ms_since(t0);
    t0 = Clock::now();
    gbuffer::GBuffer gb;
    size_t non_finite = 0;
    INKWELL_TRY(decode(r, camera, p, gb, non_finite));
    add_notes(camera, p, sv, non_finite, gb);
    t.decode_ms = ms_since(t0);
    t.triangles = sv.vertices.size() / 3;
    out = std::move(gb);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "G-buffer", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

}  // namespace inkwell::gl
