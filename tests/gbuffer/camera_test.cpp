// load_camera_json and normals_to_view on small JSON files written by the test.
#include <inkwell/gbuffer/camera.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "exr_fixture.h"

using namespace inkwell;
using namespace inkwell::gbuffer;
using inkwell::test::ScratchDir;

namespace {
std::string write_text(const ScratchDir& dir, const std::string& name, const std::string& text) {
  const std::string f = dir.file(name);
  std::ofstream(f) << text;
  return f;
}
// A rotation by 90 degrees about Z (x -> y, y -> -x), as a 4x4 row-major JSON matrix with a translation.
const char* kRotZ = "[[0,-1,0,5],[1,0,0,6],[0,0,1,7],[0,0,0,1]]";
}  // namespace

TEST(Camera, ViewMatrixIsPreferredAndRotatesNormals) {
  ScratchDir dir;
  const std::string f = write_text(dir, "cam.json",
                                   std::string("{\"view_matrix\": ") + kRotZ +
                                       ", \"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],"
                                       " \"resolution\": [2, 1], \"intrinsics_px\": {\"fx\": 10, \"fy\": 11, \"cx\": 1, \"cy\": 0.5}}");
  Expected<Camera> cam = load_camera_json(f, CameraUse::Normals);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  EXPECT_EQ(cam->view[0][1], -1.0);
  EXPECT_EQ(cam->view[1][0], 1.0);
  EXPECT_EQ(cam->fy, 11.0);
  GBuffer gb;
  gb.width = 2;
  gb.height = 1;
  gb.planes[kNormal] = PlaneF(2, 1, 3, 0.0f);
  gb.planes[kNormal].at(0, 0, 0) = 2.0f;  // (2,0,0): rotated to (0,2,0), renormalised to (0,1,0)
  ASSERT_TRUE(normals_to_view(gb, *cam).ok());
  EXPECT_NEAR(gb.planes[kNormal].at(0, 0, 0), 0.0, 1e-7);
  EXPECT_NEAR(gb.planes[kNormal].at(0, 0, 1), 1.0, 1e-7);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(gb.planes[kNormal].at(1, 0, c), 0.0f);  // zero stays zero
  EXPECT_EQ(gb.normal_space, NormalSpace::View);
}

TEST(Camera, CameraToWorldIsTransposed) {
  ScratchDir dir;
  const std::string f = write_text(dir, "c2w.json", std::string("{\"camera_to_world\": ") + kRotZ + "}");
  Expected<Camera> cam = load_camera_json(f, CameraUse::Normals);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  EXPECT_EQ(cam->view[0][1], 1.0);
  EXPECT_EQ(cam->view[1][0], -1.0);
  EXPECT_EQ(cam->width, 0);  // unknown
}

TEST(CameraError, MissingAndBadKeysAreNamed) {
  ScratchDir dir;
  struct Case {
    const char* json;
    const char* expect;
  };
  const Case cases[] = {
      {"{\"resolution\": [2, 1]}", "key \"view_matrix\": missing"},
      {"{\"view_matrix\": [[1,0,0]]}", "key \"view_matrix\": expected a 4x4"},
      {"{\"view_matrix\": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}", "key \"view_matrix\": rotation part is not orthonormal"},
      {"{\"camera_to_world\": [[1,0.01,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}", "key \"camera_to_world\": rotation part is not orthonormal"},
      {"{\"view_matrix\": [[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}", "reflection"},
      {"{\"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"resolution\": [0, 5]}", "key \"resolution\""},
      {"{\"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"intrinsics_px\": {\"fx\": 1}}",
       "key \"intrinsics_px.fy\": missing"},
      {"{not json", "not valid JSON"},
      // The keys a normals-only use reads are checked as render checks them (fx = 0 turned
      // borders off without a word), and a camera that is not perspective is refused.
      {"{\"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"intrinsics_px\": {\"fx\": 0, \"fy\": 1, "
       "\"cx\": 0, \"cy\": 0}}",
       "Camera: fx = 0 px must be finite and > 0"},
      {"{\"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"intrinsics_px\": {\"fx\": 5, \"fy\": -5, "
       "\"cx\": 0, \"cy\": 0}}",
       "Camera: fy = -5 px must be finite and > 0"},
      {"{\"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], \"clip_start\": 2, \"clip_end\": 1}",
       "far_clip = 1 must be finite and > near_clip = 2"},
      {"{\"camera_type\": \"ORTHO\", \"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}",
       "key \"camera_type\": \"ORTHO\": inkwell reads perspective cameras only (\"PERSP\")"},
      {"{\"clip_start\": 1, \"clip_start\": 2, \"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}",
       "key \"clip_start\" is given twice in the top object"},
      {"{\"camera_type\": \"PANO\", \"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}",
       "perspective cameras only"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string f = write_text(dir, "bad" + std::to_string(i++) + ".json", c.json);
    Expected<Camera> cam = load_camera_json(f, CameraUse::Normals);
    ASSERT_FALSE(cam.ok()) << c.json;
    EXPECT_EQ(cam.status().kind(), ErrorKind::Input);
    EXPECT_EQ(cam.status().message().rfind(f + ": ", 0), 0u) << cam.status().message();
    EXPECT_NE(cam.status().message().find(c.expect), std::string::npos) << cam.status().message();
  }
  Expected<Camera> missing = load_camera_json(dir.file("none.json"), CameraUse::Normals);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("none.json"), std::string::npos);
}

TEST(CameraError, ResolutionMismatchAndNoNormals) {
  Camera cam;
  cam.width = 4;
  cam.height = 4;
  cam.source = "cam.json";
  GBuffer gb;
  gb.width = 2;
  gb.height = 1;
  gb.planes[kNormal] = PlaneF(2, 1, 3, 0.0f);
  Status st = normals_to_view(gb, cam);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.message(), "cam.json: camera resolution 4x4 differs from the G-buffer's 2x1");
  GBuffer none;
  none.width = 4;
  none.height = 4;
  EXPECT_FALSE(normals_to_view(none, cam).ok());
}
