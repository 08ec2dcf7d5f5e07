// GlStateGuard: the host's GL state that the ink passes touch, saved and restored (ink_gl.h
// lists it), and the neutral state the passes need in between.
#include "ink_gl_internal.h"

namespace inkwell::gl::detail {

namespace {

// Enables the passes must not inherit (a blend or a scissor would change every value written;
// an enabled clip distance that our vertex shader does not write would clip at random).
constexpr GLenum kEnables[kGuardEnables] = {
    GL_BLEND,          GL_DEPTH_TEST,     GL_STENCIL_TEST,   GL_SCISSOR_TEST,   GL_CULL_FACE,
    GL_RASTERIZER_DISCARD,                GL_COLOR_LOGIC_OP, GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1,
    GL_CLIP_DISTANCE2, GL_CLIP_DISTANCE3, GL_CLIP_DISTANCE4, GL_CLIP_DISTANCE5, GL_CLIP_DISTANCE6,
    GL_CLIP_DISTANCE7};
// Pixel store parameters gl::detect_ink sets for its uploads and readbacks.
constexpr GLenum kStore[8] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                              GL_PACK_ALIGNMENT,   GL_PACK_ROW_LENGTH,   GL_PACK_SKIP_ROWS,   GL_PACK_SKIP_PIXELS};

}  // namespace

GlStateGuard::GlStateGuard(const GlApi& gl) : m_gl(gl) {
  gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_draw_fbo);
  gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_read_fbo);
  gl.GetIntegerv(GL_VIEWPORT, m_viewport);
  gl.GetIntegerv(GL_CURRENT_PROGRAM, &m_program);
  gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vao);
  gl.GetIntegerv(GL_ACTIVE_TEXTURE, &m_active);
  for (int u = 0; u < kInkUnits; ++u) {
    gl.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
    gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &m_tex[u]);
    gl.GetIntegerv(GL_SAMPLER_BINDING, &m_sampler[u]);
  }
  gl.ActiveTexture(static_cast<GLenum>(m_active));
  gl.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &m_unpack_buffer);
  gl.GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &m_pack_buffer);
  for (int i = 0; i < 8; ++i) gl.GetIntegerv(kStore[i], &m_store[i]);
  gl.GetBooleanv(GL_COLOR_WRITEMASK, m_mask);
  for (int i = 0; i < kGuardEnables; ++i) m_enabled[i] = gl.IsEnabled(kEnables[i]) == GL_TRUE;
  GLint mode[2] = {GL_FILL, GL_FILL};
  gl.GetIntegerv(GL_POLYGON_MODE, mode);  // core: one mode for both faces
  m_polygon_mode = mode[0];
  // The state the passes need: plain writes of every channel, no buffer objects behind the
  // pixel transfers (a texture allocation with null data would read from a bound unpack buffer).
  for (GLenum e : kEnables) gl.Disable(e);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);  // GL_LINE would draw the fullscreen triangle's edges only
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int i = 0; i < 8; ++i)
    if (kStore[i] != GL_UNPACK_ALIGNMENT && kStore[i] != GL_PACK_ALIGNMENT) gl.PixelStorei(kStore[i], 0);
}

GlStateGuard::~GlStateGuard() {
  const GlApi& gl = m_gl;
  for (int i = 0; i < kGuardEnables; ++i) (m_enabled[i] ? gl.Enable : gl.Disable)(kEnables[i]);
  gl.ColorMask(m_mask[0], m_mask[1], m_mask[2], m_mask[3]);
  gl.PolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(m_polygon_mode));
  for (int i = 0; i < 8; ++i) gl.PixelStorei(kStore[i], m_store[i]);
  gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(m_unpack_buffer));
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(m_pack_buffer));
  for (int u = 0; u < kInkUnits; ++u) {
    gl.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
    gl.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(m_tex[u]));
    gl.BindSampler(static_cast<GLuint>(u), static_cast<GLuint>(m_sampler[u]));
  }
  gl.ActiveTexture(static_cast<GLenum>(m_active));
  gl.BindVertexArray(static_cast<GLuint>(m_vao));
  gl.UseProgram(static_cast<GLuint>(m_program));
  gl.Viewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_draw_fbo));
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(m_read_fbo));
}

}  // namespace inkwell::gl::detail
