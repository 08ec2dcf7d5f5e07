// The in-renderer path: a host's own OSMesa context (host_gl.h), its textures made with plain GL
// calls, adopt_current_context + detect_ink_textures, the ink texture read back by the host and
// compared with filters::detect_ink (tolerances: README.md), and the error answers.
#include <inkwell/filters/ink.h>
#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gl/host_context.h>
#include <inkwell/gl/ink_gl.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <inkwell/test/filters_test_util.h>
#include <inkwell/test/ink_scene_read.h>
#include "gl_ink_test_util.h"
#include "host_gl.h"

namespace filters = inkwell::filters;
namespace gl = inkwell::gl;
using inkwell::PlaneF;
using inkwell::gbuffer::GBuffer;

namespace {

// The host, its adopted Context, and bunny with view normals; skips without ../shared.
struct Fixture {
  inkwell::test::HostRenderer host;
  std::unique_ptr<gl::Context> ctx;
  GBuffer gb;
  std::string error;

  bool open(bool with_scene) {
    if (!host.open(error)) return false;
    auto adopted = gl::adopt_current_context(&OSMesaGetProcAddress, &inkwell::test::osmesa_current);
    if (!adopted) return error = adopted.status().message(), false;
    ctx = std::move(*adopted);
    if (!with_scene) return true;
    error = inkwell::test::read_scene_with_ids(inkwell::test::shared_path("scenes/bunny/gbuffer.exr"), gb);
    if (!error.empty()) return false;
    auto cam = inkwell::gbuffer::load_camera_json(inkwell::test::shared_path("scenes/bunny/camera.json"), inkwell::gbuffer::CameraUse::Normals);
    if (!cam) return error = cam.status().message(), false;
    const inkwell::Status s = inkwell::gbuffer::normals_to_view(gb, *cam);
    return error = s.message(), s.ok();
  }

  // The scene's planes as host textures; rows in Plane order (top_row_first).
  gl::InkTextureInputs planar() {
    gl::InkTextureInputs in;
    in.width = gb.width;
    in.height = gb.height;
    in.depth = host.float_texture(*gb.find("depth"));
    in.normal = host.float_texture(*gb.find("normal"));
    in.object_id = host.float_texture(*gb.find("object_id"));
    in.material_id = host.float_texture(*gb.find("material_id"));
    in.normal_space = gb.normal_space;
    in.intrinsics = gb.intrinsics;
    in.top_row_first = true;
    return in;
  }
};

#define INKWELL_OPEN(fixture, with_scene)                                          \
  if (with_scene) {                                                                \
    INKWELL_REQUIRE_SHARED(scene_path_, "scenes/bunny/gbuffer.exr");               \
  }                                                                                \
  ASSERT_TRUE(fixture.open(with_scene)) << fixture.error

double max_abs_diff(const std::vector<float>& a, const std::vector<float>& b, size_t stride = 1, size_t offset = 0) {
  double m = 0;
  for (size_t i = 0; i * stride + offset < a.size(); ++i)
    m = std::max(m, std::fabs(double(a[i * stride + offset]) - b[i * stride + offset]));
  return m;
}

// A distinct colour per edge type (silhouette first), so that a type drawn as another shows.
constexpr float kTypeColors[5][3] = {{0, 0, 0}, {0.8f, 0.1f, 0.1f}, {0.1f, 0.2f, 0.9f}, {0.2f, 0.7f, 0.2f}, {1, 1, 0}};

// The ink_lines node's image for these colours, from the CPU masks (colorize + over, float).
std::vector<float> stacked(const filters::InkMasks& m, const float colors[][3], size_t n) {
  std::vector<float> out(n * 4, 0.f);
  for (int t = filters::kEdgeTypeCount - 1; t >= 0; --t) {
    if (m.styled[t].empty()) continue;
    for (size_t i = 0; i < n; ++i) {
      const float a = m.styled[t].data[i], k = 1.0f - a;
      for (int c = 0; c < 3; ++c) out[i * 4 + c] = colors[t][c] * a + out[i * 4 + c] * k;
      out[i * 4 + 3] = a + out[i * 4 + 3] * k;
    }
  }
  return out;
}

}  // namespace

