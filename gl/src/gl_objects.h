// Shader program building and float textures. Private to inkwell_gl; a Program needs its
// context current while it lives and when it dies (unless released to a PassCache).
#pragma once

#include "gl_api.h"
#include "pass_cache.h"

#include <inkwell/gbuffer/status.h>

#include <string>

namespace inkwell::gl::detail {

class Program {
 public:
  explicit Program(const GlApi& gl) : m_gl(gl) {}
  ~Program() {
    if (m_id) m_gl.DeleteProgram(m_id);
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  /// Compiles and links; the error names the stage and carries the driver's log.
  Status build(const char* name, const char* vertex_source, const char* fragment_source);
  /// Same with a geometry stage between them (silhouette_pass.cpp; GLSL 330 core has it).
  Status build(const char* name, const char* vertex_source, const char* geometry_source,
               const char* fragment_source);
  GLuint id() const { return m_id; }
  GLint uniform(const char* name) const { return m_gl.GetUniformLocation(m_id, name); }
  /// Hands the program over (to a PassCache); this holder no longer deletes it.
  GLuint release() {
    const GLuint id = m_id;
    m_id = 0;
    return id;
  }

 private:
  const GlApi& m_gl;
  GLuint m_id = 0;
};

/// An RGBA32F (or R32F/RG32F for 1/2 channels) w x h texture, NEAREST, CLAMP_TO_EDGE,
/// filled from `data` (rows bottom-up in GL terms = Plane row 0 first) or left undefined.
void define_float_texture(const GlApi& gl, GLuint tex, int w, int h, int channels, const float* data);

/// A w x h render-target texture of `internal` format (format/type describe the undefined
/// upload), NEAREST: integer targets need it and the passes read targets texel for texel.
void define_target_texture(const GlApi& gl, GLuint tex, int w, int h, GLint internal, GLenum format, GLenum type);

/// Binds `fbo` and attaches colours[0..count) as colour attachments 0..count-1, which become
/// the draw buffers in that order (count <= 4).
void attach_colours(const GlApi& gl, GLuint fbo, const GLuint* colours, int count);

/// ok when the framebuffer bound to GL_FRAMEBUFFER is complete, else an Internal error
/// "<what> (status 0x...)", `what` naming the pass ("sobel (gl): float framebuffer incomplete").
Status check_framebuffer_complete(const GlApi& gl, const std::string& what);

/// After defining w x h render targets: GL_OUT_OF_MEMORY is an Input error naming the size
/// ("<who>: out of memory for the 12000x12000 render targets ..."), like a std::bad_alloc of
/// the CPU path; any other GL error is Internal. Clears the flags.
Status check_target_allocation(const GlApi& gl, const char* who, int w, int h);

/// The program `key` of this context's cache, built on first use from the embedded shaders
/// `vertex` and `fragment` (gl/shaders/ file names) with `prelude` (defines, shared GLSL
/// functions) inserted right after the fragment shader's #version line.
Status cached_program(const GlApi& gl, PassCache& cache, const char* key, const char* vertex, const char* fragment,
                      const std::string& prelude, GLuint& out);

/// cached_program with a geometry shader `geometry` (a gl/shaders/ file name); `prelude` goes
/// after the #version line of every stage, so all three see the same defines.
Status cached_program(const GlApi& gl, PassCache& cache, const char* key, const char* vertex, const char* geometry,
                      const char* fragment, const std::string& prelude, GLuint& out);

/// ok, or an Internal error "<who>: OpenGL failed at <step>: GL error 0x0505 (...)"; clears the flags.
Status gl_check(const GlApi& gl, const char* who, const char* step);

/// GL_RED/GL_RG/GL_RGB/GL_RGBA for 1..4 channels.
GLenum pixel_format(int channels);

}  // namespace inkwell::gl::detail
