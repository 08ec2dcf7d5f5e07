// render_gbuffer_textures + read_back against render_gbuffer (the same bytes, notes and
// metadata for every format, with and without ids, for scenes that cover pixels, cover none
// and have no triangle), the handed-over textures' formats and sizes, gl::Texture, and a
// texture deleted before its context leaving no GL error behind.
#include <inkwell/filters/packed_format.h>
#include <inkwell/gl/gbuffer_pass.h>
#include <inkwell/gl/pass_textures.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace filters = inkwell::filters;
namespace scene = inkwell::scene;

namespace {

// The GL enums of the formats (OpenGL 4.5 core, table 8.12), spelled out: the public headers
// carry no GL type.
constexpr unsigned kRgba32f = gl::kTextureRgba32F, kRgba16 = 0x805B, kRgba8 = 0x8058, kR32ui = 0x8236, kR8 = 0x8229;

scene::Scene two_objects() { return inkwell::test::sphere_before_tilted_quad(16, 10); }

// A triangle that lies between pixel centres: drawn, covers none.
scene::Scene covers_no_centre() {
  scene::TriangleMesh m;
  m.positions = {0.001f, 0.001f, -5, 0.05f, 0.001f, -5, 0.001f, 0.05f, -5};
  m.indices = {0, 1, 2};
  return inkwell::test::scene_of({m});
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void expect_identical(const gbuffer::GBuffer& a, const gbuffer::GBuffer& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.valid.data, b.valid.data);
  EXPECT_EQ(a.normal_space, b.normal_space);
  EXPECT_EQ(a.intrinsics.fx, b.intrinsics.fx);
  EXPECT_EQ(a.intrinsics.cy, b.intrinsics.cy);
  EXPECT_EQ(a.notes, b.notes);
  ASSERT_EQ(a.planes.size(), b.planes.size());
  for (const auto& [name, plane] : a.planes) {
    ASSERT_TRUE(b.has(name)) << name;
    EXPECT_EQ(plane.channels, b.planes.at(name).channels) << name;
    EXPECT_TRUE(same_bits(plane.data, b.planes.at(name).data)) << name << ": values differ bitwise";
  }
}

}  // namespace

TEST(GBufferTextures, ReadBackEqualsRenderGBufferByteForByte) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(40, 30, 30);
  const std::vector<std::pair<const char*, scene::Scene>> scenes = {
      {"two objects", two_objects()}, {"covers no centre", covers_no_centre()}, {"empty", scene::Scene{}}};
  for (const auto& [what, s] : scenes) {
    for (auto f : {filters::GBufferFormat::Float32, filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8}) {
      for (bool ids : {true, false}) {
        SCOPED_TRACE(std::string(what) + ", " + filters::to_string(f) + (ids ? ", ids" : ", no ids"));
        gl::GBufferPassParams p;
        p.format = f;
        p.ids = ids;
        p.normals = f == filters::GBufferFormat::Rgba8 ? gbuffer::NormalSpace::View : gbuffer::NormalSpace::World;
        gbuffer::GBuffer direct, after;
        ASSERT_TRUE(gl::render_gbuffer(*ctx, s, cam, p, direct).ok());
        gl::GBufferTextures tex;
        gl::GBufferPassTimings t;
        const inkwell::Status st = gl::render_gbuffer_textures(*ctx, s, cam, p, tex, &t);
        ASSERT_TRUE(st.ok()) << st.message();
        EXPECT_EQ(t.readback_ms, 0);
        EXPECT_EQ(t.decode_ms, 0);
        // The cache re-makes the targets it gave away; the textures stay valid meanwhile.
        ASSERT_TRUE(gl::render_gbuffer(*ctx, s, cam, p, after).ok());
        gbuffer::GBuffer back;
        ASSERT_TRUE(gl::read_back(*ctx, tex, back).ok());
        expect_identical(back, direct);
        expect_identical(after, direct);
      }
    }
  }
}

