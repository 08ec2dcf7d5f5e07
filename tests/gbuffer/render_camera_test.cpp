// gbuffer::Camera as a render camera: look-at against hand-derived matrices, Blender's
// camera.json read for rendering, resizing, validation messages.
#include <inkwell/gbuffer/camera.h>

#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/text.h>
#include <inkwell/test/shared_data.h>

#include <array>
#include <cmath>

namespace {

using inkwell::gbuffer::Camera;
using inkwell::gbuffer::CameraUse;
using inkwell::gbuffer::load_camera_json;
using inkwell::gbuffer::look_at_camera;
using inkwell::gbuffer::Mat4;
using inkwell::test::contains;
using inkwell::test::ScratchDir;

constexpr double kPi = 3.14159265358979323846;

void expect_matrix(const Mat4& got, const Mat4& want, double tol) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(got[i][j], want[i][j], tol) << "[" << i << "][" << j << "]";
  }
}

std::array<double, 3> apply(const Mat4& m, const std::array<double, 3>& p) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3];
  return r;
}

TEST(LookAtCamera, DownMinusZFromPlusFiveIsATranslation) {
  // eye (0,0,5) looking at the origin with +Y up: forward f = (0,0,-1), right = f x up =
  // (1,0,0), up' = right x f = (0,1,0): rotation = identity, translation -R*eye = (0,0,-5).
  auto c = look_at_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 90, 960, 540, 0.1, 100);
  ASSERT_TRUE(c.ok()) << c.status().message();
  expect_matrix(c->view, Mat4{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, -5}, {0, 0, 0, 1}}}, 1e-12);
  // fov 90: fy = 540/2 / tan(45 deg) = 270; fx = fy; principal point at the centre.
  EXPECT_NEAR(c->fy, 270, 1e-9);
  EXPECT_NEAR(c->fx, 270, 1e-9);
  EXPECT_EQ(c->cx, 480);
  EXPECT_EQ(c->cy, 270);
  EXPECT_EQ(c->near_clip, 0.1);
  EXPECT_EQ(c->far_clip, 100);
}

TEST(LookAtCamera, ZUpSideViewByHand) {
  // eye (3,0,0) looking at the origin, Z up: f = (-1,0,0); right = f x up = (0,1,0);
  // up' = right x f = (0,0,1); rows (right, up', -f) = ((0,1,0), (0,0,1), (1,0,0)),
  // translation -(row . eye) = (0, 0, -3).
  auto c = look_at_camera({3, 0, 0}, {0, 0, 0}, {0, 0, 1}, 60, 640, 480, 0.5, 50);
  ASSERT_TRUE(c.ok()) << c.status().message();
  expect_matrix(c->view, Mat4{{{0, 1, 0, 0}, {0, 0, 1, 0}, {1, 0, 0, -3}, {0, 0, 0, 1}}}, 1e-12);
  // The target is straight ahead at distance 3; world +Y is to the camera's right.
  const auto ahead = apply(c->view, {0, 0, 0});
  EXPECT_NEAR(ahead[2], -3, 1e-12);
  EXPECT_NEAR(apply(c->view, {0, 1, 0})[0], 1, 1e-12);
  EXPECT_NEAR(c->fy, 240 / std::tan(30 * kPi / 180), 1e-9);
}

TEST(LookAtCamera, RejectsBadInput) {
  auto fov = look_at_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 180, 960, 540, 0.1, 100);
  ASSERT_FALSE(fov.ok());
  EXPECT_TRUE(contains(fov.status().message(), "fov_y_deg = 180 is outside (0, 180)")) << fov.status().message();
  auto same = look_at_camera({1, 1, 1}, {1, 1, 1}, {0, 1, 0}, 40, 960, 540, 0.1, 100);
  EXPECT_TRUE(contains(same.status().message(), "eye and target coincide")) << same.status().message();
  auto parallel = look_at_camera({0, 5, 0}, {0, 0, 0}, {0, 1, 0}, 40, 960, 540, 0.1, 100);
  EXPECT_TRUE(contains(parallel.status().message(), "parallel")) << parallel.status().message();
  auto clip = look_at_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 40, 960, 540, 10, 1);
  EXPECT_TRUE(contains(clip.status().message(), "far_clip = 1 must be finite and > near_clip = 10")) << clip.status().message();
}

TEST(CameraValidate, MessagesNameFieldAndValue) {
  Camera c;
  c.width = 960, c.height = 540;
  c.fx = c.fy = 500;
  c.cx = 480, c.cy = 270;
  EXPECT_TRUE(validate(c).ok()) << validate(c).message();
  Camera w = c;
  w.width = 0;
  EXPECT_EQ(validate(w).message(), "Camera: width = 0 is outside [1, 16384]");
  Camera f = c;
  f.fx = -2;
  EXPECT_EQ(validate(f).message(), "Camera: fx = -2 px must be finite and > 0");
  Camera s = c;
  s.view[0][0] = 2;  // a scaled camera is not rigid
  EXPECT_TRUE(contains(validate(s).message(), "view is not a rigid transform")) << validate(s).message();
  Camera p = c;
  p.view[3][2] = 1;
  EXPECT_TRUE(contains(validate(p).message(), "expected (0, 0, 0, 1)")) << validate(p).message();
}

