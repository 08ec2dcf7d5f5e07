// render_fur: fur_pass_geometry.cpp's vertex arrays drawn by fur.vert/fur.frag in the lecture's
// order (skin, shells, fins; fur_pass.h) into an RGBA32F colour target over a reversed float
// depth buffer, then, when asked, the same layers once more as an alpha-tested G-buffer.
#include "fur_pass_internal.h"
#include "gbuffer_targets.h"
#include "gl_api.h"
#include "gl_objects.h"
#include "mesh_pass.h"
#include "pass_cache.h"
#include "pass_checks.h"
#include "reversed_depth.h"
#include "scene_light.h"

#include <inkwell/gl/fur_pass.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <filesystem>
#include <cmath>
#include <cstddef>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gl {

namespace {

using detail::GlApi;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr const char* kName = "render_fur";

// Premultiplied RGBA8: the mipmaps then average colour weighted by coverage. Straight texels
// (rgb 0 where no strand stands) would average the strands' colour with black and darken every
// minified shell (by a fifth on the sample bunny against the strands it stands for).
std::vector<std::uint8_t> to_bytes(const std::vector<PlaneF>& levels) {
  std::vector<std::uint8_t> out;
  auto byte = [](float v) {
    const float c = std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f;
    return static_cast<std::uint8_t>(std::lround(c * 255.f));
  };
  for (const PlaneF& l : levels) {
    for (size_t i = 0; i + 3 < l.data.size(); i += 4) {
      const float a = std::isfinite(l.data[i + 3]) ? std::clamp(l.data[i + 3], 0.f, 1.f) : 0.f;
      for (int c = 0; c < 3; ++c) out.push_back(byte(l.data[i + c] * a));
      out.push_back(byte(a));
    }
  }
  return out;
}

struct Textures {
  std::vector<PlaneF> shells;  // level 0 = skin
  PlaneF fin;
  std::vector<std::string> notes;
};

Status make_textures(const FurPassParams& p, float fin_slab, Textures& t) {
  fur::Strands strands;
  INKWELL_TRY(fur::make_strands(p.strands, strands));
  if (p.shell_images.empty()) {
    INKWELL_TRY(fur::shell_stack(strands, p.shells, p.skin_tint, t.shells));
  } else {
    INKWELL_TRY(fur::load_shell_stack(p.shell_images, t.shells));
    t.notes.push_back(std::to_string(t.shells.size()) + " shell levels from image files; shells = " +
                      std::to_string(t.shells.size() - 1));
  }
  if (p.fins) INKWELL_TRY(fur::fin_texture(strands, p.fin_texture_height, t.fin, fin_slab));
  return {};
}

// Everything the textures depend on; shell image files by path, size and modification time (a
// file rewritten between two calls is read again). Bits, not text, for the floats.
std::string texture_key(const FurPassParams& p, float fin_slab) {
  std::string key;
  auto add = [&key](const void* v, size_t n) { key.append(static_cast<const char*>(v), n); };
  const fur::StrandParams& s = p.strands;
  add(&s.seed, sizeof s.seed);
  add(&s.texture_size, sizeof s.texture_size);
  for (float v : {s.density, s.thickness_texels, s.length_variation, s.color_variation, p.skin_tint, fin_slab})
    add(&v, sizeof v);
  for (int v : {p.shells, p.fins ? 1 : 0, p.fin_texture_height}) add(&v, sizeof v);
  for (const std::string& f : p.shell_images) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(f, ec);
    const auto time = std::filesystem::last_write_time(f, ec).time_since_epoch().count();
    key += f;
    key.push_back('\0');
    add(&size, sizeof size);
    add(&time, sizeof time);
  }
  return key;
}

// The slab of the tile a fin shows (FurPassParams::fin_slab_texels), within (0, texture_size].
// 0: the strand diameter. A fin is a slice of the fur across the surface, as a shell is one
// along it: a plane cuts the strands whose axis is within one radius of it. Measured against the
// strands drawn as geometry (gl/fur_reference.h), slabs of 2-3 texels give the least error on a
// sphere and on the bunny alike (RMSE 0.057-0.067 at 8 and 32 shells; 2.4 is the default
// strands' diameter), the whole tile 0.11-0.13, worse than no fins from 16 shells up.
float fin_slab_texels(const FurPassParams& p) {
  const double size = p.strands.texture_size;
  const double slab = p.fin_slab_texels > 0 ? p.fin_slab_texels : 2.0 * p.strands.thickness_texels;
  return static_cast<float>(std::clamp(slab, 0.5, size));
}