TEST(GBufferTextures, TexturesHaveTheTargetFormatsAndSizes) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(20, 10, 15);
  const size_t n = 20 * 10;
  struct Case {
    filters::GBufferFormat format;
    bool ids;
    unsigned surface;
    size_t bytes;  // per pixel: surface, then ids (2 x 4) or coverage (1)
  };
  for (const Case& c : {Case{filters::GBufferFormat::Float32, true, kRgba32f, 16 + 8},
                        Case{filters::GBufferFormat::Rgba16, true, kRgba16, 8 + 8},
                        Case{filters::GBufferFormat::Rgba8, false, kRgba8, 4 + 1}}) {
    SCOPED_TRACE(filters::to_string(c.format));
    gl::GBufferPassParams p;
    p.format = c.format;
    p.ids = c.ids;
    gl::GBufferTextures tex;
    ASSERT_TRUE(gl::render_gbuffer_textures(*ctx, two_objects(), cam, p, tex).ok());
    ASSERT_TRUE(tex.surface);
    EXPECT_EQ(tex.surface->internal_format(), c.surface);
    EXPECT_EQ(tex.surface->width(), 20);
    EXPECT_EQ(tex.surface->height(), 10);
    EXPECT_EQ(&tex.surface->context(), ctx);
    EXPECT_EQ(bool(tex.object_id), c.ids);
    EXPECT_EQ(bool(tex.material_id), c.ids);
    EXPECT_EQ(bool(tex.coverage), !c.ids);
    if (c.ids) EXPECT_EQ(tex.object_id->internal_format(), kR32ui);
    else EXPECT_EQ(tex.coverage->internal_format(), kR8);
    EXPECT_EQ(tex.bytes(), n * c.bytes);
    EXPECT_EQ(tex.meta.width, 20);
    EXPECT_TRUE(tex.meta.planes.empty());
    EXPECT_EQ(tex.range.near_depth, static_cast<float>(cam.near_clip));
    EXPECT_EQ(tex.range.far_depth, static_cast<float>(cam.far_clip));
    EXPECT_GT(tex.triangles, 0u);
  }
}

TEST(GBufferTextures, EachCallHandsOverFreshTextures) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(16, 12, 10);
  gl::GBufferTextures a, b;
  ASSERT_TRUE(gl::render_gbuffer_textures(*ctx, two_objects(), cam, {}, a).ok());
  ASSERT_TRUE(gl::render_gbuffer_textures(*ctx, two_objects(), cam, {}, b).ok());
  EXPECT_NE(a.surface->name(), b.surface->name());
  EXPECT_NE(a.object_id->name(), b.object_id->name());
  gbuffer::GBuffer ga, gb;
  ASSERT_TRUE(gl::read_back(*ctx, a, ga).ok());
  ASSERT_TRUE(gl::read_back(*ctx, b, gb).ok());
  expect_identical(ga, gb);
}

TEST(GBufferTextures, ReadBackRejectsMissingOrMismatchedTextures) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(16, 12, 10);
  gl::GBufferTextures tex;
  ASSERT_TRUE(gl::render_gbuffer_textures(*ctx, two_objects(), cam, {}, tex).ok());
  gbuffer::GBuffer out;
  out.width = 7;  // untouched on error
  gl::GBufferTextures no_ids = tex;
  no_ids.material_id.reset();
  inkwell::Status st = gl::read_back(*ctx, no_ids, out);
  EXPECT_EQ(st.kind(), inkwell::ErrorKind::Usage);
  EXPECT_NE(st.message().find("material_id is null"), std::string::npos) << st.message();
  gl::GBufferTextures resized = tex;
  resized.meta.width = 15;
  st = gl::read_back(*ctx, resized, out);
  EXPECT_EQ(st.kind(), inkwell::ErrorKind::Usage);
  EXPECT_NE(st.message().find("16x12, expected 15x12"), std::string::npos) << st.message();
  gl::GBufferTextures packed = tex;
  packed.params.format = filters::GBufferFormat::Rgba8;
  EXPECT_EQ(gl::read_back(*ctx, packed, out).kind(), inkwell::ErrorKind::Usage);
  EXPECT_EQ(out.width, 7);
}

