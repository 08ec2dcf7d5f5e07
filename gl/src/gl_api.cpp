#include "gl_api.h"

#include <cstdio>

namespace inkwell::gl::detail {

std::string load_gl_api(GlApi& api, ProcLoader load) {
#define INKWELL_GL_LOAD(type, name)                                \
  api.name = reinterpret_cast<type>(load("gl" #name));            \
  if (!api.name) return "gl" #name;
  INKWELL_GL_FUNCTIONS(INKWELL_GL_LOAD)
#undef INKWELL_GL_LOAD
  api.Uniform1d = reinterpret_cast<PFNGLUNIFORM1DPROC>(load("glUniform1d"));
  api.Uniform4d = reinterpret_cast<PFNGLUNIFORM4DPROC>(load("glUniform4d"));
  return "";
}

namespace {
const char* error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown";
  }
}
}  // namespace

std::string gl_error_text(const GlApi& api) {
  std::string text;
  for (int i = 0; i < 8; ++i) {  // several flags may be set; bounded in case of a lost context
    const GLenum e = api.GetError();
    if (e == GL_NO_ERROR) break;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%sGL error 0x%04x (%s)", text.empty() ? "" : ", ", e, error_name(e));
    text += buf;
  }
  return text;
}

}  // namespace inkwell::gl::detail