struct Programs {
  GLuint color = 0, gbuffer = 0;
};

Status setup(detail::MeshPass& pass, detail::FurPassCache& cache, bool gbuffer, Programs& out) {
  const GlApi& gl = pass.gl();
  detail::PassCache& pc = pass.context().cache();
  const std::string prelude = std::string(fur::fur_shading_glsl()) + "\n";
  INKWELL_TRY(detail::cached_program(gl, pc, "fur.color", "fur.vert", "fur.frag", prelude, out.color));
  if (gbuffer) {
    INKWELL_TRY(detail::cached_program(gl, pc, "fur.gbuffer", "fur.vert", "fur.frag",
                                       "#define INKWELL_FUR_GBUFFER 1\n" + prelude, out.gbuffer));
  }
  using V = detail::FurVertex;
  auto vertex_array = [&](GLuint& vao, GLuint& vbo) {
    detail::make_vertex_array(gl, vao, vbo, sizeof(V),
                              {{3, GL_FLOAT, offsetof(V, position)},
                               {3, GL_FLOAT, offsetof(V, normal)},
                               {2, GL_FLOAT, offsetof(V, uv)},
                               {2, GL_UNSIGNED_INT, offsetof(V, ids)}});
  };
  vertex_array(cache.base_vao, cache.base_vbo);
  vertex_array(cache.fin_vao, cache.fin_vbo);
  if (!cache.shells) {
    gl.GenTextures(1, &cache.shells);
    gl.GenTextures(1, &cache.fin_texture);
  }
  return pass.check("program setup");
}

// Trilinear, repeating along u (the texture tiles the surface), every level generated.
void mipmapped(const GlApi& gl, GLenum target, GLint wrap_t) {
  gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(target, GL_TEXTURE_WRAP_T, wrap_t);
  gl.TexParameteri(target, GL_TEXTURE_MAX_LEVEL, 1000);
  gl.GenerateMipmap(target);
}

Status upload_textures(const detail::MeshPass& pass, const detail::FurPassCache& cache, const Textures& t) {
  const GlApi& gl = pass.gl();
  const int size = t.shells[0].width;
  const std::vector<std::uint8_t> bytes = to_bytes(t.shells);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, cache.shells);
  gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, size, size, static_cast<GLsizei>(t.shells.size()), 0, GL_RGBA,
                GL_UNSIGNED_BYTE, bytes.data());
  mipmapped(gl, GL_TEXTURE_2D_ARRAY, GL_REPEAT);
  if (!t.fin.data.empty()) {
    const std::vector<std::uint8_t> fin = to_bytes({t.fin});
    gl.BindTexture(GL_TEXTURE_2D, cache.fin_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.fin.width, t.fin.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, fin.data());
    mipmapped(gl, GL_TEXTURE_2D, GL_CLAMP_TO_EDGE);  // v runs skin to tip: no wrap
  }
  gl.Finish();
  return pass.check("texture upload");
}

struct Frame {
  GLfloat proj[16];
  GLfloat view_to_world[9];
  GLfloat light_view[3];
  GLsizei base = 0, fins = 0;
};

// What GL itself reports, not what this code meant to set.
void record(const GlApi& gl, const char* what, int level, GLsizei vertices, std::vector<FurDrawRecord>& log) {
  FurDrawRecord r;
  r.what = what;
  r.level = level;
  r.blend = gl.IsEnabled(GL_BLEND) == GL_TRUE;
  r.depth_test = gl.IsEnabled(GL_DEPTH_TEST) == GL_TRUE;
  GLboolean mask = GL_FALSE;
  gl.GetBooleanv(GL_DEPTH_WRITEMASK, &mask);
  r.depth_write = mask == GL_TRUE;
  r.vertices = vertices;
  log.push_back(std::move(r));
}