TEST(Texture, MakeGivesTheAskedFormatAndBytes) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  struct Case {
    unsigned format;
    size_t texel_bytes;
  };
  for (const Case& c : {Case{kRgba32f, 16}, Case{kRgba16, 8}, Case{kRgba8, 4}, Case{kR32ui, 4}, Case{kR8, 1}}) {
    auto t = gl::Texture::make(*ctx, 5, 3, c.format, "test");
    ASSERT_TRUE(t) << t.status().message();
    EXPECT_NE((*t)->name(), 0u);
    EXPECT_EQ((*t)->internal_format(), c.format);
    EXPECT_EQ((*t)->bytes(), 5u * 3u * c.texel_bytes);
  }
  const auto bad_format = gl::Texture::make(*ctx, 5, 3, 0x1908 /* GL_RGBA: not sized */, "test");
  ASSERT_FALSE(bad_format);
  EXPECT_NE(bad_format.status().message().find("test: texture format not supported"), std::string::npos)
      << bad_format.status().message();
}

TEST(Texture, ReadBackOfAnRgbaTextureChecksTheFormat) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(16, 12, 10);
  gl::GBufferTextures tex;
  ASSERT_TRUE(gl::render_gbuffer_textures(*ctx, two_objects(), cam, {}, tex).ok());
  // The float32 surface is RGBA32F: its texels are the normal and depth planes, interleaved.
  inkwell::PlaneF rgba;
  ASSERT_TRUE(gl::read_back(*ctx, *tex.surface, rgba).ok());
  gbuffer::GBuffer gb;
  ASSERT_TRUE(gl::read_back(*ctx, tex, gb).ok());
  ASSERT_EQ(rgba.channels, 4);
  ASSERT_EQ(rgba.data.size(), 16u * 12u * 4u);
  const inkwell::PlaneF& normal = gb.planes.at(gbuffer::kNormal);
  const inkwell::PlaneF& depth = gb.planes.at(gbuffer::kDepth);
  size_t covered = 0;
  for (size_t i = 0; i < 16 * 12; ++i) {
    if (!gb.valid.data[i]) continue;
    ++covered;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(rgba.data[i * 4 + k], normal.data[i * 3 + k]);
    EXPECT_EQ(rgba.data[i * 4 + 3], depth.data[i]);
  }
  EXPECT_GT(covered, 0u);
  const inkwell::Status st = gl::read_back(*ctx, *tex.object_id, rgba);
  EXPECT_NE(st.message().find("not an RGBA32F texture"), std::string::npos) << st.message();
}

// A texture deleted while its context lives leaves no GL error: the next pass's first check
// (after its program setup) would report one as an Internal error.
TEST(Texture, DestroyedBeforeItsContextLeavesNoGlError) {
  std::unique_ptr<gl::Context> ctx = inkwell::test::open_test_context(inkwell::test::test_context_params());
  ASSERT_TRUE(ctx);
  const gbuffer::Camera cam = inkwell::test::simple_camera(16, 12, 10);
  {
    gl::GBufferTextures tex;
    ASSERT_TRUE(gl::render_gbuffer_textures(*ctx, two_objects(), cam, {}, tex).ok());
    auto extra = gl::Texture::make(*ctx, 8, 8, kRgba32f, "test");
    ASSERT_TRUE(extra);
  }
  gbuffer::GBuffer gb;
  const inkwell::Status st = gl::render_gbuffer(*ctx, two_objects(), cam, {}, gb);
  EXPECT_TRUE(st.ok()) << st.message();
}
