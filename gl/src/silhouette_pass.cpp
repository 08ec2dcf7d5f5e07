// render_silhouettes: silhouette_pass_geometry.cpp's vertex arrays drawn by sil_faces.* (depth
// pre-pass, biased back faces, pushed shell, the edge-expansion hull) and sil_edges.* (explicit
// edges, expanded in a geometry shader) into one RGBA8 target (r = silhouettes + borders,
// g = creases) over a reversed float depth buffer. SurfaceAngle and ImageSpace go to
// silhouette_pass_image.cpp.
#include "gl_api.h"
#include "gl_objects.h"
#include "gbuffer_pass_internal.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "reversed_depth.h"
#include "silhouette_pass_internal.h"

#include <inkwell/gl/silhouette_pass.h>

#include <chrono>
#include <climits>
#include <cstddef>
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

constexpr const char* kName = "render_silhouettes";

Status gl_check(const GlApi& gl, const char* step) { return detail::gl_check(gl, kName, step); }

using detail::depth_near;
using detail::reversed_projection;

class Pass {
 public:
  Pass(const GlApi& gl, detail::SilhouettePassCache& c) : m_gl(gl), m_c(c) {}

  Status programs(detail::PassCache& pc, bool edges) {
    INKWELL_TRY(detail::cached_program(m_gl, pc, "sil.faces", "sil_faces.vert", "sil_faces.frag", "", m_faces));
    if (edges) {
      INKWELL_TRY(detail::cached_program(m_gl, pc, "sil.edges", "sil_edges.vert", "sil_edges.geom", "sil_edges.frag",
                                         "", m_edges));
    }
    if (!m_c.tri_vao) make_arrays();
    return gl_check(m_gl, "program setup");
  }

  Status upload(const detail::SilGeometry& g) {
    auto put = [&](GLuint vbo, const void* data, size_t bytes) {
      if (!bytes) return;
      m_gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
      m_gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
    };
    put(m_c.tri_vbo, g.triangles.data(), g.triangles.size() * sizeof(g.triangles[0]));
    put(m_c.edge_vbo, g.edges.data(), g.edges.size() * sizeof(g.edges[0]));
    m_gl.Finish();
    return gl_check(m_gl, "vertex upload");
  }

