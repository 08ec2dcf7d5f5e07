// The ink passes (gl/shaders/ink_*.frag) shared by gl::detect_ink and detect_ink_textures, and
// the textures and framebuffers they draw into.
#include "gl_objects.h"
#include "ink_gl_internal.h"
#include "shaders.h"

#include <inkwell/filters/ink_plan.h>
#include <inkwell/filters/kernels.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

namespace {

// One pass: its program and the framebuffer's attachments (kSurface ... slots).
struct PassSpec {
  const char* name;  // programs["ink.<name>"], shader ink_<name>.frag
  InkFbo fbo;
  std::vector<InkTex> targets;
};
const PassSpec kPasses[] = {
    {"prepare", kFboPrepare, {kSurface, kDepthTex}},
    {"filter_x", kFboFilterX, {kX0, kX1, kX2, kX3}},
    {"filter_y", kFboFilterY, {kY}},
    {"classify", kFboClassify, {kClass}},
    {"vote", kFboVote, {kY}},
    {"stroke_v", kFboStrokeV, {kX0, kX1}},
    {"stroke_h", kFboStrokeH, {kX2, kX3}},
    {"compose", kFboOut, {}},
};

// Every ink pass gets the shared rules (filters::ink_rules_glsl) right after its #version line;
// `defines` (e.g. "INK_UINT_IDS") make a variant of the pass, cached under its own key.
Status program(const GlApi& gl, PassCache& cache, const char* name, GLuint& out, const char* define = nullptr) {
  const std::string key = std::string("ink.") + name + (define ? std::string(".") + define : "");
  const std::string frag = std::string("ink_") + name + ".frag";
  const std::string prelude = (define ? std::string("#define ") + define + " 1\n" : "") + filters::ink_rules_glsl() + "\n";
  return cached_program(gl, cache, key.c_str(), "fullscreen.vert", frag.c_str(), prelude, out);
}

// Uniform setters by name (a name the compiler dropped has location -1, which GL ignores).
struct Uniforms {
  const GlApi* gl;
  GLuint prog;
  GLint at(const char* n) const { return gl->GetUniformLocation(prog, n); }
  void i(const char* n, int v) const { gl->Uniform1i(at(n), v); }
  void f(const char* n, float v) const { gl->Uniform1f(at(n), v); }
  // Doubles exist only in programs compiled with GL_ARB_gpu_shader_fp64 (absent: location -1,
  // and the entry point may not be callable at all on such a context).
  void d(const char* n, double v) const {
    if (const GLint l = at(n); l >= 0 && gl->Uniform1d) gl->Uniform1d(l, v);
  }
  void d4(const char* n, double x, double y, double z, double w) const {
    if (const GLint l = at(n); l >= 0 && gl->Uniform4d) gl->Uniform4d(l, x, y, z, w);
  }
  void fv(const char* n, const std::vector<float>& v) const {
    if (!v.empty()) gl->Uniform1fv(at(n), static_cast<GLsizei>(v.size()), v.data());
  }
  void tex(const char* n, int unit, GLuint t) const {
    gl->ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    gl->BindTexture(GL_TEXTURE_2D, t);
    i(n, unit);
  }
};

// Binds the pass's program and framebuffer; the caller sets uniforms, then draw().
Uniforms begin(const GlApi& gl, PassCache& cache, InkFbo fbo, GLuint prog) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, cache.ink.fbo[fbo]);
  gl.UseProgram(prog);
  return Uniforms{&gl, prog};
}

void draw(const GlApi& gl) { gl.DrawArrays(GL_TRIANGLES, 0, 3); }

// Pass 1: the sources into kSurface (normal, valid) and kDepthTex (1/z, z, ids).
void prepare_pass(const GlApi& gl, PassCache& cache, GLuint prog, const InkSources& src) {
  Uniforms u = begin(gl, cache, kFboPrepare, prog);
  u.i("u_packed", src.packed ? 1 : 0);
  u.tex("u_depth", 0, src.depth);
  u.i("u_depth_channel", src.depth_channel);
  u.tex("u_normal", 1, src.normal);
  u.tex("u_code", 2, src.packed);
  u.tex("u_valid", 3, src.valid);
  u.tex("u_object", 4, src.object);
  u.tex("u_material", 5, src.material);
  u.i("u_has_depth", src.depth ? 1 : 0);
  u.i("u_has_normal", src.normal ? 1 : 0);
  u.i("u_has_valid", src.valid ? 1 : 0);
  u.i("u_has_object", src.object ? 1 : 0);
  u.i("u_has_material", src.material ? 1 : 0);
  u.f("u_cutoff", src.background_depth);
  u.f("u_code_max", src.code_max);
  const double near_d = src.range.near_depth, far_d = src.range.far_depth;
  u.f("u_near", static_cast<float>(near_d));
  u.f("u_far", static_cast<float>(far_d));
  u.f("u_log_far", far_d > 0 ? static_cast<float>(std::log(far_d)) : 0.f);
  u.f("u_log_ratio", near_d > 0 && far_d > near_d ? static_cast<float>(std::log(far_d / near_d)) : 0.f);
  draw(gl);
}

