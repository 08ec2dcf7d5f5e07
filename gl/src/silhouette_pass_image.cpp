// render_silhouettes for the two methods that reuse other passes, so that their figures are
// those of the code a user would run anyway:
//  - SurfaceAngle (class 1): render_toon with the test on and everything else black: one tone
//    whose colour is 0 * k_d, silhouette colour white, so red = 1 exactly where |V.N| <
//    surface_angle passed in the fragment shader, whatever the materials are.
//  - ImageSpace (class 3): render_gbuffer (float32, view normals, ids) then filters::detect_ink
//    on the CPU (on llvmpipe the CPU ink is ~4x faster than the GLSL one, with equal lines).
#include "silhouette_pass_internal.h"

#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/gl/toon_pass.h>

#include <algorithm>
#include <chrono>
#include <string>

namespace inkwell::gl::detail {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_silhouettes";

Status by_surface_angle(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                        const SilhouetteParams& p, SilhouetteResult& out, SilhouetteTimings& t) {
  ToonPassParams tp;
  tp.cel.tones = 1;
  tp.cel.light = {0.f, 0.f, 0.f};
  tp.silhouette_color = {1.f, 1.f, 1.f};
  tp.surface_angle = p.surface_angle;
  ToonResult res;
  ToonPassTimings tt;
  INKWELL_TRY(render_toon(ctx, scene, camera, tp, res, &tt).with_context(kName));
  const auto t0 = Clock::now();
  SilhouetteResult r;
  r.lines = PlaneF(camera.width, camera.height, 1);
  r.creases = PlaneF(camera.width, camera.height, 1);
  r.materials = PlaneF(camera.width, camera.height, 1);
  r.intersections = PlaneF(camera.width, camera.height, 1);
  for (size_t i = 0; i < r.lines.data.size(); ++i) r.lines.data[i] = res.color.data[i * 4] > 0.5f ? 1.f : 0.f;
  r.notes = std::move(res.gbuffer.notes);
  r.notes.push_back(std::string(kName) + ": surface_angle, |V.N| < " + std::to_string(p.surface_angle) +
                    " per fragment (render_toon)");
  t.prepare_ms = tt.upload_ms;
  t.draw_ms = tt.draw_ms;
  t.readback_ms = tt.readback_ms + tt.decode_ms + ms_since(t0);
  t.triangles = tt.triangles;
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
