// The mesh-pass skeleton (mesh_pass.h): the target format table, targets, draw state, read-back.
#include "mesh_pass.h"

#include "gl_objects.h"

#include <sstream>
#include <string>

namespace inkwell::gl::detail {

namespace {

struct FormatRow {
  TargetFormat f;
  size_t bytes;
};

constexpr TargetFormat kDepth{GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT};

// Every format a mesh pass renders, and R32F (the ink reads float planes).
constexpr FormatRow kFormats[] = {
    {kRgba32f, 16}, {kRgba16, 8}, {kRgba8, 4}, {{GL_R32F, GL_RED, GL_FLOAT}, 4}, {kR32ui, 4}, {kR8, 1}, {kDepth, 4},
};

const FormatRow* find_format(GLint internal) {
  for (const FormatRow& r : kFormats)
    if (r.f.internal == internal) return &r;
  return nullptr;
}

bool is_integer(const TargetFormat& f) { return f.format == GL_RED_INTEGER; }

}  // namespace

bool target_format(GLint internal, TargetFormat& out) {
  const FormatRow* r = find_format(internal);
  if (r) out = r->f;
  return r != nullptr;
}

int channels(const TargetFormat& f) { return f.format == GL_RGBA ? 4 : 1; }

size_t texel_bytes(GLint internal) {
  const FormatRow* r = find_format(internal);
  return r ? r->bytes : 0;
}

Status read_texels(const GlApi& gl, PassCache& cache, GLuint tex, int w, int h, const TargetFormat& f, void* dst,
                   const char* who) {
  if (!cache.read_fbo) gl.GenFramebuffers(1, &cache.read_fbo);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, cache.read_fbo);
  gl.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, w, h, f.format, f.type, dst);
  // Detached, so that deleting the texture later frees it at once.
  gl.FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
  return gl_check(gl, who, "glReadPixels");
}

void make_vertex_array(const GlApi& gl, GLuint& vao, GLuint& vbo, GLsizei stride,
                       std::initializer_list<VertexAttrib> attribs) {
  if (vao) {
    gl.BindVertexArray(vao);
    return;
  }
  gl.GenVertexArrays(1, &vao);
  gl.GenBuffers(1, &vbo);
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  GLuint index = 0;
  for (const VertexAttrib& a : attribs) {
    const void* offset = reinterpret_cast<const void*>(a.offset);
    if (a.type == GL_UNSIGNED_INT || a.type == GL_INT)
      gl.VertexAttribIPointer(index, a.size, a.type, stride, offset);
    else
      gl.VertexAttribPointer(index, a.size, a.type, GL_FALSE, stride, offset);
    gl.EnableVertexAttribArray(index++);
  }
}

void bind_textures(const GlApi& gl, std::initializer_list<std::pair<GLenum, GLuint>> textures) {
  GLuint unit = 0;
  for (const auto& [target, name] : textures) {
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(target, name);
    gl.BindSampler(unit++, 0);
  }
  gl.ActiveTexture(GL_TEXTURE0);
}

Status MeshPass::check(const char* step) const { return gl_check(m_gl, m_who, step); }

Status MeshPass::upload(std::initializer_list<VertexData> buffers, const char* step) {
  for (const VertexData& b : buffers) {
    if (!b.bytes) continue;
    m_gl.BindBuffer(GL_ARRAY_BUFFER, b.vbo);
    m_gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(b.bytes), b.data, GL_STREAM_DRAW);
  }
  m_gl.Finish();
  return check(step);
}

