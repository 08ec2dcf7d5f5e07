// render_silhouettes for the two methods that reuse other passes, so that their figures are
// those of the code a user would run anyway:
//  - SurfaceAngle (class 1): render_toon's per-fragment |V.N| < surface_angle test alone
//    (sil_angle.frag) over the G-buffer pass's corners, into one RGBA8 target: the toon pass
//    would shade, write and read back four targets for the same bit.
//  - ImageSpace (class 3): render_gbuffer (float32, view normals, ids) then filters::detect_ink
//    on the CPU (on llvmpipe the CPU ink is ~4x faster than the GLSL one, with equal lines).
#include "silhouette_pass_internal.h"

#include "gbuffer_pass_internal.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "mesh_pass.h"
#include "pass_cache.h"

#include <inkwell/gl/gbuffer_pass.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdint>
#include <vector>
#include <string>

namespace inkwell::gl::detail {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_silhouettes";

// One draw of sil_angle.* over the G-buffer pass's corners into one RGBA8 target.
Status by_surface_angle(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                        const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings& t) {
  auto t0 = Clock::now();
  SceneVertices sv;
  INKWELL_TRY(build_scene_vertices(scene, camera, gbuffer::NormalSpace::View, false, sv).with_context(kName));
  if (sv.vertices.size() > static_cast<size_t>(INT_MAX)) {
    return Status::input_error(std::string(kName) + ": " + std::to_string(sv.vertices.size() / 3) +
                               " triangles exceed one draw's limit");
  }
  INKWELL_TRY(ctx.make_current());
  MeshPass pass(ctx, kName);
  SilhouettePassCache& cache = ctx.cache().silhouette;
  const GlApi& gl = pass.gl();
  GLuint program = 0;
  INKWELL_TRY(cached_program(gl, ctx.cache(), "sil.angle", "sil_angle.vert", "sil_angle.frag", "", program));
  make_scene_vertex_array(gl, cache.angle_vao, cache.angle_vbo);
  INKWELL_TRY(pass.check("program setup"));
  INKWELL_TRY(pass.upload({{cache.angle_vbo, sv.vertices.data(), sv.vertices.size() * sizeof(sv.vertices[0])}}));
  t.prepare_ms = ms_since(t0);
  t0 = Clock::now();
  INKWELL_TRY(pass.targets(cache.targets, camera.width, camera.height, &kRgba8, 1));
  pass.begin_draw(cache.targets);
  if (!sv.vertices.empty()) {
    const Mat4 proj = projection(camera);
    GLfloat pm[16];
    for (int i = 0; i < 16; ++i) pm[i] = static_cast<GLfloat>(proj[i / 4][i % 4]);
    gl.UseProgram(program);
    gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_projection"), 1, GL_TRUE, pm);
    gl.Uniform1f(gl.GetUniformLocation(program, "u_near"), static_cast<float>(camera.near_clip));
    gl.Uniform1f(gl.GetUniformLocation(program, "u_surface_angle"), p.surface_angle);
    gl.BindVertexArray(cache.angle_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(sv.vertices.size()));
  }
  INKWELL_TRY(pass.end_draw());
  t.draw_ms = ms_since(t0);
  t0 = Clock::now();
  std::vector<std::uint8_t> rgba;
  INKWELL_TRY(pass.read(cache.targets, 0, rgba));
  SilhouetteResult r;
  r.lines = PlaneF(camera.width, camera.height, 1);
  r.creases = PlaneF(camera.width, camera.height, 1);
  r.materials = PlaneF(camera.width, camera.height, 1);
  r.intersections = PlaneF(camera.width, camera.height, 1);
  for (size_t i = 0; i < r.lines.data.size(); ++i) r.lines.data[i] = rgba[i * 4] >= 128 ? 1.f : 0.f;
  t.readback_ms = ms_since(t0);
  r.notes = std::move(sv.notes);
  if (sv.dropped_non_finite + sv.dropped_far_out + sv.dropped_bad_index) {
    r.notes.push_back(std::string(kName) + ": " +
                      std::to_string(sv.dropped_non_finite + sv.dropped_far_out + sv.dropped_bad_index) +
                      " triangles dropped: a corner not finite, beyond 1e18 or past the vertex count");
  }
  r.notes.push_back(std::string(kName) + ": surface_angle, |V.N| < " + std::to_string(p.surface_angle) +
                    " per fragment (toon.frag's test, alone)");
  t.triangles = sv.vertices.size() / 3;
  out = std::move(r);
  return {};
}

Status by_image_space(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                      const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings& t) {
  GBufferPassParams gp;
  gp.normals = gbuffer::NormalSpace::View;
  gbuffer::GBuffer gb;
  GBufferPassTimings gt;
  INKWELL_TRY(render_gbuffer(ctx, scene, camera, gp, gb, &gt).with_context(kName));
  auto t0 = Clock::now();
  filters::InkMasks masks;
  INKWELL_TRY(filters::detect_ink(gb, masks, image_space_ink(p)).with_context(kName));
  t.ink_ms = ms_since(t0);
  SilhouetteResult r;
  r.lines = PlaneF(camera.width, camera.height, 1);
  r.creases = PlaneF(camera.width, camera.height, 1);
  r.materials = PlaneF(camera.width, camera.height, 1);
  r.intersections = PlaneF(camera.width, camera.height, 1);
  auto merge = [](PlaneF& into, const PlaneF& from) {
    if (from.data.size() != into.data.size()) return;  // type off: empty
    for (size_t i = 0; i < into.data.size(); ++i) into.data[i] = std::max(into.data[i], from.data[i]);
  };
  using filters::EdgeType;
  for (EdgeType e : {EdgeType::Silhouette, EdgeType::Border, EdgeType::Object})
    merge(r.lines, masks.styled[static_cast<int>(e)]);
  merge(r.creases, masks.styled[static_cast<int>(EdgeType::Crease)]);
  merge(r.materials, masks.styled[static_cast<int>(EdgeType::Material)]);
  // As the explicit edges: silhouette, then crease, then material take a pixel's coverage.
  // Materials get what the union of the two anti-aliased strokes adds to the crease's, so
  // crease + material is that union (not their sum, where the strokes overlap).
  for (size_t i = 0; i < r.creases.data.size(); ++i) {
    const float rest = 1.f - r.lines.data[i];
    const float both = std::min(std::max(r.creases.data[i], r.materials.data[i]), rest);
    r.creases.data[i] = std::min(r.creases.data[i], rest);
    r.materials.data[i] = both - r.creases.data[i];
  }
  r.notes = std::move(gb.notes);
  for (auto& n : masks.notes) r.notes.push_back(std::move(n));
  r.notes.push_back(std::string(kName) + ": image_space, filters::detect_ink on the pass's float32 G-buffer");
  t.prepare_ms = gt.upload_ms;
  t.draw_ms = gt.draw_ms;
  t.readback_ms = gt.readback_ms + gt.decode_ms;
  t.triangles = gt.triangles;
  out = std::move(r);
  return {};
}

}  // namespace

Status render_silhouettes_by_pass(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                                  const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings& t) {
  if (p.method == SilhouetteMethod::SurfaceAngle) return by_surface_angle(ctx, scene, camera, p, out, t);
  return by_image_space(ctx, scene, camera, p, out, t);
}

}  // namespace inkwell::gl::detail