TEST(CameraResize, ScalesIntrinsicsPerAxis) {
  auto c = look_at_camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 90, 960, 540, 0.1, 100);
  ASSERT_TRUE(c.ok());
  const Camera half = inkwell::gbuffer::resized(*c, 480, 270);
  EXPECT_EQ(half.width, 480);
  EXPECT_EQ(half.height, 270);
  EXPECT_NEAR(half.fx, 135, 1e-9);
  EXPECT_NEAR(half.fy, 135, 1e-9);
  EXPECT_NEAR(half.cx, 240, 1e-9);
  EXPECT_NEAR(half.cy, 135, 1e-9);
  // Wider only: fx, cx double, fy, cy stay.
  const Camera wide = inkwell::gbuffer::resized(*c, 1920, 540);
  EXPECT_NEAR(wide.fx, 540, 1e-9);
  EXPECT_NEAR(wide.cx, 960, 1e-9);
  EXPECT_NEAR(wide.fy, 270, 1e-9);
  EXPECT_NEAR(wide.cy, 270, 1e-9);
  expect_matrix(wide.view, c->view, 0);
}

TEST(BlenderCameraJson, SuzanneTrio) {
  INKWELL_REQUIRE_SHARED(path, "scenes/suzanne_trio/camera.json");
  auto c = load_camera_json(path, CameraUse::Render);
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->width, 960);
  EXPECT_EQ(c->height, 540);
  // 35 mm lens on a 36 mm wide sensor spanning 960 px: fx = fy = 35 / 36 * 960 = 933.33.
  EXPECT_NEAR(c->fx, 35.0 / 36.0 * 960, 1e-6);
  EXPECT_NEAR(c->fy, 35.0 / 36.0 * 960, 1e-6);
  EXPECT_EQ(c->cx, 480);
  EXPECT_EQ(c->cy, 270);
  EXPECT_NEAR(c->near_clip, 0.1, 1e-6);
  EXPECT_EQ(c->far_clip, 250);
  // The scene's description: camera at (0, -8, 0.8), pitched ~1.1 degrees down, looking +Y.
  // view maps the camera position to the origin and +Y world to (about) -Z camera.
  const auto eye = apply(c->view, {0, -8, 0.8});
  for (double v : eye) EXPECT_NEAR(v, 0, 1e-5);
  const auto ahead = apply(c->view, {0, 92, 0.8});
  EXPECT_NEAR(ahead[2], -100, 0.1);
  EXPECT_EQ(c->source, path);
}

TEST(BlenderCameraJson, ErrorsNameFileAndKey) {
  ScratchDir dir;
  const std::string base = R"("resolution": [640, 480], "clip_start": 0.1,
      "view_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]])";
  auto no_fx = load_camera_json(
      dir.write("a.json", "{" + base + R"(, "clip_end": 10, "intrinsics_px": {"fy": 1, "cx": 1, "cy": 1}})"), CameraUse::Render);
  ASSERT_FALSE(no_fx.ok());
  EXPECT_EQ(no_fx.status().message(), dir.file("a.json") + ": key \"intrinsics_px.fx\": missing");
  auto bad_res = load_camera_json(dir.write("b.json", R"({"resolution": [640], "intrinsics_px": {}})"), CameraUse::Render);
  EXPECT_EQ(bad_res.status().message(), dir.file("b.json") + ": key \"resolution\": expected [width, height], positive integers (got [640])");
  auto clip = load_camera_json(dir.write(
      "c.json", "{" + base + R"(, "intrinsics_px": {"fx": 500, "fy": 500, "cx": 320, "cy": 240}, "clip_end": 0.01})"), CameraUse::Render);
  EXPECT_TRUE(contains(clip.status().message(), "c.json: Camera: far_clip = 0.01")) << clip.status().message();
  auto syntax = load_camera_json(dir.write("d.json", "{\"resolution\": [640, 480],,}"), CameraUse::Render);
  EXPECT_TRUE(contains(syntax.status().message(), "d.json: not valid JSON")) << syntax.status().message();
  auto missing = load_camera_json(dir.file("none.json"), CameraUse::Render);
  EXPECT_EQ(missing.status().message(), dir.file("none.json") + ": file not found");
}

TEST(BlenderCameraJson, CameraToWorldAloneIsInverted) {
  ScratchDir dir;
  // Camera at (1, 2, 3) with the world's axes: view = translation by (-1, -2, -3).
  const std::string text = R"({"resolution": [640, 480], "clip_start": 0.1, "clip_end": 10,
      "intrinsics_px": {"fx": 500, "fy": 500, "cx": 320, "cy": 240},
      "camera_to_world": [[1,0,0,1],[0,1,0,2],[0,0,1,3],[0,0,0,1]]})";
  auto c = load_camera_json(dir.write("cam.json", text), CameraUse::Render);
  ASSERT_TRUE(c.ok()) << c.status().message();
  expect_matrix(c->view, Mat4{{{1, 0, 0, -1}, {0, 1, 0, -2}, {0, 0, 1, -3}, {0, 0, 0, 1}}}, 1e-12);
}

}  // namespace
