// evaluate_fur_formulas: fur_shading.glsl run by this context's GLSL on a list of cases, one
// fragment each (fullscreen.vert + fur_probe.frag into a 1 x N RGBA32F target), so tests compare
// the driver's float arithmetic against the CPU and a double reference.
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"

#include <inkwell/gl/fur_pass.h>

#include <sstream>
#include <string>
#include <vector>

namespace inkwell::gl {

namespace {
constexpr const char* kName = "evaluate_fur_formulas";
}  // namespace

Status evaluate_fur_formulas(Context& ctx, const std::vector<FurFormulaCase>& cases,
                             std::vector<std::array<float, 4>>& out) {
  const int n = static_cast<int>(cases.size());
  if (n == 0) {
    out.clear();
    return {};
  }
  if (cases.size() * 5 > 16384) return Status::usage_error(std::string(kName) + ": at most 3276 cases per call");
  INKWELL_TRY(ctx.make_current());
  const detail::GlApi& gl = ctx.api();
  detail::PassCache& pc = ctx.cache();
  GLuint prog = 0;
  INKWELL_TRY(detail::cached_program(gl, pc, "fur.probe", "fullscreen.vert", "fur_probe.frag",
                                     std::string(fur::fur_shading_glsl()) + "\n", prog));
  std::vector<float> texels;
  for (const FurFormulaCase& c : cases) {
    const float row[20] = {c.n[0], c.n[1], c.n[2], c.cos_angle, c.l[0], c.l[1], c.l[2], c.p, c.v[0], c.v[1],
                           c.v[2], c.d, c.lighting.kd, c.lighting.pd, c.lighting.ks, c.lighting.ps, c.d_max,
                           c.s_min, 0, 0};
    texels.insert(texels.end(), row, row + 20);
  }
  GLuint tex[2] = {0, 0}, fbo = 0, vao = 0;
  gl.GenTextures(2, tex);
  gl.GenFramebuffers(1, &fbo);
  gl.GenVertexArrays(1, &vao);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, tex[0]);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, n * 5, 1, 0, GL_RGBA, GL_FLOAT, texels.data());
  gl.BindTexture(GL_TEXTURE_2D, tex[1]);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, n, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[1], 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  gl.DrawBuffers(1, buffers);
  Status st;
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    st = Status::internal_error(std::string(kName) + ": framebuffer incomplete");
  } else {
    gl.Viewport(0, 0, n, 1);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
    gl.UseProgram(prog);
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_cases"), 0);
    gl.BindTexture(GL_TEXTURE_2D, tex[0]);
    gl.BindSampler(0, 0);
    gl.BindVertexArray(vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> rgba(static_cast<size_t>(n) * 4);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(0, 0, n, 1, GL_RGBA, GL_FLOAT, rgba.data());
    st = detail::gl_check(gl, kName, "draw and readback");
    if (st.ok()) {
      out.assign(cases.size(), {});
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < 4; ++k) out[i][k] = rgba[static_cast<size_t>(i) * 4 + k];
    }
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteTextures(2, tex);
  gl.DeleteVertexArrays(1, &vao);
  return st;
}

}  // namespace inkwell::gl
