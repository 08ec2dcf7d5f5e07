// A stand-in "host renderer" for the texture-path tests: its own OSMesa 3.3 core context and the
// few GL entry points it calls, loaded through OSMesaGetProcAddress as a renderer would. Nothing
// here comes from inkwell_gl (its GL table is private).
#pragma once

#include <GL/glcorearb.h>
// glcorearb.h first, so that osmesa.h does not pull in the compatibility gl.h declarations.
#include <GL/osmesa.h>

#include <inkwell/gbuffer/plane.h>

#include <cstdio>
#include <string>
#include <vector>

namespace inkwell::test {

#define INKWELL_TEST_GL(X)                                                                  \
  X(PFNGLGENTEXTURESPROC, GenTextures) X(PFNGLDELETETEXTURESPROC, DeleteTextures)            \
  X(PFNGLBINDTEXTUREPROC, BindTexture) X(PFNGLTEXIMAGE2DPROC, TexImage2D)                    \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri) X(PFNGLACTIVETEXTUREPROC, ActiveTexture)          \
  X(PFNGLGETINTEGERVPROC, GetIntegerv) X(PFNGLGETBOOLEANVPROC, GetBooleanv)                  \
  X(PFNGLISENABLEDPROC, IsEnabled) X(PFNGLENABLEPROC, Enable) X(PFNGLDISABLEPROC, Disable)   \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)  \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                         \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D) X(PFNGLREADPIXELSPROC, ReadPixels)  \
  X(PFNGLREADBUFFERPROC, ReadBuffer) X(PFNGLVIEWPORTPROC, Viewport)                          \
  X(PFNGLCOLORMASKPROC, ColorMask) X(PFNGLUSEPROGRAMPROC, UseProgram)                        \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)  \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                         \
  X(PFNGLGENSAMPLERSPROC, GenSamplers) X(PFNGLBINDSAMPLERPROC, BindSampler)                  \
  X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri) X(PFNGLPIXELSTOREIPROC, PixelStorei)      \
  X(PFNGLGETERRORPROC, GetError) X(PFNGLGENBUFFERSPROC, GenBuffers)                          \
  X(PFNGLBINDBUFFERPROC, BindBuffer) X(PFNGLBUFFERDATAPROC, BufferData)                      \
  X(PFNGLGETTEXIMAGEPROC, GetTexImage) X(PFNGLCREATEPROGRAMPROC, CreateProgram)              \
  X(PFNGLISTEXTUREPROC, IsTexture) X(PFNGLSCISSORPROC, Scissor)                              \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)

struct HostGl {
#define INKWELL_TEST_GL_MEMBER(type, name) type name = nullptr;
  INKWELL_TEST_GL(INKWELL_TEST_GL_MEMBER)
#undef INKWELL_TEST_GL_MEMBER
};

/// What adopt_current_context needs to check that the host's context is current.
inline void* osmesa_current() { return static_cast<void*>(OSMesaGetCurrentContext()); }

/// An OSMesa 3.3 core context drawing into its own 16x16 buffer, current after open().
class HostRenderer {
 public:
  ~HostRenderer() {
    if (m_ctx) OSMesaDestroyContext(m_ctx);
  }
  bool open(std::string& error) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    m_ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!m_ctx) return error = "OSMesaCreateContextAttribs failed", false;
    if (!make_current()) return error = "OSMesaMakeCurrent failed", false;
#define INKWELL_TEST_GL_LOAD(type, name)                                              \
  gl.name = reinterpret_cast<type>(OSMesaGetProcAddress("gl" #name));               \
  if (!gl.name) return error = "no gl" #name, false;
    INKWELL_TEST_GL(INKWELL_TEST_GL_LOAD)
#undef INKWELL_TEST_GL_LOAD
    return true;
  }
  bool make_current() { return OSMesaMakeCurrent(m_ctx, m_buffer.data(), GL_UNSIGNED_BYTE, 16, 16); }
  OSMesaContext handle() const { return m_ctx; }

  /// A w x h 2D texture of `internal` format filled from `data` (rows in order), NEAREST.
  GLuint texture(GLint internal, int w, int h, GLenum format, GLenum type, const void* data) {
    GLuint t = 0;
    gl.GenTextures(1, &t);
    gl.BindTexture(GL_TEXTURE_2D, t);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, data);
    return t;
  }
  GLuint float_texture(const PlaneF& p) {
    const GLint internal[] = {GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F};
    const GLenum format[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
    return texture(internal[p.channels - 1], p.width, p.height, format[p.channels - 1], GL_FLOAT, p.data.data());
  }
  /// The texture's level 0 as floats, `channels` per pixel (GL_RED / GL_RGBA).
  std::vector<float> read(GLuint t, int w, int h, int channels) {
    std::vector<float> out(static_cast<size_t>(w) * h * channels);
    gl.BindTexture(GL_TEXTURE_2D, t);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.GetTexImage(GL_TEXTURE_2D, 0, channels == 1 ? GL_RED : GL_RGBA, GL_FLOAT, out.data());
    return out;
  }

  HostGl gl;

 private:
  OSMesaContext m_ctx = nullptr;
  std::vector<unsigned char> m_buffer = std::vector<unsigned char>(16 * 16 * 4);
};

}  // namespace inkwell::test
