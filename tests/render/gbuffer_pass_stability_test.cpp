// render_gbuffer's hard cases: nothing to draw, nothing visible, degenerate, non-finite or huge
// geometry, zero normals, bad ids, bad parameters, sizes beyond the GL limit, target reuse.
// Whatever the input, no plane may hold NaN/Inf, in any format.
#include <inkwell/filters/packed_format.h>
#include <inkwell/gl/gbuffer_pass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <inkwell/test/gbuffer_pass_util.h>
#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace filters = inkwell::filters;
namespace scene = inkwell::scene;
using inkwell::ErrorKind;

namespace {

inkwell::Status try_render(const scene::Scene& s, const gbuffer::Camera& cam, gbuffer::GBuffer& gb,
                           gl::GBufferPassParams p = {}) {
  gl::Context* ctx = inkwell::test::test_context();
  if (!ctx) return inkwell::Status::internal_error("no context");
  return gl::render_gbuffer(*ctx, s, cam, p, gb);
}

using inkwell::test::kGBufferFormats;
using inkwell::test::render_every_format;
using inkwell::test::valid_count;

void expect_all_background(const gbuffer::GBuffer& gb) {
  EXPECT_EQ(valid_count(gb), 0u);
  for (float d : gb.planes.at(gbuffer::kDepth).data) ASSERT_EQ(d, 1e10f);
  for (float n : gb.planes.at(gbuffer::kNormal).data) ASSERT_EQ(n, 0.0f);
  for (float id : gb.planes.at(gbuffer::kObjectId).data) ASSERT_EQ(id, 0.0f);
}

}  // namespace

TEST(GBufferPassStability, EmptySceneIsAllBackgroundWithANote) {
  const auto cam = inkwell::test::simple_camera();
  const auto gb = render_every_format(scene::Scene{}, cam);
  expect_all_background(gb);
  EXPECT_TRUE(inkwell::test::has_note(gb, "no drawable triangles")) << gb.notes.front();
  const auto empty_mesh = render_every_format(inkwell::test::scene_of({scene::TriangleMesh{}}), cam);
  expect_all_background(empty_mesh);
}

TEST(GBufferPassStability, MeshOutsideTheFrustumIsAllBackground) {
  const auto cam = inkwell::test::simple_camera();
  for (const auto& m : {inkwell::test::quad(-1, 1, -1, 1, 5),        // behind the camera
                        inkwell::test::quad(-1, 1, -1, 1, -200),     // beyond far (100)
                        inkwell::test::quad(-1, 1, -1, 1, -0.05),    // before near (0.1)
                        inkwell::test::quad(50, 60, -1, 1, -5)}) {   // to the side
    const auto gb = render_every_format(inkwell::test::scene_of({m}), cam);
    expect_all_background(gb);
    EXPECT_TRUE(inkwell::test::has_note(gb, "no triangle covers a pixel centre"));
  }
}

TEST(GBufferPassStability, DegenerateTrianglesDrawNothing) {
  const auto cam = inkwell::test::simple_camera();
  scene::TriangleMesh m;
  m.positions = {-1, -1, -5, 0, 0, -5, 1, 1, -5,   // collinear
                 -1, 1, -5, -1, 1, -5, 1, -1, -5,  // two corners equal
                 0, 0, -5};                        // all three equal (index 6 thrice)
  m.indices = {0, 1, 2, 3, 4, 5, 6, 6, 6};
  m.object_id = {1, 1, 1};
  m.material_id = {1, 1, 1};
  expect_all_background(render_every_format(inkwell::test::scene_of({m}), cam));
  // Smooth degenerate triangles with zero normals: still nothing.
  m.corner_normals.assign(27, 0.f);
  expect_all_background(render_every_format(inkwell::test::scene_of({m}), cam));
}