TEST(GlInkTextures, PlanarCoverageAndImageMatchCpu) {
  Fixture f;
  INKWELL_OPEN(f, true);
  const int w = f.gb.width, h = f.gb.height;
  const size_t n = static_cast<size_t>(w) * h;
  const gl::InkTextureInputs in = f.planar();
  filters::InkParams p;
  filters::InkMasks cpu;
  ASSERT_TRUE(filters::detect_ink(f.gb, cpu, p).ok());

  const GLuint cov_tex = f.host.texture(GL_R32F, w, h, GL_RED, GL_FLOAT, nullptr);
  gl::InkTextureStyle cov_style;
  cov_style.output = gl::InkTextureOutput::Coverage;
  std::vector<std::string> notes;
  const inkwell::Status s = gl::detect_ink_textures(*f.ctx, in, p, cov_tex, cov_style, &notes);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(notes, cpu.notes);
  const double cov_d = max_abs_diff(f.host.read(cov_tex, w, h, 1), cpu.coverage.data);
  std::printf("  [%s] bunny view planar textures: coverage max|d| %.3g\n", f.ctx->renderer().c_str(), cov_d);
  EXPECT_LE(cov_d, 1e-6);

  gl::InkTextureStyle image_style;
  const auto& colors = kTypeColors;
  std::copy(&colors[0][0], &colors[0][0] + 15, &image_style.colors[0][0]);
  const GLuint image_tex = f.host.texture(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, nullptr);
  ASSERT_TRUE(gl::detect_ink_textures(*f.ctx, in, p, image_tex, image_style).ok());
  const double img_d = max_abs_diff(f.host.read(image_tex, w, h, 4), stacked(cpu, colors, n));
  std::printf("  image (RGBA32F, 5 colours) max|d| %.3g\n", img_d);
  EXPECT_LE(img_d, 1e-6);

  // An 8-bit target holds the same image rounded to 1/255.
  const GLuint rgba8 = f.host.texture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  ASSERT_TRUE(gl::detect_ink_textures(*f.ctx, in, p, rgba8, image_style).ok());
  EXPECT_LE(max_abs_diff(f.host.read(rgba8, w, h, 4), stacked(cpu, colors, n)), 0.5 / 255 + 1e-6);

  // An explicit valid texture (R8) gives the same answer as the depth rule.
  std::vector<unsigned char> valid(n);
  for (size_t i = 0; i < n; ++i) valid[i] = f.gb.valid.data[i] ? 255 : 0;
  gl::InkTextureInputs with_valid = in;
  with_valid.valid = f.host.texture(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE, valid.data());
  ASSERT_TRUE(gl::detect_ink_textures(*f.ctx, with_valid, p, cov_tex, cov_style).ok());
  EXPECT_LE(max_abs_diff(f.host.read(cov_tex, w, h, 1), cpu.coverage.data), 1e-6);
  EXPECT_EQ(f.host.gl.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL row order (texel row 0 = the image's bottom row): the host uploads the planes flipped and
// says so; the result, flipped back, is the CPU's (ids off: their tie-break is not mirror-free).
TEST(GlInkTextures, PlanarBottomUpRowsUseTheFlippedViewRay) {
  Fixture f;
  INKWELL_OPEN(f, true);
  const int w = f.gb.width, h = f.gb.height;
  GBuffer flipped = f.gb;
  for (auto& [name, plane] : flipped.planes) plane = inkwell::test::flip_plane(plane, inkwell::test::Flip::MirrorY);
  gl::InkTextureInputs in;
  in.width = w;
  in.height = h;
  in.depth = f.host.float_texture(*flipped.find("depth"));
  in.normal = f.host.float_texture(*flipped.find("normal"));
  in.object_id = f.host.float_texture(*flipped.find("object_id"));
  in.normal_space = inkwell::gbuffer::NormalSpace::View;
  in.intrinsics = f.gb.intrinsics;
  in.top_row_first = false;
  // Silhouettes off: with them the neighbours' vote turns the bunny's few border pixels (which
  // Freestyle does not draw) into silhouette, and this test needs the border rule, whose view
  // ray the flip changes, to draw something.
  filters::InkParams p = inkwell::test::ink_only({filters::EdgeType::Border, filters::EdgeType::Crease});
  filters::InkMasks cpu;
  ASSERT_TRUE(filters::detect_ink(f.gb, cpu, p).ok());
  ASSERT_GT(inkwell::test::count_ones(cpu.lines[static_cast<int>(filters::EdgeType::Border)]), 0u);
  const GLuint out = f.host.texture(GL_R32F, w, h, GL_RED, GL_FLOAT, nullptr);
  gl::InkTextureStyle style;
  style.output = gl::InkTextureOutput::Coverage;
  ASSERT_TRUE(gl::detect_ink_textures(*f.ctx, in, p, out, style).ok());
  PlaneF got(w, h, 1);
  got.data = f.host.read(out, w, h, 1);
  got = inkwell::test::flip_plane(got, inkwell::test::Flip::MirrorY);
  EXPECT_LE(max_abs_diff(got.data, cpu.coverage.data), 1e-6);
}

// Packed RGBA16 / RGBA8 textures (pack_gbuffer's codes) decoded in GLSL vs the CPU's
// quantize_through (double): README.md states the tolerance. Borders included: the camera
// travels beside the packed texture (intrinsics), as quantize_through keeps it on the CPU.
TEST(GlInkTextures, PackedTexturesMatchCpuFormats) {
  Fixture f;
  INKWELL_OPEN(f, true);
  const int w = f.gb.width, h = f.gb.height;
  const size_t n = static_cast<size_t>(w) * h;
  for (const filters::GBufferFormat format : {filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8}) {
    filters::PackedGBuffer packed;
    ASSERT_TRUE(filters::pack_gbuffer(f.gb, format, packed).ok());
    const bool wide = format == filters::GBufferFormat::Rgba16;
    GLuint tex = 0;
    if (wide) {
      tex = f.host.texture(GL_RGBA16, w, h, GL_RGBA, GL_UNSIGNED_SHORT, packed.texels.data());
    } else {
      std::vector<unsigned char> bytes(packed.texels.begin(), packed.texels.end());
      tex = f.host.texture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    }
    std::vector<unsigned char> valid(n);
    for (size_t i = 0; i < n; ++i) valid[i] = packed.valid.data[i] ? 255 : 0;
    for (const bool valid_texture : {true, false}) {
      gl::InkTextureInputs in;
      in.width = w;
      in.height = h;
      in.packed = tex;
      in.packed_format = format;
      in.packed_range = packed.range;
      in.valid = valid_texture ? f.host.texture(GL_R8, w, h, GL_RED, GL_UNSIGNED_BYTE, valid.data()) : 0;
      in.object_id = f.host.float_texture(*f.gb.find("object_id"));
      in.material_id = f.host.float_texture(*f.gb.find("material_id"));
      in.normal_space = f.gb.normal_space;
      in.intrinsics = f.gb.intrinsics;
      in.top_row_first = true;
      filters::InkParams p;
      p.format = format;
      filters::InkMasks cpu;
      ASSERT_TRUE(filters::detect_ink(f.gb, cpu, p).ok());
      const GLuint out = f.host.texture(GL_R32F, w, h, GL_RED, GL_FLOAT, nullptr);
      gl::InkTextureStyle style;
      style.output = gl::InkTextureOutput::Coverage;
      std::vector<std::string> notes;
      const inkwell::Status s = gl::detect_ink_textures(*f.ctx, in, p, out, style, &notes);
      ASSERT_TRUE(s.ok()) << s.message();
      EXPECT_EQ(notes, cpu.notes);
      const std::vector<float> got = f.host.read(out, w, h, 1);
      size_t differ = 0;
      for (size_t i = 0; i < n; ++i) differ += std::fabs(got[i] - cpu.coverage.data[i]) > 1e-6;
      size_t inked = 0;
      for (float v : cpu.coverage.data) inked += v > 0;
      std::printf("  packed %s texture%s: coverage differs on %zu of %zu inked pixels, max|d| %.3g\n",
                  filters::to_string(format), valid_texture ? " + valid texture" : " (valid = codes != 0)", differ,
                  inked, max_abs_diff(got, cpu.coverage.data));
      EXPECT_LE(differ, inked / 200) << "README: packed textures: at most 0.5 % of the inked pixels differ";
    }
  }
}

// Background that is NaN, +-Inf or beyond the cutoff in the host's own depth texture, NaN
// normals: no NaN reaches the ink, and the answer is the CPU's on the finalized G-buffer.
TEST(GlInkTextures, NonFiniteHostTexturesGiveFiniteInk) {
  Fixture f;
  INKWELL_OPEN(f, false);
  const int w = 20, h = 16;
  for (const float bg : {std::nanf(""), INFINITY, -INFINITY, 1e10f, -1.f}) {
    PlaneF depth(w, h, 1, 2.f), normal = inkwell::test::constant_normals(w, h, 0, 0, 1);
    for (int y = 5; y < 11; ++y)
      for (int x = 7; x < 13; ++x) {
        depth.at(x, y) = bg;
        normal.at(x, y, 1) = std::nanf("");
      }
    GBuffer gb;
    gb.width = w;
    gb.height = h;
    gb.planes["depth"] = depth;
    gb.planes["normal"] = normal;
    ASSERT_TRUE(inkwell::gbuffer::finalize_gbuffer(gb).ok());
    filters::InkMasks cpu;
    ASSERT_TRUE(filters::detect_ink(gb, cpu).ok());
    gl::InkTextureInputs in;
    in.width = w;
    in.height = h;
    in.depth = f.host.float_texture(depth);
    in.normal = f.host.float_texture(normal);
    const GLuint out = f.host.texture(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, nullptr);
    gl::InkTextureStyle style;
    style.output = gl::InkTextureOutput::Coverage;
    ASSERT_TRUE(gl::detect_ink_textures(*f.ctx, in, {}, out, style).ok());
    const std::vector<float> got = f.host.read(out, w, h, 4);
    for (float v : got) ASSERT_TRUE(v >= 0.f && v <= 1.f) << "background " << bg << ": " << v;
    double d = 0;
    for (size_t i = 0; i < cpu.coverage.data.size(); ++i)
      d = std::max(d, std::fabs(double(got[i * 4]) - cpu.coverage.data[i]));
    EXPECT_LE(d, 1e-6) << "background " << bg;
  }
}

// The G-buffer pass's own layout: depth in the alpha of the normal's RGBA32F texture and R32UI
// ids give the same ink as separate R32F planes (the graph hands those textures over as they are).
TEST(GlInkTextures, DepthInAlphaAndIntegerIdsReadAsPlanes) {
  Fixture f;
  INKWELL_OPEN(f, true);
  const int w = f.gb.width, h = f.gb.height;
  const size_t n = static_cast<size_t>(w) * h;
  const gl::InkTextureInputs planar = f.planar();
  PlaneF surface(w, h, 4);
  const PlaneF& normal = *f.gb.find("normal");
  const PlaneF& depth = *f.gb.find("depth");
  std::vector<unsigned> object(n), material(n);
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) surface.data[i * 4 + c] = normal.data[i * 3 + c];
    surface.data[i * 4 + 3] = depth.data[i];
    object[i] = static_cast<unsigned>(f.gb.find("object_id")->data[i]);
    material[i] = static_cast<unsigned>(f.gb.find("material_id")->data[i]);
  }
  gl::InkTextureInputs packed_layout = planar;
  packed_layout.depth = packed_layout.normal = f.host.float_texture(surface);
  packed_layout.depth_channel = 3;
  packed_layout.object_id = f.host.texture(GL_R32UI, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, object.data());
  packed_layout.material_id = f.host.texture(GL_R32UI, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, material.data());
  gl::InkTextureStyle style;
  const auto& colors = kTypeColors;
  std::copy(&colors[0][0], &colors[0][0] + 15, &style.colors[0][0]);
  std::vector<float> images[2];
  int i = 0;
  for (const gl::InkTextureInputs* in : {&planar, static_cast<const gl::InkTextureInputs*>(&packed_layout)}) {
    const GLuint out = f.host.texture(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, nullptr);
    const inkwell::Status s = gl::detect_ink_textures(*f.ctx, *in, {}, out, style);
    ASSERT_TRUE(s.ok()) << s.message();
    images[i++] = f.host.read(out, w, h, 4);
  }
  size_t inked = 0;
  for (size_t k = 0; k < n; ++k) inked += images[0][k * 4 + 3] > 0;
  EXPECT_GT(inked, n / 100);  // the comparison below is of real lines
  EXPECT_EQ(images[0], images[1]);
}

TEST(GlInkTextures, BadInputsAreClearErrors) {
  Fixture f;
  INKWELL_OPEN(f, false);
  const int w = 8, h = 6;
  const PlaneF depth(w, h, 1, 2.f);
  const GLuint d = f.host.float_texture(depth);
  const GLuint n = f.host.float_texture(inkwell::test::constant_normals(w, h, 0, 0, 1));
  const GLuint out = f.host.texture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  const GLuint small = f.host.float_texture(PlaneF(4, 4, 1, 2.f));
  std::vector<unsigned> ids(static_cast<size_t>(w) * h, 1u);
  const GLuint uint_ids = f.host.texture(GL_R32UI, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, ids.data());
  const GLuint depth_buffer = f.host.texture(GL_DEPTH_COMPONENT32F, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  auto base = [&] {
    gl::InkTextureInputs in;
    in.width = w;
    in.height = h;
    in.depth = d;
    in.normal = n;
    return in;
  };
  struct Case {
    const char* what;
    gl::InkTextureInputs in;
    GLuint out;
    inkwell::ErrorKind kind;
    const char* message;
  };
  std::vector<Case> cases;
  auto add = [&](const char* what, auto edit, GLuint o, inkwell::ErrorKind k, const char* msg) {
    gl::InkTextureInputs in = base();
    edit(in);
    cases.push_back({what, in, o, k, msg});
  };
  using K = inkwell::ErrorKind;
  add("size", [&](auto& in) { in.depth = small; }, out, K::Input, "depth texture");
  const GLuint float_ids = f.host.float_texture(PlaneF(w, h, 1, 1.f));
  add("int valid", [&](auto& in) { in.valid = uint_ids; }, out, K::Input, "must be float or unorm");
  add("mixed ids", [&](auto& in) { in.object_id = uint_ids, in.material_id = float_ids; }, out, K::Input,
      "must both be float or both R32UI");
  add("depth channel", [&](auto& in) { in.depth_channel = 2; }, out, K::Usage, "depth_channel = 2");
  add("depth ids", [&](auto& in) { in.object_id = depth_buffer; }, out, K::Input, "R32UI");
  add("no name", [&](auto& in) { in.normal = 4242; }, out, K::Input, "is not a texture of the current context");
  add("no depth", [&](auto& in) { in.depth = 0; }, out, K::Input, "needs a depth texture");
  add("both", [&](auto& in) { in.packed = d; }, out, K::Usage, "either the packed texture");
  add("no range", [&](auto& in) { in.depth = in.normal = 0, in.packed = out; }, out, K::Usage,
      "packed_range is missing");
  add("no output", [](auto&) {}, 0, K::Usage, "no output texture");
  add("depth output", [](auto&) {}, depth_buffer, K::Input, "not colour-renderable");
  add("empty", [](auto& in) { in.width = 0; }, out, K::Input, "0x6");
  for (const Case& c : cases) {
    const inkwell::Status s = gl::detect_ink_textures(*f.ctx, c.in, {}, c.out);
    EXPECT_EQ(s.kind(), c.kind) << c.what << ": " << s.message();
    EXPECT_NE(s.message().find(c.message), std::string::npos) << c.what << ": " << s.message();
    EXPECT_EQ(s.message().rfind("ink (gl): ", 0), 0u) << s.message();
  }
  // Another context current: an Input error, nothing drawn into the wrong context.
  inkwell::test::HostRenderer other;
  ASSERT_TRUE(other.open(f.error)) << f.error;
  const inkwell::Status s = gl::detect_ink_textures(*f.ctx, base(), {}, out);
  EXPECT_EQ(s.kind(), inkwell::ErrorKind::Input);
  EXPECT_NE(s.message().find("is not current on this thread"), std::string::npos) << s.message();
  ASSERT_TRUE(f.host.make_current());
}

TEST(GlInkTextures, AdoptNeedsALoaderAndACurrentContext) {
  auto none = gl::adopt_current_context(nullptr);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.status().message().find("GetProcAddress"), std::string::npos);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // release whatever is current
  auto no_current = gl::adopt_current_context(&OSMesaGetProcAddress, &inkwell::test::osmesa_current);
  ASSERT_FALSE(no_current.ok());
  EXPECT_EQ(no_current.status().kind(), inkwell::ErrorKind::Input);
  EXPECT_NE(no_current.status().message().find("no context is current"), std::string::npos);
}