  Status targets(int w, int h) {
    if (m_c.width == w && m_c.height == h) return {};
    m_c.width = m_c.height = 0;
    if (!m_c.fbo) {
      m_gl.GenFramebuffers(1, &m_c.fbo);
      m_gl.GenTextures(2, m_c.tex);
    }
    define_target_texture(m_gl, m_c.tex[0], w, h, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    define_target_texture(m_gl, m_c.tex[1], w, h, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    INKWELL_TRY(detail::attach_render_targets(m_gl, m_c.fbo, m_c.tex, 1, m_c.tex[1], w, h, kName));
    m_c.width = w, m_c.height = h;
    return {};
  }

  Status draw(const gbuffer::Camera& cam, const SilhouetteParams& p, const detail::SilGeometry& g, double n) {
    const GLfloat zero[4] = {0, 0, 0, 0};
    const GLfloat far_depth = 0;  // reversed
    GLfloat proj[16];
    reversed_projection(cam, n, proj);
    m_gl.BindFramebuffer(GL_FRAMEBUFFER, m_c.fbo);
    m_gl.Viewport(0, 0, cam.width, cam.height);
    m_gl.Disable(GL_CULL_FACE);
    m_gl.Disable(GL_SCISSOR_TEST);
    m_gl.Disable(GL_BLEND);
    m_gl.Enable(GL_DEPTH_TEST);
    m_gl.DepthFunc(GL_GREATER);
    m_gl.DepthMask(GL_TRUE);
    m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    m_gl.ClearBufferfv(GL_COLOR, 0, zero);
    m_gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
    const GLsizei tri = static_cast<GLsizei>(g.scene_corners);
    const GLsizei hull = static_cast<GLsizei>(g.triangles.size() - g.scene_corners);
    const GLsizei edges = static_cast<GLsizei>(g.edges.size());
    const float push = p.method == SilhouetteMethod::Shell ? static_cast<float>(p.width_px / cam.fy) : 0.f;
    // 1. Depth of the surfaces the lines must not cross: every face for explicit edges, the
    //    front faces for 2a/2b (the back faces are the ink).
    const bool explicit_edges = p.method == SilhouetteMethod::ExplicitEdges;
    m_gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    if (explicit_edges) {
      // Slope offset away from the camera (negative: reversed depth): a quad w/2 px wide lying on
      // a sloped face is not hidden by that face within its width.
      m_gl.Enable(GL_POLYGON_OFFSET_FILL);
      m_gl.PolygonOffset(-(0.5f * p.width_px + 1.f), 0.f);
    }
    faces(proj, explicit_edges ? 0 : 1, 0.f, 0, tri);
    m_gl.Disable(GL_POLYGON_OFFSET_FILL);
    m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    m_gl.DepthMask(GL_FALSE);  // ink never hides ink
    // 2. The ink.
    if (explicit_edges) {
      if (edges > 0) {
        m_gl.Enable(GL_BLEND);
        m_gl.BlendFunc(GL_ONE, GL_ONE);
        m_gl.UseProgram(m_edges);
        auto loc = [&](const char* name) { return m_gl.GetUniformLocation(m_edges, name); };
        m_gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, proj);
        const GLfloat vp[2] = {static_cast<GLfloat>(cam.width), static_cast<GLfloat>(cam.height)};
        m_gl.Uniform2fv(loc("u_viewport"), 1, vp);
        m_gl.Uniform1f(loc("u_half_width"), 0.5f * p.width_px);
        m_gl.Uniform1f(loc("u_near"), static_cast<float>(n));
        m_gl.Uniform1f(loc("u_bias"), p.line_depth_bias);
        m_gl.Uniform1i(loc("u_creases"), p.creases ? 1 : 0);
        m_gl.BindVertexArray(m_c.edge_vao);
        m_gl.DrawArrays(GL_LINES, 0, edges);
        m_gl.Disable(GL_BLEND);
        m_gl.BlendFunc(GL_ONE, GL_ZERO);
      }
    } else {
      if (p.method == SilhouetteMethod::BackfaceBias) {
        m_gl.Enable(GL_POLYGON_OFFSET_FILL);
        m_gl.PolygonOffset(p.offset_factor, p.offset_units);  // toward the camera: positive, reversed depth
      }
      if (p.method == SilhouetteMethod::EdgeExpansion)
        faces(proj, 2, 0.f, tri, hull);  // the hull, moved on the CPU
      else
        faces(proj, 2, push, 0, tri);
      m_gl.Disable(GL_POLYGON_OFFSET_FILL);
    }
    m_gl.Finish();
    m_gl.DepthMask(GL_TRUE);
    m_gl.PolygonOffset(0.f, 0.f);
    m_gl.Disable(GL_DEPTH_TEST);  // the context's default for the other passes
    return gl_check(m_gl, "draw");
  }

  Status read(int w, int h, std::vector<std::uint8_t>& rgba) {
    rgba.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    m_gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_c.fbo);
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    m_gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    m_gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return gl_check(m_gl, "glReadPixels");
  }

 private:
  void faces(const GLfloat proj[16], int keep, float push, GLsizei first, GLsizei count) {
    if (count <= 0) return;
    m_gl.UseProgram(m_faces);
    m_gl.UniformMatrix4fv(m_gl.GetUniformLocation(m_faces, "u_projection"), 1, GL_TRUE, proj);
    m_gl.Uniform1i(m_gl.GetUniformLocation(m_faces, "u_keep"), keep);
    m_gl.Uniform1f(m_gl.GetUniformLocation(m_faces, "u_push_per_depth"), push);
    m_gl.BindVertexArray(m_c.tri_vao);
    m_gl.DrawArrays(GL_TRIANGLES, first, count);
  }