// Passes 2 and 3: the separable filters, row then column, with the taps the CPU's band
// filters use (filters/src/depth_edges.cpp, normal_edges.cpp).
void filter_passes(const GlApi& gl, PassCache& cache, GLuint prog_x, GLuint prog_y, const InkPassInputs& in,
                   const filters::SeparableKernel& kern) {
  const InkPassCache& c = cache.ink;
  const filters::InkParams& p = in.params;
  const std::vector<float> smooth_n = filters::normalized_smoothing(kern);
  const filters::DerivativeHalves halves = filters::derivative_halves(kern, p.crease_span_px);
  for (int pass = 1; pass <= 2; ++pass) {
    Uniforms u = begin(gl, cache, pass == 1 ? kFboFilterX : kFboFilterY, pass == 1 ? prog_x : prog_y);
    if (pass == 1) {
      u.tex("u_surface", 0, c.tex[kSurface]);
      u.tex("u_depth", 1, c.tex[kDepthTex]);
    } else {
      u.tex("u_x_depth", 0, c.tex[kX0]);
      u.tex("u_x_plus", 1, c.tex[kX1]);
      u.tex("u_x_minus", 2, c.tex[kX2]);
      u.tex("u_x_smooth", 3, c.tex[kX3]);
      const double cos_t = filters::crease_cos(p.crease_deg);
      u.f("u_cos", static_cast<float>(cos_t));
      u.d("u_cos2_d", cos_t * cos_t);
    }
    u.i("u_r", kern.radius());
    u.i("u_span", p.crease_span_px);
    u.fv("u_second", kern.second);
    u.fv("u_smooth_n", smooth_n);
    u.fv("u_smooth", kern.smoothing);
    u.fv("u_plus", halves.plus);
    u.fv("u_minus", halves.minus);
    u.i("u_do_depth", in.plan.depth_jumps ? 1 : 0);
    u.i("u_do_normal", in.plan.run(filters::EdgeType::Crease) ? 1 : 0);
    draw(gl);
  }
}

// Pass 4: each pixel's edge type (and the filters' overflow bits) into kClass.
void classify_pass(const GlApi& gl, PassCache& cache, GLuint prog, const InkPassInputs& in, int radius) {
  using filters::EdgeType;
  const InkPassCache& c = cache.ink;
  const filters::InkPlan& plan = in.plan;
  const gbuffer::Intrinsics& k = in.camera;
  Uniforms u = begin(gl, cache, kFboClassify, prog);
  u.tex("u_surface", 0, c.tex[kSurface]);
  u.tex("u_depth", 1, c.tex[kDepthTex]);
  u.tex("u_y", 2, c.tex[kY]);
  u.i("u_r", radius);
  u.i("u_span", in.params.crease_span_px);
  u.f("u_depth_rel", plan.depth_rel);
  u.i("u_sil_or_border", plan.depth_jumps ? 1 : 0);
  u.i("u_silhouette", plan.run(EdgeType::Silhouette) ? 1 : 0);
  u.i("u_border_ok", plan.run(EdgeType::Border) ? 1 : 0);
  u.i("u_crease", plan.run(EdgeType::Crease) ? 1 : 0);
  u.i("u_material", plan.run(EdgeType::Material) ? 1 : 0);
  u.i("u_object", plan.run(EdgeType::Object) ? 1 : 0);
  u.i("u_has_depth", plan.depth_orders ? 1 : 0);
  u.f("u_facing", in.params.border_facing);
  gl.Uniform4f(gl.GetUniformLocation(prog, "u_camera"), static_cast<float>(k.fx), static_cast<float>(k.fy),
               static_cast<float>(k.cx), static_cast<float>(k.cy));
  u.d4("u_camera_d", k.fx, k.fy, k.cx, k.cy);
  u.i("u_flip_rows", in.flip_rows ? 1 : 0);
  draw(gl);
}

// Pass 4b: silhouette or border by the neighbours' vote, into kY.
void vote_pass(const GlApi& gl, PassCache& cache, GLuint prog, const InkPassInputs& in) {
  using filters::EdgeType;
  Uniforms u = begin(gl, cache, kFboVote, prog);
  u.tex("u_class", 0, cache.ink.tex[kClass]);
  u.i("u_vote", in.plan.run(EdgeType::Silhouette) && in.plan.run(EdgeType::Border) ? 1 : 0);
  draw(gl);
}

// Passes 5 and 6: the styled masks, vertical then horizontal.
void stroke_passes(const GlApi& gl, PassCache& cache, GLuint prog_v, GLuint prog_h, const InkPassInputs& in) {
  const InkPassCache& c = cache.ink;
  Uniforms u = begin(gl, cache, kFboStrokeV, prog_v);
  u.tex("u_class", 0, c.tex[kY]);  // pass 4b's voted types
  u.i("u_radius", in.plan.stroke_radius);
  draw(gl);
  u = begin(gl, cache, kFboStrokeH, prog_h);
  u.tex("u_dy14", 0, c.tex[kX0]);
  u.tex("u_dy5", 1, c.tex[kX1]);
  u.tex("u_depth", 2, c.tex[kDepthTex]);
  u.i("u_radius", in.plan.stroke_radius);
  u.f("u_width", in.params.width_px);
  u.f("u_ref_depth", in.params.width_ref_depth);
  u.i("u_scaled", in.plan.scaled_width ? 1 : 0);
  draw(gl);
}

}  // namespace

