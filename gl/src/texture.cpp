// gl::Texture (pass_textures.h): a texture the graph owns, and the read-back of an RGBA32F one.
#include "gl_api.h"
#include "gl_objects.h"
#include "mesh_pass.h"

#include <inkwell/gl/pass_textures.h>

#include <string>

namespace inkwell::gl {

static_assert(kTextureRgba32F == GL_RGBA32F, "pass_textures.h names GL_RGBA32F");

Texture::Texture(Context& context, unsigned name, int width, int height, unsigned internal_format)
    : m_context(context), m_name(name), m_width(width), m_height(height), m_internal(internal_format) {}

Texture::~Texture() {
  if (!m_name || !m_context.make_current().ok()) return;  // a context that cannot be made current is gone
  const GLuint name = m_name;
  m_context.api().DeleteTextures(1, &name);
}

Expected<std::shared_ptr<Texture>> Texture::make(Context& context, int width, int height, unsigned internal_format,
                                                 const char* who) {
  detail::TargetFormat f;
  if (!detail::target_format(static_cast<GLint>(internal_format), f))
    return Status::internal_error(std::string(who) + ": texture format not supported by gl::Texture");
  INKWELL_TRY(context.make_current());
  const detail::GlApi& gl = context.api();
  GLuint name = 0;
  gl.GenTextures(1, &name);
  auto texture = std::make_shared<Texture>(context, name, width, height, internal_format);
  detail::define_target_texture(gl, name, width, height, f.internal, f.format, f.type);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  INKWELL_TRY(detail::check_target_allocation(gl, who, width, height));
  return texture;
}

size_t Texture::bytes() const {
  return static_cast<size_t>(m_width) * static_cast<size_t>(m_height) *
         detail::texel_bytes(static_cast<GLint>(m_internal));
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
  PlaneF plane(rgba.width(), rgba.height(), 4);
  INKWELL_TRY(detail::read_texels(ctx.api(), ctx.cache(), rgba.name(), rgba.width(), rgba.height(), detail::kRgba32f,
                                  plane.data.data(), kWho));
  out = std::move(plane);
  return {};
}

}  // namespace inkwell::gl
