// The OpenGL 4.5 core entry points inkwell_gl uses, loaded once per context
// through the backend's GetProcAddress (no GLEW/glad: ~40 functions). Private to
// inkwell_gl; include this before any backend header (GL/osmesa.h).
#pragma once

#include <GL/glcorearb.h>

#include <string>

#define INKWELL_GL_FUNCTIONS(X)                                                  \
  X(PFNGLGETSTRINGPROC, GetString)                                               \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                           \
  X(PFNGLGETERRORPROC, GetError)                                                 \
  X(PFNGLVIEWPORTPROC, Viewport)                                                 \
  X(PFNGLFINISHPROC, Finish)                                                     \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                           \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                             \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                             \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                           \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                             \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                           \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                     \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                           \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                       \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                             \
  X(PFNGLTEXSUBIMAGE2DPROC, TexSubImage2D)                                       \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                       \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                   \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                             \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                   \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                   \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                             \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                   \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                         \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                                         \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                         \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                       \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                           \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                 \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                         \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                       \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                         \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                           \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                         \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                               \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                       \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                             \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                             \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                               \
  X(PFNGLUNIFORM2IPROC, Uniform2i)                                               \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                               \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)

namespace inkwell::gl::detail {

struct GlApi {
#define INKWELL_GL_MEMBER(type, name) type name = nullptr;
  INKWELL_GL_FUNCTIONS(INKWELL_GL_MEMBER)
#undef INKWELL_GL_MEMBER
};

using ProcLoader = void (*(*)(const char*))();

/// Fills every pointer through `load`; returns "" or the name of the first missing function.
std::string load_gl_api(GlApi& api, ProcLoader load);

/// "" when glGetError reports nothing, else "GL error 0x0505 (GL_OUT_OF_MEMORY)"; clears the flags.
std::string gl_error_text(const GlApi& api);

}  // namespace inkwell::gl::detail