std::string ink_gl_error(const GlApi& gl, const char* step) {
  const std::string e = gl_error_text(gl);
  return e.empty() ? e : std::string("ink (gl): OpenGL failed at ") + step + ": " + e;
}

Status ensure_ink_targets(const GlApi& gl, PassCache& cache, int w, int h) {
  InkPassCache& c = cache.ink;
  if (!c.vao) {
    gl.GenVertexArrays(1, &c.vao);  // core profile: a draw needs a bound VAO, even empty
    gl.GenTextures(InkPassCache::kTextures, c.tex);
    gl.GenFramebuffers(InkPassCache::kFramebuffers, c.fbo);
    gl.GenSamplers(1, &c.sampler);
    // Over the host's textures: texelFetch ignores filtering, but completeness does not
    // (a mipmap MIN_FILTER on a texture without mipmaps would read 0), and neither does compare mode.
    gl.SamplerParameteri(c.sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.SamplerParameteri(c.sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.SamplerParameteri(c.sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.SamplerParameteri(c.sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.SamplerParameteri(c.sampler, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  }
  for (const PassSpec& pass : kPasses) {
    GLuint prog = 0;
    INKWELL_TRY(program(gl, cache, pass.name, prog));
  }
  if (c.width == w && c.height == h) return {};
  c.width = c.height = 0;  // until every texture is defined and every framebuffer complete
  for (int t = kSurface; t <= kClass; ++t) define_float_texture(gl, c.tex[t], w, h, 4, nullptr);
  for (const PassSpec& pass : kPasses) {
    std::vector<GLuint> names;
    for (InkTex t : pass.targets) names.push_back(c.tex[t]);
    if (names.empty()) continue;
    attach_colours(gl, c.fbo[pass.fbo], names.data(), static_cast<int>(names.size()));
    INKWELL_TRY(check_framebuffer_complete(gl, "ink (gl): float framebuffer incomplete"));
  }
  if (const std::string e = ink_gl_error(gl, "texture allocation"); !e.empty()) return Status::input_error(e);
  c.width = w;
  c.height = h;
  return {};
}

Status run_ink_passes(const GlApi& gl, PassCache& cache, const InkPassInputs& in) {
  const InkPassCache& c = cache.ink;
  GLuint prog[7];  // kPasses before compose
  for (int i = 0; i < 7; ++i) INKWELL_TRY(program(gl, cache, kPasses[i].name, prog[i]));
  if (in.sources.integer_ids) INKWELL_TRY(program(gl, cache, kPasses[0].name, prog[0], "INK_UINT_IDS"));
  gl.BindVertexArray(c.vao);
  gl.Viewport(0, 0, in.width, in.height);
  for (int u = 0; u < kInkUnits; ++u) gl.BindSampler(static_cast<GLuint>(u), c.sampler);
  const filters::SeparableKernel kern = filters::kernel_weights(in.params.kernel);
  prepare_pass(gl, cache, prog[0], in.sources);
  filter_passes(gl, cache, prog[1], prog[2], in, kern);
  classify_pass(gl, cache, prog[3], in, kern.radius());
  vote_pass(gl, cache, prog[4], in);
  stroke_passes(gl, cache, prog[5], prog[6], in);
  if (const std::string e = ink_gl_error(gl, "the ink passes"); !e.empty()) return Status::internal_error(e);
  return {};
}

Status compose_ink(const GlApi& gl, PassCache& cache, GLuint texture, int mode, const float colors[][3], int w,
                   int h) {
  GLuint prog = 0;
  INKWELL_TRY(program(gl, cache, "compose", prog));
  const InkPassCache& c = cache.ink;
  gl.BindFramebuffer(GL_FRAMEBUFFER, c.fbo[kFboOut]);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  gl.DrawBuffers(1, buffers);
  const GLenum s = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  Status status;
  if (s != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream msg;
    msg << "ink (gl): output texture " << texture << " is not colour-renderable (framebuffer status 0x" << std::hex
        << s << ")";
    status = Status::input_error(msg.str());
  } else {
    gl.BindVertexArray(c.vao);
    gl.Viewport(0, 0, w, h);
    Uniforms u = begin(gl, cache, kFboOut, prog);
    u.tex("u_s123", 0, c.tex[kX2]);
    u.tex("u_s45", 1, c.tex[kX3]);
    u.i("u_mode", mode);
    gl.Uniform3fv(gl.GetUniformLocation(prog, "u_colors"), filters::kEdgeTypeCount, &colors[0][0]);
    draw(gl);
  }
  // Let go of the host's texture: our framebuffer must not keep a reference to it.
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
  if (const std::string e = ink_gl_error(gl, "compose"); !e.empty() && status.ok()) return Status::internal_error(e);
  return status;
}

}  // namespace inkwell::gl::detail