// The lecture's loop. g_buffer: the same layers, z-write on, no blending, alpha-tested.
Status draw(detail::MeshPass& pass, const detail::FurPassCache& cache, const Programs& programs,
            const FurPassParams& p, int shells, const Frame& f, bool g_buffer, std::vector<FurDrawRecord>& log) {
  const GlApi& gl = pass.gl();
  const GLuint prog = g_buffer ? programs.gbuffer : programs.color;
  pass.begin_draw(g_buffer ? cache.gbuffer : cache.color);
  gl.UseProgram(prog);
  auto loc = [&](const char* n) { return gl.GetUniformLocation(prog, n); };
  auto layer = [&](int mode, int level, float offset, float height) {
    gl.Uniform1i(loc("u_mode"), mode);
    gl.Uniform1i(loc("u_fin"), 0);
    gl.Uniform1f(loc("u_layer"), static_cast<float>(level));
    gl.Uniform1f(loc("u_offset"), offset);
    gl.Uniform1f(loc("u_height"), height);
  };
  gl.UniformMatrix4fv(loc("u_projection"), 1, GL_TRUE, f.proj);
  gl.UniformMatrix3fv(loc("u_view_to_world"), 1, GL_TRUE, f.view_to_world);
  gl.Uniform3fv(loc("u_light_view"), 1, f.light_view);
  gl.Uniform4f(loc("u_lighting"), p.lighting.kd, p.lighting.pd, p.lighting.ks, p.lighting.ps);
  gl.Uniform3fv(loc("u_fur_color"), 1, p.fur_color.data());
  gl.Uniform1f(loc("u_length"), p.length);
  gl.Uniform1f(loc("u_shadow_min"), p.shadow_min);
  gl.Uniform1f(loc("u_gbuffer_alpha"), p.gbuffer_alpha);
  gl.Uniform1i(loc("u_shells"), 0);
  gl.Uniform1i(loc("u_fin_texture"), 1);
  detail::bind_textures(gl, {{GL_TEXTURE_2D_ARRAY, cache.shells}, {GL_TEXTURE_2D, cache.fin_texture}});
  const char* tag = g_buffer ? "gbuffer" : nullptr;
  // 1. Skin: level 0, blending off, z-test on, z-write on.
  if (!g_buffer && !p.skin) gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // depth only
  layer(0, 0, 0.f, 0.f);
  record(gl, tag ? tag : "skin", 0, f.base, log);
  gl.BindVertexArray(cache.base_vao);
  if (f.base > 0) gl.DrawArrays(GL_TRIANGLES, 0, f.base);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // 2. Shells: blending on, z-test on, z-write off (the G-buffer keeps z-write, no blending).
  if (!g_buffer) {
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied over
    gl.DepthMask(GL_FALSE);
  }
  for (int i = 1; i <= shells; ++i) {
    const float h = static_cast<float>(i) / static_cast<float>(shells);
    layer(1, i, p.length * h, p.length * h);
    record(gl, tag ? tag : "shell", i, f.base, log);
    if (f.base > 0) gl.DrawArrays(GL_TRIANGLES, 0, f.base);
  }
  // 3. Fins after all shells: same state.
  if (f.fins > 0) {
    gl.Uniform1i(loc("u_mode"), 2);
    gl.Uniform1i(loc("u_fin"), 1);
    gl.Uniform1f(loc("u_offset"), p.length);
    record(gl, tag ? tag : "fin", 0, f.fins, log);
    gl.BindVertexArray(cache.fin_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, f.fins);
  }
  return pass.end_draw(g_buffer ? "G-buffer draw" : "draw");
}