Status MeshPass::targets(MeshTargets& t, int w, int h, const TargetFormat* formats, int count) {
  const bool same_size = t.width == w && t.height == h;
  bool same = same_size && t.count == count;
  for (int i = 0; i < count && same; ++i) same = t.colour[i] && t.internal[i] == formats[i].internal;
  if (same) return {};
  t.width = t.height = 0;  // until every target is defined and the framebuffer complete
  if (!t.fbo) m_gl.GenFramebuffers(1, &t.fbo);
  m_gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  for (int i = 0; i < MeshTargets::kMaxColours; ++i) {
    if (i >= count) {
      m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, 0, 0);
      if (t.colour[i]) m_gl.DeleteTextures(1, &t.colour[i]);
      t.colour[i] = 0, t.internal[i] = 0;
      continue;
    }
    if (!t.colour[i]) m_gl.GenTextures(1, &t.colour[i]);
    else if (same_size && t.internal[i] == formats[i].internal) continue;
    define_target_texture(m_gl, t.colour[i], w, h, formats[i].internal, formats[i].format, formats[i].type);
    t.internal[i] = formats[i].internal;
    m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, t.colour[i], 0);
  }
  if (!t.depth || !same_size) {
    if (!t.depth) m_gl.GenTextures(1, &t.depth);
    define_target_texture(m_gl, t.depth, w, h, kDepth.internal, kDepth.format, kDepth.type);
    m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t.depth, 0);
  }
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
  m_gl.DrawBuffers(count, buffers);
  t.count = count;
  INKWELL_TRY(check_target_allocation(m_gl, m_who, w, h));
  const GLenum s = m_gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s != GL_FRAMEBUFFER_COMPLETE) {
    std::ostringstream msg;
    msg << m_who << ": framebuffer incomplete (status 0x" << std::hex << s << ")";
    return Status::internal_error(msg.str());
  }
  t.width = w, t.height = h;
  return {};
}

void MeshPass::begin_draw(const MeshTargets& t) {
  m_gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  m_gl.Viewport(0, 0, t.width, t.height);
  m_gl.Disable(GL_CULL_FACE);  // winding must not matter
  m_gl.Disable(GL_BLEND);
  m_gl.Disable(GL_SCISSOR_TEST);  // GL defaults, set anyway: the clear and the draw cover every pixel
  m_gl.Disable(GL_POLYGON_OFFSET_FILL);
  m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // the clears obey the masks
  m_gl.DepthMask(GL_TRUE);
  m_gl.Enable(GL_DEPTH_TEST);
  m_gl.DepthFunc(GL_GREATER);
  const GLfloat zero_f[4] = {0, 0, 0, 0};
  const GLuint zero_u[4] = {0, 0, 0, 0};
  for (int i = 0; i < t.count; ++i) {
    TargetFormat f;
    target_format(t.internal[i], f);
    if (is_integer(f)) m_gl.ClearBufferuiv(GL_COLOR, i, zero_u);
    else m_gl.ClearBufferfv(GL_COLOR, i, zero_f);
  }
  const GLfloat far_depth = 0;  // reversed: near / z, nothing is farther than 0
  m_gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
}

Status MeshPass::end_draw(const char* step) {
  m_gl.Finish();
  m_gl.Disable(GL_DEPTH_TEST);
  m_gl.Disable(GL_BLEND);
  m_gl.BlendFunc(GL_ONE, GL_ZERO);
  m_gl.DepthMask(GL_TRUE);
  m_gl.Disable(GL_POLYGON_OFFSET_FILL);
  m_gl.PolygonOffset(0.f, 0.f);
  return check(step);
}

std::shared_ptr<Texture> MeshPass::hand_over(MeshTargets& t, int i) {
  auto tex = std::make_shared<Texture>(m_ctx, t.colour[i], t.width, t.height, static_cast<unsigned>(t.internal[i]));
  m_gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  m_gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, 0, 0);
  t.colour[i] = 0, t.internal[i] = 0;
  return tex;
}

Status check_texture(Context& ctx, const Texture* t, int w, int h, GLint internal, const char* field,
                     const char* who) {
  const std::string at = std::string(who) + ": " + field;
  if (!t) return Status::usage_error(at + " is null");
  if (&t->context() != &ctx) return Status::usage_error(at + " was made on another context");
  if (t->width() != w || t->height() != h) {
    return Status::usage_error(at + " is " + std::to_string(t->width()) + "x" + std::to_string(t->height()) +
                               ", expected " + std::to_string(w) + "x" + std::to_string(h));
  }
  if (static_cast<GLint>(t->internal_format()) != internal) {
    std::ostringstream msg;
    msg << at << " has format 0x" << std::hex << t->internal_format() << ", expected 0x" << internal;
    return Status::usage_error(msg.str());
  }
  return {};
}

void delete_targets(const GlApi& gl, MeshTargets& t) {
  gl.DeleteTextures(MeshTargets::kMaxColours, t.colour);
  gl.DeleteTextures(1, &t.depth);
  gl.DeleteFramebuffers(1, &t.fbo);
  t = MeshTargets{};
}

}  // namespace inkwell::gl::detail
