// detect_ink_textures leaves the host's GL state as it found it (the list in ink_gl.h), and the
// host's state does not leak into the ink (blend, scissor, depth test, culling, a clip distance,
// polygon mode GL_LINE, colour mask, a mipmapping sampler on a unit, a bound unpack buffer).
#include <inkwell/filters/ink.h>
#include <inkwell/gl/host_context.h>
#include <inkwell/gl/ink_gl.h>

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <inkwell/test/filters_test_util.h>
#include "host_gl.h"

namespace filters = inkwell::filters;
namespace gl = inkwell::gl;
using inkwell::PlaneF;

namespace {

struct State {
  GLint draw_fbo = 0, read_fbo = 0, program = 0, vao = 0, active = 0, unpack = 0, align = 0, polygon[2] = {0, 0};
  std::array<GLint, 4> viewport{};
  std::array<GLint, 6> tex{}, sampler{};
  std::array<GLboolean, 4> mask{};
  std::array<GLboolean, 6> enabled{};
  bool operator==(const State& o) const {
    return draw_fbo == o.draw_fbo && read_fbo == o.read_fbo && program == o.program && vao == o.vao &&
           active == o.active && unpack == o.unpack && align == o.align && viewport == o.viewport && tex == o.tex &&
           sampler == o.sampler && mask == o.mask && enabled == o.enabled && polygon[0] == o.polygon[0];
  }
};

constexpr GLenum kCaps[6] = {GL_BLEND,        GL_DEPTH_TEST,    GL_SCISSOR_TEST,
                             GL_CULL_FACE,    GL_STENCIL_TEST,  GL_CLIP_DISTANCE0};

State snapshot(const inkwell::test::HostGl& g) {
  State s;
  g.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.draw_fbo);
  g.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &s.read_fbo);
  g.GetIntegerv(GL_CURRENT_PROGRAM, &s.program);
  g.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
  g.GetIntegerv(GL_ACTIVE_TEXTURE, &s.active);
  g.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &s.unpack);
  g.GetIntegerv(GL_UNPACK_ALIGNMENT, &s.align);
  g.GetIntegerv(GL_VIEWPORT, s.viewport.data());
  for (int u = 0; u < 6; ++u) {
    g.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
    g.GetIntegerv(GL_TEXTURE_BINDING_2D, &s.tex[static_cast<size_t>(u)]);
    g.GetIntegerv(GL_SAMPLER_BINDING, &s.sampler[static_cast<size_t>(u)]);
  }
  g.ActiveTexture(static_cast<GLenum>(s.active));
  g.GetBooleanv(GL_COLOR_WRITEMASK, s.mask.data());
  for (size_t i = 0; i < 6; ++i) s.enabled[i] = g.IsEnabled(kCaps[i]);
  g.GetIntegerv(GL_POLYGON_MODE, s.polygon);
  return s;
}

}  // namespace

TEST(GlInkHostState, StateIsRestoredAndDoesNotLeakIntoTheInk) {
  inkwell::test::HostRenderer host;
  std::string error;
  ASSERT_TRUE(host.open(error)) << error;
  auto adopted = gl::adopt_current_context(&OSMesaGetProcAddress, &inkwell::test::osmesa_current);
  ASSERT_TRUE(adopted.ok()) << adopted.status().message();
  std::unique_ptr<gl::Context> ctx = std::move(*adopted);
  const auto& g = host.gl;

  // A 24x16 step: a silhouette column, a crease.
  const int w = 24, h = 16;
  PlaneF depth(w, h, 1, 1.f), normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 12; x < w; ++x) depth.at(x, y) = 2.f, normal.at(x, y, 0) = 1.f, normal.at(x, y, 2) = 0.f;
  gl::InkTextureInputs in;
  in.width = w;
  in.height = h;
  in.depth = host.float_texture(depth);
  in.normal = host.float_texture(normal);
  gl::InkTextureStyle style;
  style.output = gl::InkTextureOutput::Coverage;
  const GLuint clean = host.texture(GL_R32F, w, h, GL_RED, GL_FLOAT, nullptr);
  ASSERT_TRUE(gl::detect_ink_textures(*ctx, in, {}, clean, style).ok());
  const std::vector<float> want = host.read(clean, w, h, 1);

  // A second adopted Context over the same host context: a fresh cache, so the call below builds
  // programs and allocates textures with the host's state in place (with a PBO bound, a careless
  // allocation would read from it).
  auto second = gl::adopt_current_context(&OSMesaGetProcAddress, &inkwell::test::osmesa_current);
  ASSERT_TRUE(second.ok());
  const GLuint out = host.texture(GL_R32F, w, h, GL_RED, GL_FLOAT, nullptr);

  // The host's state mid-frame: its own framebuffer, viewport, VAO, textures and a sampler on
  // the units inkwell uses, blending, scissor, depth test, culling, a colour mask, a bound PBO.
  GLuint fbo = 0, vao = 0, sampler = 0, pbo = 0, tex[6];
  const GLuint target = host.texture(GL_RGBA8, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  g.GenFramebuffers(1, &fbo);
  g.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  g.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
  g.Viewport(1, 2, 3, 4);
  g.GenVertexArrays(1, &vao);
  g.BindVertexArray(vao);
  g.GenSamplers(1, &sampler);
  g.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);  // would make ours incomplete
  g.GenTextures(6, tex);
  for (int u = 0; u < 6; ++u) {
    g.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u));
    g.BindTexture(GL_TEXTURE_2D, tex[u]);
  }
  g.BindSampler(2, sampler);
  g.ActiveTexture(GL_TEXTURE3);
  for (GLenum cap : {GL_BLEND, GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_CULL_FACE, GL_CLIP_DISTANCE0}) g.Enable(cap);
  g.Scissor(0, 0, 1, 1);
  g.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  g.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  g.GenBuffers(1, &pbo);
  g.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
  g.BufferData(GL_PIXEL_UNPACK_BUFFER, 64, nullptr, GL_STREAM_DRAW);
  g.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
  ASSERT_EQ(g.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  const State before = snapshot(g);
  const inkwell::Status s = gl::detect_ink_textures(**second, in, {}, out, style);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.GetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(snapshot(g) == before) << "GL state changed";

  g.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  for (GLenum cap : {GL_BLEND, GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_CULL_FACE, GL_CLIP_DISTANCE0}) g.Disable(cap);
  g.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  g.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  EXPECT_EQ(host.read(out, w, h, 1), want) << "the host's state leaked into the ink";
  size_t inked = 0;
  for (float v : want) inked += v > 0;
  EXPECT_GT(inked, 0u);
}
