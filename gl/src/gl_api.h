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
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                             \
  /* gbuffer_pass.cpp: vertex buffers, depth test, integer targets */            \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                             \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                             \
  X(PFNGLBUFFERDATAPROC, BufferData)                                             \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                           \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)                         \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                   \
  X(PFNGLENABLEPROC, Enable)                                                     \
  X(PFNGLDISABLEPROC, Disable)                                                   \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                               \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                               \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                                       \
  X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv)                                     \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                                 \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                 \
  /* ink_gl*.cpp, host_context.cpp: samplers, state save / restore, texture checks */ \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                             \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                               \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                                           \
  X(PFNGLGENSAMPLERSPROC, GenSamplers)                                           \
  X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                                     \
  X(PFNGLBINDSAMPLERPROC, BindSampler)                                           \
  X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)                               \
  X(PFNGLISENABLEDPROC, IsEnabled)                                               \
  X(PFNGLCOLORMASKPROC, ColorMask)                                               \
  X(PFNGLGETBOOLEANVPROC, GetBooleanv)                                           \
  X(PFNGLGETTEXLEVELPARAMETERIVPROC, GetTexLevelParameteriv)                     \
  X(PFNGLISTEXTUREPROC, IsTexture)                                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                       \
  /* toon_pass.cpp: the Gooch ramp and the material table (1D textures) */      \
  X(PFNGLTEXIMAGE1DPROC, TexImage1D)                                             \
  /* silhouette_pass.cpp: depth bias of the triangles, additive line coverage */ \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                       \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                               \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv)                                             \
  /* fur_pass.cpp: the shell stack (2D array texture, mipmapped) */              \
  X(PFNGLTEXIMAGE3DPROC, TexImage3D)                                             \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)

namespace inkwell::gl::detail {

struct GlApi {
#define INKWELL_GL_MEMBER(type, name) type name = nullptr;
  INKWELL_GL_FUNCTIONS(INKWELL_GL_MEMBER)
#undef INKWELL_GL_MEMBER
  // Optional (GL 4.0 / GL_ARB_gpu_shader_fp64): a 3.3 context may have none. The ink rules'
  // doubles (ink_gl_passes.cpp) are set only where the program declares them and these exist.
  PFNGLUNIFORM1DPROC Uniform1d = nullptr;
  PFNGLUNIFORM4DPROC Uniform4d = nullptr;
};

using ProcLoader = void (*(*)(const char*))();

/// Fills every pointer through `load`; returns "" or the name of the first missing function.
std::string load_gl_api(GlApi& api, ProcLoader load);

/// "" when glGetError reports nothing, else "GL error 0x0505 (GL_OUT_OF_MEMORY)"; clears the flags.
std::string gl_error_text(const GlApi& api);

}  // namespace inkwell::gl::detail
