// render_silhouettes: silhouette_pass_geometry.cpp's vertex arrays drawn by sil_faces.* (depth
// pre-pass, biased back faces, pushed shell, the edge-expansion hull) and sil_edges.* (explicit
// edges, expanded in a geometry shader) into one RGBA8 target (r = silhouettes + borders,
// g = creases, b = material boundaries, a = intersections) over a reversed float depth buffer. SurfaceAngle and
// ImageSpace go to silhouette_pass_image.cpp.
#include "gl_api.h"
#include "gl_objects.h"
#include "gbuffer_pass_internal.h"
#include "mesh_pass.h"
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

using detail::GlApi;
using detail::PassCache;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_silhouettes";

using detail::depth_near;
using detail::reversed_projection;

// r = silhouettes + borders, g = creases, b = material boundaries, a = intersections
constexpr detail::TargetFormat kCoverage = detail::kRgba8;

struct Programs {
  GLuint faces = 0, edges = 0;
};

Status setup(detail::MeshPass& pass, detail::SilhouettePassCache& cache, bool edges, Programs& out) {
  const GlApi& gl = pass.gl();
  PassCache& pc = pass.context().cache();
  INKWELL_TRY(detail::cached_program(gl, pc, "sil.faces", "sil_faces.vert", "sil_faces.frag", "", out.faces));
  if (edges) {
    INKWELL_TRY(detail::cached_program(gl, pc, "sil.edges", "sil_edges.vert", "sil_edges.geom", "sil_edges.frag", "",
                                       out.edges));
  }
  using T = detail::SilTriVertex;
  using E = detail::SilEdgeVertex;
  detail::make_vertex_array(gl, cache.tri_vao, cache.tri_vbo, sizeof(T),
                            {{3, GL_FLOAT, offsetof(T, position)}, {3, GL_FLOAT, offsetof(T, push)}});
  detail::make_vertex_array(gl, cache.edge_vao, cache.edge_vbo, sizeof(E),
                            {{3, GL_FLOAT, offsetof(E, position)},
                             {3, GL_FLOAT, offsetof(E, n0)},
                             {3, GL_FLOAT, offsetof(E, n1)},
                             {1, GL_UNSIGNED_INT, offsetof(E, flags)}});
  return pass.check("program setup");
}

void faces(const GlApi& gl, const detail::SilhouettePassCache& cache, GLuint program, const GLfloat proj[16],
           int keep, float push, GLsizei first, GLsizei count) {
  if (count <= 0) return;
  gl.UseProgram(program);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_projection"), 1, GL_TRUE, proj);
  gl.Uniform1i(gl.GetUniformLocation(program, "u_keep"), keep);
  gl.Uniform1f(gl.GetUniformLocation(program, "u_push_per_depth"), push);
  gl.BindVertexArray(cache.tri_vao);
  gl.DrawArrays(GL_TRIANGLES, first, count);
}

