// render_fur_reference (fur_reference.h): the strand set as cones over the fur pass's own base
// geometry (fur_pass_geometry.cpp), drawn by fur_strand.vert/frag into an RGBA32F target at
// s x the size, then box filtered.
#include "fur_pass_internal.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "mesh_pass.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "reversed_depth.h"
#include "scene_light.h"
#include "silhouette_math.h"

#include <inkwell/fur/fur_shading.h>
#include <inkwell/fur/fur_textures.h>
#include <inkwell/gl/fur_reference.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstddef>
#include <new>
#include <sstream>
#include <string>
#include <vector>

namespace inkwell::gl {

namespace {

using namespace detail::sil;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_fur_reference";
constexpr int kSides = 8;  // sides of a strand's cone
// An octagon through radius r has area 2 sqrt(2) r^2; this factor gives it the disc's pi r^2.
const double kEqualArea = std::sqrt(3.14159265358979323846 / (2 * std::sqrt(2.0)));

/// One vertex of fur_strand.vert (32 bytes).
struct StrandVertex {
  float position[3];  // view space
  float axis[3];      // the hair direction (skin: the interpolated normal), any length
  float depth_in_fur;  // D, scene units from the skin
  float tint;
};
static_assert(sizeof(StrandVertex) == 32, "uploaded as a packed 32-byte record");

StrandVertex vertex(const Vec3& p, const Vec3& axis, double d, double tint) {
  StrandVertex v{};
  put(v.position, p);
  put(v.axis, axis);
  v.depth_in_fur = static_cast<float>(d);
  v.tint = static_cast<float>(tint);
  return v;
}

// Strand roots of the tile in cells of `cell` x `cell` texels (cells * cell = the tile), so that
// a triangle visits only the cells its texture footprint overlaps.
struct RootGrid {
  int cell = 8, cells = 0;                // texels per cell, cells per side
  std::vector<std::vector<size_t>> bins;  // strand indices per cell
};

RootGrid grid_of(const fur::Strands& s) {
  RootGrid g;
  g.cell = s.texture_size % 8 == 0 ? 8 : s.texture_size;  // one cell when 8 does not divide the tile
  g.cells = s.texture_size / g.cell;
  g.bins.resize(static_cast<size_t>(g.cells) * g.cells);
  for (size_t i = 0; i < s.x.size(); ++i) {
    const int cx = std::min(g.cells - 1, static_cast<int>(s.x[i]) / g.cell);
    const int cy = std::min(g.cells - 1, static_cast<int>(s.y[i]) / g.cell);
    g.bins[static_cast<size_t>(cy) * g.cells + cx].push_back(i);
  }
  return g;
}

// The cone of strand i rooted at p along axis (already times length_i * length), root radius r.
void add_cone(const Vec3& p, const Vec3& axis, double r, double height, double tint, std::vector<StrandVertex>& out) {
  const Vec3 dir = unit_or_zero(axis);
  if (dot(dir, dir) == 0 || !(r > 0) || !(height > 0)) return;
  // Two unit vectors across the axis.
  const Vec3 helper = std::abs(dir[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e0 = unit_or_zero(cross(dir, helper)), e1 = cross(dir, e0);
  const Vec3 tip = add(p, axis);
  Vec3 ring[kSides];
  for (int k = 0; k < kSides; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / kSides;
    ring[k] = add(p, add(scale(e0, r * std::cos(a)), scale(e1, r * std::sin(a))));
  }
  for (int k = 0; k < kSides; ++k) {
    out.push_back(vertex(ring[k], axis, 0, tint));
    out.push_back(vertex(ring[(k + 1) % kSides], axis, 0, tint));
    out.push_back(vertex(tip, axis, height, tint));
  }
}

struct Built {
  std::vector<StrandVertex> skin, strands;
  size_t count = 0;
  double min_depth = 1e300;
};

// Strands the mapping will place: density x the texture area (texels^2) of every base
// triangle, in expectation (the draw's own count differs by the scatter).
constexpr double kMaxStrands = 4e6;  // 96 M cone vertices, 3 GiB: beyond it the reference is not worth drawing
double expected_strands(const detail::FurGeometry& g, const fur::StrandParams& s) {
  double area = 0;
  const double size = s.texture_size;
  for (size_t t = 0; t + 2 < g.base.size(); t += 3) {
    const float* a = g.base[t].uv;
    const float* b = g.base[t + 1].uv;
    const float* c = g.base[t + 2].uv;
    area += 0.5 * std::abs((double(b[0]) - a[0]) * (double(c[1]) - a[1]) - (double(c[0]) - a[0]) * (double(b[1]) - a[1]));
  }
  return area * size * size * s.density;
}

// Every strand copy inside each base triangle's texture footprint (fur_reference.h).
void build_strands(const detail::FurGeometry& g, const fur::Strands& s, const fur::FurPassParams& p, Built& out) {
  const RootGrid grid = grid_of(s);
  const double size = s.texture_size;
  for (size_t t = 0; t + 2 < g.base.size(); t += 3) {
    Vec3 pos[3], nrm[3];
    double u[3], v[3];  // texels
    for (int k = 0; k < 3; ++k) {
      const detail::FurVertex& fv = g.base[t + static_cast<size_t>(k)];
      pos[k] = {fv.position[0], fv.position[1], fv.position[2]};
      nrm[k] = {fv.normal[0], fv.normal[1], fv.normal[2]};
      u[k] = fv.uv[0] * size;
      v[k] = fv.uv[1] * size;
      out.skin.push_back(vertex(pos[k], nrm[k], 0, p.skin_tint));
      out.min_depth = std::min(out.min_depth, -pos[k][2]);
    }
    const double area_uv = 0.5 * ((u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]));
    const Vec3 c = cross(sub(pos[1], pos[0]), sub(pos[2], pos[0]));
    const double area_3d = 0.5 * std::sqrt(dot(c, c));
    if (!(std::abs(area_uv) > 1e-12) || !(area_3d > 0)) continue;  // degenerate: no strands, as no texels
    const double texel = std::sqrt(area_3d / std::abs(area_uv));  // scene units per texel
    const double u0 = std::min({u[0], u[1], u[2]}), u1 = std::max({u[0], u[1], u[2]});
    const double v0 = std::min({v[0], v[1], v[2]}), v1 = std::max({v[0], v[1], v[2]});
    // Cells of the repeated tile over the plane (cell index k covers texels [k cell, (k+1) cell)).
    const double cell = grid.cell;
    const long cx0 = static_cast<long>(std::floor(u0 / cell)), cx1 = static_cast<long>(std::floor(u1 / cell));
    const long cy0 = static_cast<long>(std::floor(v0 / cell)), cy1 = static_cast<long>(std::floor(v1 / cell));
    if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > 1L << 22) continue;  // a footprint of millions of tiles: not fur
    const long n = grid.cells;
    for (long cy = cy0; cy <= cy1; ++cy)
      for (long cx = cx0; cx <= cx1; ++cx) {
        // The tile this plane cell lies in, and its cell within the tile.
        const long tile_x = cx >= 0 ? cx / n : -((-cx + n - 1) / n), tile_y = cy >= 0 ? cy / n : -((-cy + n - 1) / n);
        const size_t gx = static_cast<size_t>(cx - tile_x * n), gy = static_cast<size_t>(cy - tile_y * n);
        for (size_t i : grid.bins[gy * static_cast<size_t>(n) + gx]) {
          const double su = s.x[i] + tile_x * size, sv = s.y[i] + tile_y * size;
          // Barycentric weights of (su, sv) in the texture triangle.
          const double w1 = ((su - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (sv - v[0])) / (2 * area_uv);
          const double w2 = ((u[1] - u[0]) * (sv - v[0]) - (su - u[0]) * (v[1] - v[0])) / (2 * area_uv);
          const double w0 = 1 - w1 - w2;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const Vec3 root = add(add(scale(pos[0], w0), scale(pos[1], w1)), scale(pos[2], w2));
          const Vec3 n = add(add(scale(nrm[0], w0), scale(nrm[1], w1)), scale(nrm[2], w2));
          const double height = static_cast<double>(s.length[i]) * p.length;
          add_cone(root, scale(n, height), s.thickness_texels * texel * kEqualArea, height, s.tint[i], out.strands);
          ++out.count;
        }
      }
  }
}

// s x s box filter of the supersampled RGBA, non-finite values as 0.
void downsample(const std::vector<float>& big, int w, int h, int s, FurReference& out) {
  out.color = PlaneF(w, h, 4);
  out.coverage = PlaneF(w, h, 1);
  const size_t big_w = static_cast<size_t>(w) * s;
  const float inv = 1.f / static_cast<float>(s * s);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < s; ++dy)
        for (int dx = 0; dx < s; ++dx) {
          const float* px = &big[((static_cast<size_t>(y) * s + dy) * big_w + static_cast<size_t>(x) * s + dx) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += std::isfinite(px[c]) ? px[c] : 0.f;
        }
      float* o = &out.color.data[(static_cast<size_t>(y) * w + x) * 4];
      for (int c = 0; c < 4; ++c) o[c] = sum[c] * inv;
      out.coverage.data[static_cast<size_t>(y) * w + x] = std::clamp(o[3], 0.f, 1.f);
    }
}

}  // namespace

Status render_fur_reference(Context& ctx, const scene::Scene& scene, const gbuffer::Camera& camera,
                            const fur::FurPassParams& p, const FurReferenceParams& rp, FurReference& out,
                            FurReferenceTimings* timings) {
  INKWELL_TRY(fur::validate(p).with_context(kName));
  if (!p.shell_images.empty()) {
    return Status::usage_error(std::string(kName) +
                               ": shell_images are set; image files have no strands to draw (use the procedural strands)");
  }
  if (rp.supersample < 1 || rp.supersample > 8) {
    return Status::usage_error(std::string(kName) + ": FurReferenceParams.supersample = " +
                               std::to_string(rp.supersample) + " is outside [1, 8]");
  }
  INKWELL_TRY(gbuffer::validate(camera).with_context(kName));
  const int s = rp.supersample;
  const gbuffer::Camera big = gbuffer::resized(camera, camera.width * s, camera.height * s);
  INKWELL_TRY(detail::check_target_size(ctx, big, kName));
  FurReferenceTimings t;
  try {
    auto t0 = Clock::now();
    fur::Strands strands;
    INKWELL_TRY(fur::make_strands(p.strands, strands).with_context(kName));
    detail::FurGeometry g;
    INKWELL_TRY(detail::build_fur_geometry(scene, big, detail::FinCull{}, p.texture_scale, g).with_context(kName));
    const double expected = expected_strands(g, p.strands);
    if (!(expected <= kMaxStrands)) {
      std::ostringstream m;
      m << kName << ": the mapping would place about " << expected << " strands (density x the texture area the "
        << "meshes map), above the " << kMaxStrands << " this draws; lower density, texture_size or texture_scale";
      return Status::input_error(m.str());
    }
    Built b;
    build_strands(g, strands, p, b);
    // One vertex buffer: the skin's corners first (drawn alone when the skin is depth only).
    const size_t skin = b.skin.size();
    std::vector<StrandVertex> vertices = std::move(b.skin);
    vertices.insert(vertices.end(), b.strands.begin(), b.strands.end());
    b.strands = {};
    if (vertices.size() > static_cast<size_t>(INT_MAX))
      return Status::input_error(std::string(kName) + ": " + std::to_string(vertices.size() / 3) + " triangles exceed one draw");
    std::string light_note;
    const detail::Dir3 lv = detail::world_to_view(camera.view, detail::resolve_light(scene, camera, p.light, light_note));
    GLfloat proj[16];
    detail::reversed_projection(big, detail::depth_near(big, b.min_depth - 1.01 * p.length), proj);

    INKWELL_TRY(ctx.make_current());
    detail::MeshPass pass(ctx, kName);
    const detail::GlApi& gl = pass.gl();
    detail::FurPassCache& cache = ctx.cache().fur;
    GLuint program = 0;
    INKWELL_TRY(detail::cached_program(gl, ctx.cache(), "fur.strands", "fur_strand.vert", "fur_strand.frag",
                                       std::string(fur::fur_shading_glsl()) + "\n", program));
    detail::make_vertex_array(gl, cache.strand_vao, cache.strand_vbo, sizeof(StrandVertex),
                              {{3, GL_FLOAT, offsetof(StrandVertex, position)},
                               {3, GL_FLOAT, offsetof(StrandVertex, axis)},
                               {2, GL_FLOAT, offsetof(StrandVertex, depth_in_fur)}});
    INKWELL_TRY(pass.check("program setup"));
    INKWELL_TRY(pass.upload({{cache.strand_vbo, vertices.data(), vertices.size() * sizeof(StrandVertex)}}));
    t.prepare_ms = ms_since(t0);
    t0 = Clock::now();
    detail::MeshTargets targets;
    INKWELL_TRY(pass.targets(targets, big.width, big.height, &detail::kRgba32f, 1));
    pass.begin_draw(targets);
    gl.UseProgram(program);
    auto loc = [&](const char* n) { return gl.GetUniformLocation(program, n); };
    const GLfloat light[3] = {static_cast<GLfloat>(lv[0]), static_cast<GLfloat>(lv[1]), static_cast<GLfloat>(lv[2])};
    gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, proj);
    gl.Uniform3fv(loc("u_light_view"), 1, light);
    gl.Uniform4f(loc("u_lighting"), p.lighting.kd, p.lighting.pd, p.lighting.ks, p.lighting.ps);
    gl.Uniform3fv(loc("u_fur_color"), 1, p.fur_color.data());
    gl.Uniform1f(loc("u_length"), p.length);
    gl.Uniform1f(loc("u_shadow_min"), p.shadow_min);
    gl.BindVertexArray(cache.strand_vao);
    if (!p.skin) gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // depth only, as render_fur
    if (skin > 0) gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(skin));
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (vertices.size() > skin)
      gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(skin), static_cast<GLsizei>(vertices.size() - skin));
    const Status drawn = pass.end_draw();
    std::vector<float> rgba;
    const Status read = drawn.ok() ? pass.read(targets, 0, rgba) : drawn;
    detail::delete_targets(gl, targets);  // s^2 times a frame: not kept in the context
    INKWELL_TRY(read);
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    FurReference res;
    downsample(rgba, camera.width, camera.height, s, res);
    t.readback_ms = ms_since(t0);
    t.triangles = vertices.size() / 3;
    res.strands = b.count;
    res.notes = std::move(g.notes);
    res.notes.push_back(std::string(kName) + ": " + std::to_string(b.count) + " strands as 8-sided cones over " +
                        std::to_string(skin / 3) + " skin triangles, " + std::to_string(s) + "x" +
                        std::to_string(s) + " samples per pixel; " + light_note);
    out = std::move(res);
  } catch (const std::bad_alloc&) {
    return detail::out_of_memory(kName, camera, "fur reference image", scene.triangle_count());
  }
  if (timings) *timings = t;
  return {};
}

}  // namespace inkwell::gl
