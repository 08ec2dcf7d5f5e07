// over_textures: one fullscreen pass of gl/shaders/over.frag into the output texture.
#include "gl_api.h"
#include "gl_objects.h"
#include "pass_cache.h"

#include <inkwell/gl/blend_gl.h>

#include <sstream>
#include <string>

namespace inkwell::gl {

namespace {

constexpr const char* kName = "over (gl)";

std::string size_text(const Texture& t) { return std::to_string(t.width()) + "x" + std::to_string(t.height()); }

}  // namespace

Status over_textures(Context& ctx, const Texture& fg, const Texture& bg, const Texture& out) {
  if (fg.width() != bg.width() || fg.height() != bg.height() || out.width() != fg.width() ||
      out.height() != fg.height()) {
    return Status::input_error(std::string(kName) + ": image sizes differ (" + size_text(fg) + " vs " + size_text(bg) +
                               ", output " + size_text(out) + ")");
  }
  for (const Texture* t : {&fg, &bg, &out})
    if (t->internal_format() != GL_RGBA32F || &t->context() != &ctx) {
      return Status::internal_error(std::string(kName) + ": expects RGBA32F textures of this context");
    }
  if (&out == &fg || &out == &bg) return Status::internal_error(std::string(kName) + ": output is an input");
  INKWELL_TRY(ctx.make_current());
  const detail::GlApi& gl = ctx.api();
  detail::PassCache& cache = ctx.cache();
  GLuint prog = 0;
  INKWELL_TRY(detail::cached_program(gl, cache, "over", "fullscreen.vert", "over.frag", "", prog));
  detail::BlendPassCache& c = cache.blend;
  if (!c.vao) {
    gl.GenVertexArrays(1, &c.vao);  // core profile: a draw needs a bound VAO, even empty
    gl.GenFramebuffers(1, &c.fbo);
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, c.fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, out.name(), 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  gl.DrawBuffers(1, buffers);
  Status status;
  if (const GLenum s = gl.CheckFramebufferStatus(GL_FRAMEBUFFER); s != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream msg;
    msg << kName << ": framebuffer incomplete (status 0x" << std::hex << s << ")";
    status = Status::internal_error(msg.str());
  } else {
    gl.Disable(GL_BLEND);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Viewport(0, 0, out.width(), out.height());
    gl.UseProgram(prog);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, fg.name());
    gl.BindSampler(0, 0);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, bg.name());
    gl.BindSampler(1, 0);
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_fg"), 0);
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_bg"), 1);
    gl.BindVertexArray(c.vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.ActiveTexture(GL_TEXTURE0);
  }
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);  // no reference kept
  if (Status e = detail::gl_check(gl, kName, "draw"); !e.ok() && status.ok()) return e;
  return status;
}

}  // namespace inkwell::gl