Status draw(detail::MeshPass& pass, const detail::SilhouettePassCache& cache, const Programs& prog,
            const gbuffer::Camera& cam, const SilhouetteParams& p, const detail::SilGeometry& g, double n) {
  const GlApi& gl = pass.gl();
  GLfloat proj[16];
  reversed_projection(cam, n, proj);
  pass.begin_draw(cache.targets);
  const GLsizei tri = static_cast<GLsizei>(g.scene_corners);
  const GLsizei hull = static_cast<GLsizei>(g.triangles.size() - g.scene_corners);
  const GLsizei edges = static_cast<GLsizei>(g.edges.size());
  const float push = p.method == SilhouetteMethod::Shell ? static_cast<float>(p.width_px / cam.fy) : 0.f;
  // 1. Depth of the surfaces the lines must not cross: every face for explicit edges, the
  //    front faces for 2a/2b (the back faces are the ink).
  const bool explicit_edges = p.method == SilhouetteMethod::ExplicitEdges;
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  if (explicit_edges) {
    // Slope offset away from the camera (negative: reversed depth): a quad w/2 px wide lying on
    // a sloped face is not hidden by that face within its width.
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(-(0.5f * p.width_px + 1.f), 0.f);
  } else if (p.method == SilhouetteMethod::BackfaceBias && p.front_offset_factor > 0) {
    // The front face's slope as well: a grazing front face moves away as far as its depth
    // changes over front_offset_factor pixels, so the back face behind it wins over that width.
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(-p.front_offset_factor, 0.f);
  }
  faces(gl, cache, prog.faces, proj, explicit_edges ? 0 : 1, 0.f, 0, tri);
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_FALSE);  // ink never hides ink
  // 2. The ink.
  if (explicit_edges) {
    if (edges > 0) {
      gl.Enable(GL_BLEND);
      gl.BlendFunc(GL_ONE, GL_ONE);
      gl.UseProgram(prog.edges);
      auto loc = [&](const char* name) { return gl.GetUniformLocation(prog.edges, name); };
      gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, proj);
      const GLfloat vp[2] = {static_cast<GLfloat>(cam.width), static_cast<GLfloat>(cam.height)};
      gl.Uniform2fv(loc("u_viewport"), 1, vp);
      gl.Uniform1f(loc("u_half_width"), 0.5f * p.width_px);
      gl.Uniform1f(loc("u_near"), static_cast<float>(n));
      gl.Uniform1f(loc("u_bias"), p.line_depth_bias);
      gl.Uniform1i(loc("u_creases"), p.creases ? 1 : 0);
      gl.Uniform1i(loc("u_materials"), p.materials ? 1 : 0);
      gl.Uniform1i(loc("u_intersections"), p.intersections ? 1 : 0);
      gl.BindVertexArray(cache.edge_vao);
      gl.DrawArrays(GL_LINES, 0, edges);
    }
  } else {
    if (p.method == SilhouetteMethod::BackfaceBias) {
      gl.Enable(GL_POLYGON_OFFSET_FILL);
      gl.PolygonOffset(p.offset_factor, p.offset_units);  // toward the camera: positive, reversed depth
    }
    if (p.method == SilhouetteMethod::EdgeExpansion)
      faces(gl, cache, prog.faces, proj, 2, 0.f, tri, hull);  // the hull, moved on the CPU
    else
      faces(gl, cache, prog.faces, proj, 2, push, 0, tri);
  }
  return pass.end_draw();
}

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
    req.intersections = edges && p.intersections;
    detail::SilGeometry g;
    INKWELL_TRY(detail::build_silhouette_geometry(scene, camera, req, g).with_context(kName));
    if (g.triangles.size() > static_cast<size_t>(INT_MAX) || g.edges.size() > static_cast<size_t>(INT_MAX)) {
      return Status::input_error(std::string(kName) + ": " + std::to_string(g.triangles.size() / 3) +
                                 " triangles exceed one draw's limit");
    }
    const double n = depth_near(camera, g.min_depth);
    INKWELL_TRY(ctx.make_current());
    detail::MeshPass pass(ctx, kName);
    detail::SilhouettePassCache& cache = ctx.cache().silhouette;
    Programs prog;
    INKWELL_TRY(setup(pass, cache, edges, prog));
    INKWELL_TRY(pass.upload({{cache.tri_vbo, g.triangles.data(), g.triangles.size() * sizeof(g.triangles[0])},
                             {cache.edge_vbo, g.edges.data(), g.edges.size() * sizeof(g.edges[0])}}));
    t.prepare_ms = ms_since(t0);
    t0 = Clock::now();
    INKWELL_TRY(pass.targets(cache.targets, camera.width, camera.height, &kCoverage, 1));
    INKWELL_TRY(draw(pass, cache, prog, camera, p, g, n));
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    std::vector<std::uint8_t> rgba;
    INKWELL_TRY(pass.read(cache.targets, 0, rgba));
    SilhouetteResult res;
    res.lines = PlaneF(camera.width, camera.height, 1);
    res.creases = PlaneF(camera.width, camera.height, 1);
    res.materials = PlaneF(camera.width, camera.height, 1);
    res.intersections = PlaneF(camera.width, camera.height, 1);
    for (size_t i = 0; i < res.lines.data.size(); ++i) {
      // Per pixel too, one class in the edges' priority: silhouette, intersection, crease, material.
      const bool sil = rgba[i * 4] >= 128, cut = !sil && rgba[i * 4 + 3] >= 128;
      const bool crease = !sil && !cut && rgba[i * 4 + 1] >= 128;
      res.lines.data[i] = sil ? 1.f : 0.f;
      res.intersections.data[i] = cut ? 1.f : 0.f;
      res.creases.data[i] = crease ? 1.f : 0.f;
      res.materials.data[i] = !sil && !cut && !crease && rgba[i * 4 + 2] >= 128 ? 1.f : 0.f;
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
