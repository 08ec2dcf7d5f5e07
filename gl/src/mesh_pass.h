// The skeleton every mesh pass (G-buffer, toon, silhouettes, fur) configures, private to
// inkwell_gl: vertex arrays and their upload, a framebuffer of colour targets over a reversed
// float depth buffer (kept in the context's cache, or handed over as Textures), the state and
// clears every mesh draw starts from, and the read-back of one texture. A pass adds only its
// programs, uniforms and draw calls.
#pragma once

#include "gl_api.h"
#include "pass_cache.h"

#include <inkwell/gbuffer/status.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/pass_textures.h>

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace inkwell::gl::detail {

/// A texture's sized format and the client format/type it is defined, cleared and read with.
struct TargetFormat {
  GLint internal = 0;
  GLenum format = 0;
  GLenum type = 0;
};
constexpr TargetFormat kRgba32f{GL_RGBA32F, GL_RGBA, GL_FLOAT};
constexpr TargetFormat kRgba16{GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT};
constexpr TargetFormat kRgba8{GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
constexpr TargetFormat kR32ui{GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT};
constexpr TargetFormat kR8{GL_R8, GL_RED, GL_UNSIGNED_BYTE};

/// The TargetFormat of a sized internal format a mesh pass renders or Texture::make accepts;
/// false for any other.
bool target_format(GLint internal, TargetFormat& out);
/// Values per texel as read back (4 for RGBA, else 1).
int channels(const TargetFormat& f);
/// Bytes per texel of GPU memory (0 for a format target_format rejects).
size_t texel_bytes(GLint internal);

/// Reads texture `tex` (w x h, format f, level 0) into dst, row 0 = texel row 0, through the
/// cache's read framebuffer. Internal error naming `who` on a GL failure.
Status read_texels(const GlApi& gl, PassCache& cache, GLuint tex, int w, int h, const TargetFormat& f, void* dst,
                   const char* who);

/// One attribute of an interleaved vertex record; its index is its place in the list. Integer
/// types are bound with glVertexAttribIPointer.
struct VertexAttrib {
  GLint size;
  GLenum type;
  size_t offset;
};

/// Creates `vao` and `vbo` once (0 = not yet) with `stride` and `attribs`; leaves the VAO bound.
void make_vertex_array(const GlApi& gl, GLuint& vao, GLuint& vbo, GLsizei stride,
                       std::initializer_list<VertexAttrib> attribs);

/// What a vertex buffer receives (nothing when bytes is 0).
struct VertexData {
  GLuint vbo;
  const void* data;
  size_t bytes;
};

/// Binds textures[i] = (target, name) at unit i with no sampler object (one left bound by another
/// pass would override the textures' own filtering); unit 0 stays active.
void bind_textures(const GlApi& gl, std::initializer_list<std::pair<GLenum, GLuint>> textures);

/// Keep: the targets stay in the context's cache for the next call (read back at once). HandOver:
/// they are given away as Textures, and the next call defines fresh ones.
enum class TargetUse { Keep, HandOver };

class MeshPass {
 public:
  /// ctx must be current. `who` names the pass in every error ("render_gbuffer").
  MeshPass(Context& ctx, const char* who) : m_ctx(ctx), m_gl(ctx.api()), m_who(who) {}

  const GlApi& gl() const { return m_gl; }
  Context& context() const { return m_ctx; }
  const char* who() const { return m_who; }
  /// ok, or an Internal error "<who>: OpenGL failed at <step>: ..."; clears the flags.
  Status check(const char* step) const;

  /// glBufferData of every buffer (GL_STREAM_DRAW), then glFinish, so that the upload is timed
  /// apart from the draw.
  Status upload(std::initializer_list<VertexData> buffers, const char* step = "vertex upload");

  /// Makes t hold `count` colour targets of `formats` (draw buffers 0..count-1) and the depth
  /// buffer, all w x h: nothing to do when they already do; else what differs (or was handed
  /// over) is defined anew, attached and the framebuffer checked. Errors: check_target_allocation's,
  /// or (Internal) "<who>: framebuffer incomplete (status 0x...)".
  Status targets(MeshTargets& t, int w, int h, const TargetFormat* formats, int count);

  /// Binds t's framebuffer and viewport, sets the state every mesh draw starts from (no cull,
  /// blend, scissor or polygon offset; colour and depth writes on; depth test GREATER, as
  /// depth is reversed) and clears every colour target to 0 and the depth to 0 (= farthest).
  void begin_draw(const MeshTargets& t);

  /// glFinish, then the context's defaults for the other passes (depth test and blending off,
  /// BlendFunc(ONE, ZERO), depth writes on, polygon offset 0) and check(step).
  Status end_draw(const char* step = "draw");

  /// Colour target i of t into out (resized to width * height * channels).
  template <class T>
  Status read(const MeshTargets& t, int i, std::vector<T>& out) {
    TargetFormat f;
    target_format(t.internal[i], f);
    out.resize(static_cast<size_t>(t.width) * static_cast<size_t>(t.height) * static_cast<size_t>(channels(f)));
    return read_texels(m_gl, m_ctx.cache(), t.colour[i], t.width, t.height, f, out.data(), m_who);
  }

  /// Gives colour target i of t away as a Texture (detached from t's framebuffer; t defines a
  /// fresh one on its next targets() call).
  std::shared_ptr<Texture> hand_over(MeshTargets& t, int i);

 private:
  Context& m_ctx;
  const GlApi& m_gl;
  const char* m_who;
};

/// ok, or a Usage error "<who>: <field> is null" (or made on another context, of another size
/// or format than w x h `internal`): what a read_back checks before it reads.
Status check_texture(Context& ctx, const Texture* t, int w, int h, GLint internal, const char* field, const char* who);

/// Deletes every name t holds (HostContext: the host's context outlives ours) and zeroes t.
void delete_targets(const GlApi& gl, MeshTargets& t);

}  // namespace inkwell::gl::detail
