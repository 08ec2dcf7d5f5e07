#include "gl_objects.h"

#include "shaders.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace inkwell::gl::detail {

namespace {

std::string shader_log(const GlApi& gl, GLuint shader) {
  GLint n = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &n);
  std::vector<char> log(static_cast<size_t>(n > 0 ? n : 1), '\0');
  gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

// Returns 0 and sets `error` on failure.
GLuint compile(const GlApi& gl, GLenum stage, const char* source, std::string& error) {
  const GLuint s = gl.CreateShader(stage);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    error = shader_log(gl, s);
    gl.DeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

namespace {

struct Stage {
  GLenum type;
  const char* source;
  const char* label;  // "vertex", "geometry", "fragment" (for the error)
};

// Compiles every stage, links them into `id`; the error names the program and the stage.
template <size_t N>
Status link_stages(const GlApi& gl, const char* name, const Stage (&stages)[N], GLuint& id) {
  for (const Stage& st : stages)
    if (!st.source) return Status::internal_error(std::string("OpenGL: ") + name + ": shader source not embedded");
  std::string error;
  GLuint shaders[N] = {};
  for (size_t i = 0; i < N; ++i) {
    shaders[i] = compile(gl, stages[i].type, stages[i].source, error);
    if (!shaders[i]) {
      for (size_t j = 0; j < i; ++j) gl.DeleteShader(shaders[j]);
      return Status::internal_error(std::string("OpenGL: ") + name + ": " + stages[i].label + " shader: " + error);
    }
  }
  id = gl.CreateProgram();
  for (GLuint sh : shaders) gl.AttachShader(id, sh);
  gl.LinkProgram(id);
  for (GLuint sh : shaders) gl.DeleteShader(sh);
  GLint ok = 0;
  gl.GetProgramiv(id, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    gl.GetProgramiv(id, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(static_cast<size_t>(n > 0 ? n : 1), '\0');
    gl.GetProgramInfoLog(id, static_cast<GLsizei>(log.size()), nullptr, log.data());
    return Status::internal_error(std::string("OpenGL: ") + name + ": link: " + log.data());
  }
  return {};
}

// The embedded shader `file` with `prelude` right after its #version line; false if not embedded.
bool with_prelude(const char* file, const std::string& prelude, std::string& text) {
  const char* src = shader_source(file);
  if (!src) return false;
  text = src;
  const size_t eol = text.find('\n');
  text.insert(eol == std::string::npos ? text.size() : eol + 1, prelude);
  return true;
}

}  // namespace

Status Program::build(const char* name, const char* vertex_source, const char* fragment_source) {
  const Stage stages[] = {{GL_VERTEX_SHADER, vertex_source, "vertex"}, {GL_FRAGMENT_SHADER, fragment_source, "fragment"}};
  return link_stages(m_gl, name, stages, m_id);
}

Status Program::build(const char* name, const char* vertex_source, const char* geometry_source,
                      const char* fragment_source) {
  const Stage stages[] = {{GL_VERTEX_SHADER, vertex_source, "vertex"},
                          {GL_GEOMETRY_SHADER, geometry_source, "geometry"},
                          {GL_FRAGMENT_SHADER, fragment_source, "fragment"}};
  return link_stages(m_gl, name, stages, m_id);
}

GLenum pixel_format(int channels) {
  switch (channels) {
    case 1: return GL_RED;
    case 2: return GL_RG;
    case 3: return GL_RGB;
    default: return GL_RGBA;
  }
}

void define_target_texture(const GlApi& gl, GLuint tex, int w, int h, GLint internal, GLenum format, GLenum type) {
  gl.BindTexture(GL_TEXTURE_2D, tex);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
}

Status check_target_allocation(const GlApi& gl, const char* who, int w, int h) {
  const std::string e = gl_error_text(gl);
  if (e.empty()) return {};
  if (e.find("GL_OUT_OF_MEMORY") != std::string::npos) {
    return Status::input_error(std::string(who) + ": out of memory for the " + std::to_string(w) + "x" +
                               std::to_string(h) + " render targets (the GL driver could not allocate them: " + e +
                               ")");
  }
  return Status::internal_error(std::string(who) + ": OpenGL failed at render target allocation: " + e);
}

void attach_colours(const GlApi& gl, GLuint fbo, const GLuint* colours, int count) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  GLenum buffers[4];
  for (int i = 0; i < count && i < 4; ++i) {
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, colours[i], 0);
    buffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  gl.DrawBuffers(std::min(count, 4), buffers);
}

Status check_framebuffer_complete(const GlApi& gl, const std::string& what) {
  const GLenum s = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s == GL_FRAMEBUFFER_COMPLETE) return {};
  std::ostringstream msg;
  msg << what << " (status 0x" << std::hex << s << ")";
  return Status::internal_error(msg.str());
}

void define_float_texture(const GlApi& gl, GLuint tex, int w, int h, int channels, const float* data) {
  const GLint internal = channels == 1 ? GL_R32F : channels == 2 ? GL_RG32F : GL_RGBA32F;
  gl.BindTexture(GL_TEXTURE_2D, tex);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // no mipmaps: complete texture
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, static_cast<GLenum>(pixel_format(channels)), GL_FLOAT, data);
}

Status gl_check(const GlApi& gl, const char* who, const char* step) {
  const std::string e = gl_error_text(gl);
  if (e.empty()) return {};
  return Status::internal_error(std::string(who) + ": OpenGL failed at " + step + ": " + e);
}

Status cached_program(const GlApi& gl, PassCache& cache, const char* key, const char* vertex, const char* fragment,
                      const std::string& prelude, GLuint& out) {
  auto it = cache.programs.find(key);
  if (it == cache.programs.end()) {
    std::string fs;
    const bool ok_f = with_prelude(fragment, prelude, fs);
    Program prog(gl);
    INKWELL_TRY(prog.build(key, shader_source(vertex), ok_f ? fs.c_str() : nullptr));
    it = cache.programs.emplace(key, prog.release()).first;
  }
  out = it->second;
  return {};
}

// With a geometry stage (silhouette_pass.cpp): the prelude goes into every stage.
Status cached_program(const GlApi& gl, PassCache& cache, const char* key, const char* vertex, const char* geometry,
                      const char* fragment, const std::string& prelude, GLuint& out) {
  auto it = cache.programs.find(key);
  if (it == cache.programs.end()) {
    std::string vs, gs, fs;
    const bool ok_v = with_prelude(vertex, prelude, vs), ok_g = with_prelude(geometry, prelude, gs),
               ok_f = with_prelude(fragment, prelude, fs);
    Program prog(gl);
    INKWELL_TRY(prog.build(key, ok_v ? vs.c_str() : nullptr, ok_g ? gs.c_str() : nullptr, ok_f ? fs.c_str() : nullptr));
    it = cache.programs.emplace(key, prog.release()).first;
  }
  out = it->second;
  return {};
}

}  // namespace inkwell::gl::detail