  void make_arrays() {
    m_gl.GenVertexArrays(1, &m_c.tri_vao);
    m_gl.GenBuffers(1, &m_c.tri_vbo);
    m_gl.BindVertexArray(m_c.tri_vao);
    m_gl.BindBuffer(GL_ARRAY_BUFFER, m_c.tri_vbo);
    const GLsizei ts = sizeof(detail::SilTriVertex);
    m_gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, ts, reinterpret_cast<const void*>(offsetof(detail::SilTriVertex, position)));
    m_gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, ts, reinterpret_cast<const void*>(offsetof(detail::SilTriVertex, push)));
    for (GLuint a = 0; a < 2; ++a) m_gl.EnableVertexAttribArray(a);
    m_gl.GenVertexArrays(1, &m_c.edge_vao);
    m_gl.GenBuffers(1, &m_c.edge_vbo);
    m_gl.BindVertexArray(m_c.edge_vao);
    m_gl.BindBuffer(GL_ARRAY_BUFFER, m_c.edge_vbo);
    const GLsizei es = sizeof(detail::SilEdgeVertex);
    m_gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, es, reinterpret_cast<const void*>(offsetof(detail::SilEdgeVertex, position)));
    m_gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, es, reinterpret_cast<const void*>(offsetof(detail::SilEdgeVertex, n0)));
    m_gl.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, es, reinterpret_cast<const void*>(offsetof(detail::SilEdgeVertex, n1)));
    m_gl.VertexAttribIPointer(3, 1, GL_UNSIGNED_INT, es, reinterpret_cast<const void*>(offsetof(detail::SilEdgeVertex, flags)));
    for (GLuint a = 0; a < 4; ++a) m_gl.EnableVertexAttribArray(a);
  }

  const GlApi& m_gl;
  detail::SilhouettePassCache& m_c;
  GLuint m_faces = 0, m_edges = 0;
};

}  // namespace

Status render_silhouettes(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                          const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings* timings) {
  INKWELL_TRY(validate(p).with_context(kName));
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));
  INKWELL_TRY(detail::check_target_size(ctx, camera, kName));
  SilhouetteTimings t;
  try {
    auto t0 = Clock::now();
    if (p.method == SilhouetteMethod::SurfaceAngle || p.method == SilhouetteMethod::ImageSpace) {
      INKWELL_TRY(detail::render_silhouettes_by_pass(ctx, scene, camera, p, out, t));
      if (timings) *timings = t;
      return {};
    }
    const bool edges = p.method == SilhouetteMethod::ExplicitEdges;
    detail::SilGeometryRequest req;
    req.edges = edges;
    req.push = p.method == SilhouetteMethod::Shell;
    req.expand_per_depth = p.method == SilhouetteMethod::EdgeExpansion ? p.width_px / camera.fy : 0.0;
    req.crease_deg = p.crease_deg;
    detail::SilGeometry g;
    INKWELL_TRY(detail::build_silhouette_geometry(scene, camera, req, g).with_context(kName));
    if (g.triangles.size() > static_cast<size_t>(INT_MAX) || g.edges.size() > static_cast<size_t>(INT_MAX)) {
      return Status::input_error(std::string(kName) + ": " + std::to_string(g.triangles.size() / 3) +
                                 " triangles exceed one draw's limit");
    }
    const double n = depth_near(camera, g.min_depth);
    INKWELL_TRY(ctx.make_current());
    Pass pass(ctx.api(), ctx.cache().silhouette);
    INKWELL_TRY(pass.programs(ctx.cache(), edges));
    INKWELL_TRY(pass.upload(g));
    t.prepare_ms = ms_since(t0);
    t0 = Clock::now();
    INKWELL_TRY(pass.targets(camera.width, camera.height));
    INKWELL_TRY(pass.draw(camera, p, g, n));
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    std::vector<std::uint8_t> rgba;
    INKWELL_TRY(pass.read(camera.width, camera.height, rgba));
    SilhouetteResult res;
    res.lines = PlaneF(camera.width, camera.height, 1);
    res.creases = PlaneF(camera.width, camera.height, 1);
    for (size_t i = 0; i < res.lines.data.size(); ++i) {
      const bool sil = rgba[i * 4] >= 128;
      res.lines.data[i] = sil ? 1.f : 0.f;
      res.creases.data[i] = !sil && rgba[i * 4 + 1] >= 128 ? 1.f : 0.f;  // silhouette ink wins per pixel too
    }
    t.readback_ms = ms_since(t0);
    res.notes = std::move(g.notes);
    res.notes.push_back(std::string(kName) + ": " + to_string(p.method) + ", width " + std::to_string(p.width_px) +
                        " px, depth near plane " + std::to_string(n));
    if (g.dropped_triangles)
      res.notes.push_back(std::to_string(g.dropped_triangles) + " triangles dropped: a corner not finite or beyond 1e18");
    if (g.dropped_edges)
      res.notes.push_back(std::to_string(g.dropped_edges) + " edges dropped: an end not finite or beyond 1e18");
    t.triangles = g.triangles.size() / 3;
    t.edges = g.edges.size() / 2;
    out = std::move(res);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "silhouette image", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

}  // namespace inkwell::gl