// The G-buffer draw's layout: render_gbuffer's float32 with ids and world normals.
GBufferTextures gbuffer_layout(const gbuffer::Camera& cam, const FurPassParams& p) {
  GBufferTextures g;
  g.params.format = filters::GBufferFormat::Float32;
  g.params.ids = true;
  g.params.normals = gbuffer::NormalSpace::World;
  g.params.background_depth = p.background_depth;
  g.range = {static_cast<float>(cam.near_clip), static_cast<float>(cam.far_clip)};
  g.meta.width = cam.width;
  g.meta.height = cam.height;
  g.meta.normal_space = gbuffer::NormalSpace::World;
  g.meta.intrinsics = {cam.fx, cam.fy, cam.cx, cam.cy};
  return g;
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
    detail::FurPassCache& cache = ctx.cache().fur;
    const float fin_slab = fin_slab_texels(p);
    const std::string key = texture_key(p, fin_slab);
    const bool cached = cache.shells != 0 && cache.texture_key == key;  // on the GPU already
    Textures tex;
    if (cached) {
      tex.notes = cache.texture_notes;
      tex.notes.push_back(std::string(kName) + ": shell and fin textures reused (same strands, shells and fins as the last call)");
    } else {
      INKWELL_TRY(make_textures(p, fin_slab, tex).with_context(kName));
      if (p.fins) {
        tex.notes.push_back(std::string(kName) + ": fins show the strands within a slab of " + std::to_string(fin_slab) +
                            " texels" + (p.fin_slab_texels > 0 ? "" : " (a slice: the strand diameter)"));
      }
    }
    const int shells = cached ? cache.texture_levels - 1 : static_cast<int>(tex.shells.size()) - 1;
    const double tex_ms = ms_since(t0);
    t0 = Clock::now();
    detail::FurGeometry g;
    const detail::FinCull fins{p.fins, p.cull_fins, p.length};
    INKWELL_TRY(detail::build_fur_geometry(scene, camera, fins, p.texture_scale, g).with_context(kName));
    if (g.base.size() > static_cast<size_t>(INT_MAX) || g.fins.size() > static_cast<size_t>(INT_MAX))
      return Status::input_error(std::string(kName) + ": " + std::to_string(g.base.size() / 3) + " triangles exceed one draw");
    std::string light_note;
    const detail::Dir3 light = detail::resolve_light(scene, camera, p.light, light_note);
    const detail::Dir3 lv = detail::world_to_view(camera.view, light);
    Frame f;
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
    detail::MeshPass pass(ctx, kName);
    Programs programs;
    INKWELL_TRY(setup(pass, cache, p.gbuffer, programs));
    t0 = Clock::now();
    if (!cached) {
      cache.texture_key.clear();  // until the upload has succeeded
      INKWELL_TRY(upload_textures(pass, cache, tex));
      cache.texture_key = key;
      cache.texture_levels = static_cast<int>(tex.shells.size());
      cache.texture_notes = tex.notes;
    }
    t.textures_ms = tex_ms + ms_since(t0);
    t0 = Clock::now();
    INKWELL_TRY(pass.upload({{cache.base_vbo, g.base.data(), g.base.size() * sizeof(g.base[0])},
                             {cache.fin_vbo, g.fins.data(), g.fins.size() * sizeof(g.fins[0])}}));
    t.prepare_ms = geo_ms + ms_since(t0);
    t0 = Clock::now();
    FurResult res;
    const GBufferTextures layout = gbuffer_layout(camera, p);
    INKWELL_TRY(pass.targets(cache.color, camera.width, camera.height, &detail::kRgba32f, 1));
    if (p.gbuffer) {
      detail::TargetFormat formats[3];
      const int count = detail::gbuffer_target_formats(layout.params, formats);
      INKWELL_TRY(pass.targets(cache.gbuffer, camera.width, camera.height, formats, count));
    }
    INKWELL_TRY(draw(pass, cache, programs, p, shells, f, false, res.draws));
    t.draw_ms = ms_since(t0);
    t0 = Clock::now();
    std::vector<float> rgba;
    INKWELL_TRY(pass.read(cache.color, 0, rgba));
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
      INKWELL_TRY(draw(pass, cache, programs, p, shells, f, true, res.draws));
      detail::GBufferTexels texels;
      INKWELL_TRY(detail::read_gbuffer_targets(pass.gl(), ctx.cache(), detail::gbuffer_target_names(cache.gbuffer, true),
                                               layout, texels, kName));
      size_t non_finite = 0;  // made background; the fur notes do not count them
      INKWELL_TRY(detail::decode_gbuffer_targets(texels, layout, res.gbuffer, non_finite, kName));
      t.gbuffer_ms = ms_since(t0);
    }
    res.fin_edges = g.fin_edges;
    res.notes = std::move(tex.notes);
    for (auto& n : g.notes) res.notes.push_back(std::move(n));
    res.notes.push_back(std::string(kName) + ": " + std::to_string(shells) + " shells, " +
                        (p.fins ? std::to_string(g.fin_edges) + " fins" +
                                      (p.cull_fins ? " (" + std::to_string(g.culled_fins) + " edges seen face-on: no fin)" : "")
                                : std::string("fins off")) +
                        ", length " +
                        std::to_string(p.length) + "; " + light_note);
    if (p.fins && g.fin_edges + g.culled_fins == 0) res.notes.push_back(std::string(kName) + ": the scene has no edges: no fins");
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