TEST(GBufferPassStability, NonFiniteAndHugeCoordinatesAreGuarded) {
  const auto cam = inkwell::test::simple_camera();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  scene::TriangleMesh bad;
  bad.positions = {nan, 0, -5, 1, 0, -5, 0, 1, -5,     // NaN corner
                   -1, 0, -5, inf, 0, -5, 0, 1, -5,    // Inf corner
                   -1, 0, -5, 1e30f, 0, -5, 0, 1, -5,  // far beyond the clipper's safe range
                   -1, -1, -5, 1e12f, -1, -5, -1, 1e12f, -5};  // huge but drawable: covers a corner
  bad.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0, 1, 99};  // last: index past the end
  bad.object_id = {1, 1, 1, 1, 1};
  bad.material_id = {1, 1, 1, 1, 1};
  const auto gb = render_every_format(inkwell::test::scene_of({bad, inkwell::test::quad(-1, 1, -1, 1, -4, 2, 2)}), cam);
  EXPECT_TRUE(inkwell::test::has_note(gb, "2 triangles dropped: a corner is not finite"));
  EXPECT_TRUE(inkwell::test::has_note(gb, "1 triangles dropped: a corner lies beyond 1e18"));
  EXPECT_TRUE(inkwell::test::has_note(gb, "1 triangles dropped: an index past"));
  EXPECT_EQ(gb.planes.at(gbuffer::kObjectId).at(32, 24), 2.0f);  // the quad in front
  EXPECT_EQ(gb.planes.at(gbuffer::kObjectId).at(60, 2), 1.0f);   // the huge triangle behind it
  // The huge triangle's depth at a pixel centre is still 5 to float precision of 1e12-sized corners.
  EXPECT_NEAR(gb.planes.at(gbuffer::kDepth).at(60, 2), 5.0f, 1e-2f);
  // A model matrix with NaN is an error naming the mesh, not a silent NaN.
  scene::Scene s = inkwell::test::scene_of({inkwell::test::quad(-1, 1, -1, 1, -4)});
  s.meshes[0].model[0][3] = nan;
  gbuffer::GBuffer out;
  const inkwell::Status st = try_render(s, cam, out);
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_NE(st.message().find("mesh 0 \"mesh0\": model matrix"), std::string::npos) << st.message();
}

TEST(GBufferPassStability, ZeroAndNonFiniteNormalsNeverGiveNaN) {
  const auto cam = inkwell::test::simple_camera();
  auto m = inkwell::test::quad(-1, 1, -1, 1, -5);
  m.corner_normals.assign(18, 0.f);
  m.corner_normals[9] = std::numeric_limits<float>::quiet_NaN();  // second triangle, first corner
  const auto gb = render_every_format(inkwell::test::scene_of({m}), cam);
  EXPECT_EQ(gb.valid.at(32, 24), 1);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(gb.planes.at(gbuffer::kNormal).at(32, 24, k), 0.0f);
  EXPECT_TRUE(inkwell::test::has_note(gb, "6 corner normals were zero or not finite"));
  // Opposite corner normals interpolate through zero at some pixel: still no NaN.
  auto opposed = inkwell::test::quad(-1, 1, -1, 1, -5);
  opposed.corner_normals = {1, 0, 0, -1, 0, 0, -1, 0, 0, 1, 0, 0, -1, 0, 0, -1, 0, 0};
  render_every_format(inkwell::test::scene_of({opposed}), cam);
}

TEST(GBufferPassStability, BadIdsAreInputErrors) {
  const auto cam = inkwell::test::simple_camera();
  gbuffer::GBuffer gb;
  auto zero = inkwell::test::quad(-1, 1, -1, 1, -5, 0, 1);
  inkwell::Status st = try_render(inkwell::test::scene_of({zero}), cam, gb);
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_NE(st.message().find("object_id 0"), std::string::npos) << st.message();
  gl::GBufferPassParams no_ids;
  no_ids.ids = false;  // without id targets the ids are not read
  EXPECT_TRUE(try_render(inkwell::test::scene_of({zero}), cam, gb, no_ids).ok());
  auto short_ids = inkwell::test::quad(-1, 1, -1, 1, -5);
  short_ids.material_id = {1};
  st = try_render(inkwell::test::scene_of({short_ids}), cam, gb);
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_NE(st.message().find("material_id holds 1 values for 2 triangles"), std::string::npos) << st.message();
  auto none = inkwell::test::quad(-1, 1, -1, 1, -5);
  none.object_id.clear();
  ASSERT_TRUE(try_render(inkwell::test::scene_of({none}), cam, gb).ok());
  EXPECT_EQ(gb.planes.at(gbuffer::kObjectId).at(32, 24), 1.0f);
  EXPECT_TRUE(inkwell::test::has_note(gb, "no object_id per triangle; drawn as 1"));
}

