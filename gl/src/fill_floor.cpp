// blend_fill_floor (fur_pass.h): what blending `layers` full-screen layers costs on this
// context with the cheapest shader, the floor the shell loop's time is compared with.
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"

#include <inkwell/gl/fur_pass.h>

#include <chrono>
#include <string>

namespace inkwell::gl {

Status blend_fill_floor(Context& ctx, int width, int height, int layers, double& ms) {
  constexpr const char* kName = "blend_fill_floor";
  if (layers < 1 || layers > 4096) return Status::usage_error(std::string(kName) + ": layers must be in [1, 4096]");
  const SizeLimit lim = ctx.max_size();
  if (width < 1 || height < 1 || width > lim.width || height > lim.height)
    return Status::input_error(std::string(kName) + ": size outside the context's limit");
  INKWELL_TRY(ctx.make_current());
  const detail::GlApi& gl = ctx.api();
  GLuint prog = 0;
  INKWELL_TRY(detail::cached_program(gl, ctx.cache(), "fill.constant", "fullscreen.vert", "constant.frag", "", prog));
  GLuint tex = 0, fbo = 0, vao = 0;
  gl.GenTextures(1, &tex);
  gl.GenFramebuffers(1, &fbo);
  gl.GenVertexArrays(1, &vao);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  gl.DrawBuffers(1, buffers);
  const GLfloat zero[4] = {0, 0, 0, 0};
  gl.ClearBufferfv(GL_COLOR, 0, zero);
  gl.Viewport(0, 0, width, height);
  gl.Disable(GL_DEPTH_TEST);
  gl.UseProgram(prog);
  gl.Uniform4f(gl.GetUniformLocation(prog, "u_color"), 0.1f, 0.08f, 0.05f, 0.1f);  // premultiplied
  gl.BindVertexArray(vao);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl.Finish();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < layers; ++i) gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.Finish();
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  gl.Disable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ZERO);
  const Status st = detail::gl_check(gl, kName, "draw");
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteTextures(1, &tex);
  gl.DeleteVertexArrays(1, &vao);
  return st;
}

}  // namespace inkwell::gl
