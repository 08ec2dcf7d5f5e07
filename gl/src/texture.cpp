// gl::Texture (pass_textures.h): a texture the graph owns, and the read-back of an RGBA32F one.
#include "gl_api.h"
#include "gl_objects.h"

#include <inkwell/gl/pass_textures.h>

#include <string>

namespace inkwell::gl {

static_assert(kTextureRgba32F == GL_RGBA32F, "pass_textures.h names GL_RGBA32F");

namespace {

struct TexelFormat {
  GLenum format = 0, type = 0;
  size_t bytes = 0;
};

// What an undefined upload of `internal` names, and its bytes per texel; {} if not one of ours.
TexelFormat texel_format(unsigned internal) {
  switch (internal) {
    case GL_RGBA32F: return {GL_RGBA, GL_FLOAT, 16};
    case GL_RGBA16: return {GL_RGBA, GL_UNSIGNED_SHORT, 8};
    case GL_RGBA8: return {GL_RGBA, GL_UNSIGNED_BYTE, 4};
    case GL_R32F: return {GL_RED, GL_FLOAT, 4};
    case GL_R32UI: return {GL_RED_INTEGER, GL_UNSIGNED_INT, 4};
    case GL_R8: return {GL_RED, GL_UNSIGNED_BYTE, 1};
    case GL_DEPTH_COMPONENT32F: return {GL_DEPTH_COMPONENT, GL_FLOAT, 4};
    default: return {};
  }
}

}  // namespace

Texture::Texture(Context& context, unsigned name, int width, int height, unsigned internal_format)
    : m_context(context), m_name(name), m_width(width), m_height(height), m_internal(internal_format) {}

Texture::~Texture() {
  if (!m_name || !m_context.make_current().ok()) return;  // a context that cannot be made current is gone
  const GLuint name = m_name;
  m_context.api().DeleteTextures(1, &name);
}

Expected<std::shared_ptr<Texture>> Texture::make(Context& context, int width, int height, unsigned internal_format,
                                                 const char* who) {
  const TexelFormat f = texel_format(internal_format);
  if (!f.bytes) return Status::internal_error(std::string(who) + ": texture format not supported by gl::Texture");
  INKWELL_TRY(context.make_current());
  const detail::GlApi& gl = context.api();
  GLuint name = 0;
  gl.GenTextures(1, &name);
  auto texture = std::make_shared<Texture>(context, name, width, height, internal_format);
  detail::define_target_texture(gl, name, width, height, static_cast<GLint>(internal_format), f.format, f.type);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  INKWELL_TRY(detail::check_target_allocation(gl, who, width, height));
  return texture;
}

size_t Texture::bytes() const {
  return static_cast<size_t>(m_width) * static_cast<size_t>(m_height) * texel_format(m_internal).bytes;
}

Expected<std::shared_ptr<Texture>> upload_rgba(Context& ctx, const PlaneF& rgba, const char* who) {
  if (rgba.channels != 4 || rgba.empty()) return Status::internal_error(std::string(who) + ": expects an RGBA plane");
  auto made = Texture::make(ctx, rgba.width, rgba.height, GL_RGBA32F, who);
  if (!made) return made.status();
  const detail::GlApi& gl = ctx.api();
  gl.BindTexture(GL_TEXTURE_2D, (*made)->name());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, rgba.width, rgba.height, GL_RGBA, GL_FLOAT, rgba.data.data());
  INKWELL_TRY(detail::gl_check(gl, who, "texture upload"));
  return made;
}

Status read_back(Context& ctx, const Texture& rgba, PlaneF& out) {
  constexpr const char* kWho = "read back (gl)";
  if (rgba.internal_format() != GL_RGBA32F) return Status::internal_error(std::string(kWho) + ": not an RGBA32F texture");
  INKWELL_TRY(ctx.make_current());
  const detail::GlApi& gl = ctx.api();
  PlaneF plane(rgba.width(), rgba.height(), 4);
  GLuint fbo = 0;
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, rgba.name(), 0);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, rgba.width(), rgba.height(), GL_RGBA, GL_FLOAT, plane.data.data());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.DeleteFramebuffers(1, &fbo);
  INKWELL_TRY(detail::gl_check(gl, kWho, "glReadPixels"));
  out = std::move(plane);
  return {};
}

}  // namespace inkwell::gl