TEST(GBufferPassStability, BadParametersAndCamerasAreUsageErrors) {
  const auto s = inkwell::test::scene_of({inkwell::test::quad(-1, 1, -1, 1, -5)});
  gbuffer::GBuffer gb;
  gl::GBufferPassParams p;
  p.normals = gbuffer::NormalSpace::Unknown;
  inkwell::Status st = try_render(s, inkwell::test::simple_camera(), gb, p);
  EXPECT_EQ(st.kind(), ErrorKind::Usage);
  EXPECT_NE(st.message().find("GBufferPassParams.normals"), std::string::npos) << st.message();
  p = {};
  p.background_depth = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(try_render(s, inkwell::test::simple_camera(), gb, p).kind(), ErrorKind::Usage);
  auto cam = inkwell::test::simple_camera();
  cam.far_clip = cam.near_clip;
  st = try_render(s, cam, gb);
  EXPECT_EQ(st.kind(), ErrorKind::Usage);
  EXPECT_NE(st.message().find("far_clip"), std::string::npos) << st.message();
  cam = inkwell::test::simple_camera();
  cam.fx = 0;
  EXPECT_EQ(try_render(s, cam, gb).kind(), ErrorKind::Usage);
  cam = inkwell::test::simple_camera();
  cam.view[3][2] = 1;  // projective, not a camera
  EXPECT_EQ(try_render(s, cam, gb).kind(), ErrorKind::Usage);
}

TEST(GBufferPassStability, SizeAboveTheGlLimitIsAnInputError) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gl::SizeLimit lim = ctx->max_size();
  for (auto [w, h] : {std::pair{lim.width + 1, 16}, std::pair{16, lim.height + 1}}) {
    auto cam = inkwell::test::simple_camera(w, h);
    gbuffer::GBuffer gb;
    gb.width = 3;  // untouched on error
    const inkwell::Status st = try_render(inkwell::test::scene_of({inkwell::test::quad(-1, 1, -1, 1, -5)}), cam, gb);
    EXPECT_EQ(st.kind(), ErrorKind::Input);
    EXPECT_NE(st.message().find("exceeds the GL limit"), std::string::npos) << st.message();
    EXPECT_EQ(gb.width, 3);
  }
}

// The context keeps the last size's targets: alternating sizes, formats and ids must give the
// same planes as the first call of each kind.
TEST(GBufferPassStability, ReusedTargetsGiveTheSameResult) {
  const auto s = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, -6}, 1.5, 24, 12, true)});
  std::vector<gbuffer::GBuffer> first;
  for (int round = 0; round < 2; ++round) {
    int k = 0;
    for (auto f : kGBufferFormats) {
      for (bool ids : {true, false}) {
        for (int w : {64, 40}) {
          gl::GBufferPassParams p;
          p.format = f;
          p.ids = ids;
          gbuffer::GBuffer gb;
          ASSERT_TRUE(try_render(s, inkwell::test::simple_camera(w, 48), gb, p).ok());
          if (round == 0) {
            first.push_back(gb);
          } else {
            EXPECT_EQ(gb.valid.data, first[k].valid.data);
            EXPECT_EQ(gb.planes.at(gbuffer::kDepth).data, first[k].planes.at(gbuffer::kDepth).data);
            EXPECT_EQ(gb.planes.at(gbuffer::kNormal).data, first[k].planes.at(gbuffer::kNormal).data);
          }
          ++k;
        }
      }
    }
  }
}
