#include "gl_objects.h"

#include "shaders.h"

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

Status Program::build(const char* name, const char* vertex_source, const char* fragment_source) {
  if (!vertex_source || !fragment_source)
    return Status::internal_error(std::string("OpenGL: ") + name + ": shader source not embedded");
  std::string error;
  const GLuint vs = compile(m_gl, GL_VERTEX_SHADER, vertex_source, error);
  if (!vs) return Status::internal_error(std::string("OpenGL: ") + name + ": vertex shader: " + error);
  const GLuint fs = compile(m_gl, GL_FRAGMENT_SHADER, fragment_source, error);
  if (!fs) {
    m_gl.DeleteShader(vs);
    return Status::internal_error(std::string("OpenGL: ") + name + ": fragment shader: " + error);
  }
  m_id = m_gl.CreateProgram();
  m_gl.AttachShader(m_id, vs);
  m_gl.AttachShader(m_id, fs);
  m_gl.LinkProgram(m_id);
  m_gl.DeleteShader(vs);
  m_gl.DeleteShader(fs);
  GLint ok = 0;
  m_gl.GetProgramiv(m_id, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    m_gl.GetProgramiv(m_id, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(static_cast<size_t>(n > 0 ? n : 1), '\0');
    m_gl.GetProgramInfoLog(m_id, static_cast<GLsizei>(log.size()), nullptr, log.data());
    return Status::internal_error(std::string("OpenGL: ") + name + ": link: " + log.data());
  }
  return {};
}

GLenum pixel_format(int channels) {
  switch (channels) {
    case 1: return GL_RED;
    case 2: return GL_RG;
    case 3: return GL_RGB;
    default: return GL_RGBA;
  }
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
    const char* vs = shader_source(vertex);
    const char* fs = shader_source(fragment);
    std::string frag = fs ? fs : "";
    const size_t eol = frag.find('\n');
    frag.insert(eol == std::string::npos ? frag.size() : eol + 1, prelude);
    Program prog(gl);
    INKWELL_TRY(prog.build(key, vs, fs ? frag.c_str() : nullptr));
    it = cache.programs.emplace(key, prog.release()).first;
  }
  out = it->second;
  return {};
}

// The geometry-stage variants (silhouette_pass.cpp), kept apart from the two-stage path above
// so that its behaviour does not change.
Status Program::build(const char* name, const char* vertex_source, const char* geometry_source,
                      const char* fragment_source) {
  if (!vertex_source || !geometry_source || !fragment_source)
    return Status::internal_error(std::string("OpenGL: ") + name + ": shader source not embedded");
  std::string error;
  const GLenum stages[3] = {GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER};
  const char* sources[3] = {vertex_source, geometry_source, fragment_source};
  const char* names[3] = {"vertex", "geometry", "fragment"};
  GLuint shaders[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    shaders[i] = compile(m_gl, stages[i], sources[i], error);
    if (!shaders[i]) {
      for (int j = 0; j < i; ++j) m_gl.DeleteShader(shaders[j]);
      return Status::internal_error(std::string("OpenGL: ") + name + ": " + names[i] + " shader: " + error);
    }
  }
  m_id = m_gl.CreateProgram();
  for (GLuint sh : shaders) m_gl.AttachShader(m_id, sh);
  m_gl.LinkProgram(m_id);
  for (GLuint sh : shaders) m_gl.DeleteShader(sh);
  GLint ok = 0;
  m_gl.GetProgramiv(m_id, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    m_gl.GetProgramiv(m_id, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(static_cast<size_t>(n > 0 ? n : 1), '\0');
    m_gl.GetProgramInfoLog(m_id, static_cast<GLsizei>(log.size()), nullptr, log.data());
    return Status::internal_error(std::string("OpenGL: ") + name + ": link: " + log.data());
  }
  return {};
}

Status cached_program(const GlApi& gl, PassCache& cache, const char* key, const char* vertex, const char* geometry,
                      const char* fragment, const std::string& prelude, GLuint& out) {
  auto it = cache.programs.find(key);
  if (it == cache.programs.end()) {
    auto with_prelude = [&](const char* name, std::string& text) {
      const char* src = shader_source(name);
      if (!src) return false;
      text = src;
      const size_t eol = text.find('\n');
      text.insert(eol == std::string::npos ? text.size() : eol + 1, prelude);
      return true;
    };
    std::string vs, gs, fs;
    const bool ok_v = with_prelude(vertex, vs), ok_g = with_prelude(geometry, gs), ok_f = with_prelude(fragment, fs);
    Program prog(gl);
    INKWELL_TRY(prog.build(key, ok_v ? vs.c_str() : nullptr, ok_g ? gs.c_str() : nullptr, ok_f ? fs.c_str() : nullptr));
    it = cache.programs.emplace(key, prog.release()).first;
  }
  out = it->second;
  return {};
}

}  // namespace inkwell::gl::detail
