// render_toon_textures + read_back against render_toon: the same colour, planes, notes and
// light for cel and Gooch shading (with the surface-angle test on too), and the handed-over
// textures' formats and sizes.
#include <inkwell/gl/pass_textures.h>
#include <inkwell/gl/toon_pass.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;

namespace {

constexpr unsigned kRgba32f = gl::kTextureRgba32F, kR32ui = 0x8236;  // GL_R32UI

scene::Scene test_scene() { return inkwell::test::sphere_before_tilted_quad(16, 10); }

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST(ToonTextures, ReadBackEqualsRenderToonByteForByte) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(40, 30, 30);
  for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch}) {
    for (float angle : {0.f, 0.3f}) {
      for (bool empty : {false, true}) {
        SCOPED_TRACE(std::string(gl::to_string(sh)) + " surface_angle " + std::to_string(angle) +
                     (empty ? " empty scene" : ""));
        const scene::Scene s = empty ? scene::Scene{} : test_scene();
        gl::ToonPassParams p;
        p.shading = sh;
        p.surface_angle = angle;
        gl::ToonResult direct;
        ASSERT_TRUE(gl::render_toon(*ctx, s, cam, p, direct).ok());
        gl::ToonTextures tex;
        gl::ToonPassTimings t;
        const inkwell::Status st = gl::render_toon_textures(*ctx, s, cam, p, tex, &t);
        ASSERT_TRUE(st.ok()) << st.message();
        EXPECT_EQ(t.readback_ms, 0);
        EXPECT_EQ(t.decode_ms, 0);
        gl::ToonResult back;
        ASSERT_TRUE(gl::read_back(*ctx, tex, back).ok());
        EXPECT_EQ(back.color.channels, 4);
        EXPECT_TRUE(same_bits(back.color.data, direct.color.data)) << "colour differs bitwise";
        EXPECT_EQ(back.light_world, direct.light_world);
        const gbuffer::GBuffer& a = back.gbuffer;
        const gbuffer::GBuffer& b = direct.gbuffer;
        EXPECT_EQ(a.valid.data, b.valid.data);
        EXPECT_EQ(a.notes, b.notes);
        EXPECT_EQ(a.normal_space, b.normal_space);
        ASSERT_EQ(a.planes.size(), b.planes.size());
        for (const auto& [name, plane] : a.planes)
          EXPECT_TRUE(b.has(name) && same_bits(plane.data, b.planes.at(name).data)) << name;
        // The colour texture alone reads back as the colour (no pixel here needs the NaN guard).
        inkwell::PlaneF color;
        ASSERT_TRUE(gl::read_back(*ctx, *tex.color, color).ok());
        EXPECT_TRUE(same_bits(color.data, direct.color.data));
      }
    }
  }
}

TEST(ToonTextures, TexturesHaveTheTargetFormatsAndSizes) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = inkwell::test::simple_camera(20, 10, 15);
  gl::ToonTextures tex;
  ASSERT_TRUE(gl::render_toon_textures(*ctx, test_scene(), cam, {}, tex).ok());
  ASSERT_TRUE(tex.color && tex.gbuffer.surface && tex.gbuffer.object_id && tex.gbuffer.material_id);
  EXPECT_FALSE(tex.gbuffer.coverage);
  EXPECT_EQ(tex.color->internal_format(), kRgba32f);
  EXPECT_EQ(tex.gbuffer.surface->internal_format(), kRgba32f);
  EXPECT_EQ(tex.gbuffer.object_id->internal_format(), kR32ui);
  EXPECT_EQ(tex.gbuffer.material_id->internal_format(), kR32ui);
  EXPECT_EQ(tex.gbuffer.params.format, inkwell::filters::GBufferFormat::Float32);
  EXPECT_EQ(tex.gbuffer.meta.normal_space, gbuffer::NormalSpace::World);
  EXPECT_EQ(tex.bytes(), 20u * 10u * (16 + 16 + 4 + 4));  // colour, surface, two ids
  // Two calls: two sets of textures, both readable.
  gl::ToonTextures again;
  ASSERT_TRUE(gl::render_toon_textures(*ctx, test_scene(), cam, {}, again).ok());
  EXPECT_NE(again.color->name(), tex.color->name());
  gl::ToonResult a, b;
  ASSERT_TRUE(gl::read_back(*ctx, tex, a).ok());
  ASSERT_TRUE(gl::read_back(*ctx, again, b).ok());
  EXPECT_TRUE(same_bits(a.color.data, b.color.data));
}
