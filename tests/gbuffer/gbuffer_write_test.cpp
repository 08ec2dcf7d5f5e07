// write_gbuffer: what it writes, read_gbuffer (preset blender) and load_camera_json read back
// exactly; a G-buffer without a plane it writes is refused before any file appears.
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "exr_fixture.h"

using namespace inkwell;
using namespace inkwell::gbuffer;
using inkwell::test::ScratchDir;

namespace {

// 3x2, world-space normals along the axes, one background pixel (depth 1e10, ids 0).
GBuffer small_gbuffer() {
  GBuffer gb;
  gb.width = 3, gb.height = 2;
  PlaneF n(3, 2, 3, 0.f), d(3, 2, 1, 1e10f), ob(3, 2, 1, 0.f), ma(3, 2, 1, 0.f);
  for (int i = 0; i < 5; ++i) {
    n.data[static_cast<size_t>(i * 3 + i % 3)] = (i % 2) ? -1.f : 1.f;
    d.data[static_cast<size_t>(i)] = 2.5f + 0.25f * i;
    ob.data[static_cast<size_t>(i)] = static_cast<float>(1 + i % 2);
    ma.data[static_cast<size_t>(i)] = static_cast<float>(3 + i % 3);
  }
  gb.planes[kNormal] = n, gb.planes[kDepth] = d, gb.planes[kObjectId] = ob, gb.planes[kMaterialId] = ma;
  return gb;
}

}  // namespace

TEST(WriteGBuffer, ReadersGetBackThePlanesAndTheCamera) {
  ScratchDir dir;
  const GBuffer gb = small_gbuffer();
  const PlaneF beauty(3, 2, 4, 0.5f);
  auto cam = look_at_camera({1, 2, 3}, {0, 0.5, 0}, {0, 1, 0}, 37, 3, 2, 0.25, 40);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  GBufferFileInfo info;
  info.camera_path = dir.file("g.camera.json");
  info.format = "float32";
  info.renderer = "test";
  const std::string exr = dir.file("g.exr");
  ASSERT_TRUE(write_gbuffer(exr, gb, beauty, *cam, info).ok());

  auto back = load_camera_json(info.camera_path, CameraUse::Render);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->width, 3);
  EXPECT_EQ(back->height, 2);
  EXPECT_EQ(back->fx, cam->fx);
  EXPECT_EQ(back->fy, cam->fy);
  EXPECT_EQ(back->cx, cam->cx);
  EXPECT_EQ(back->cy, cam->cy);
  EXPECT_EQ(back->near_clip, 0.25);
  EXPECT_EQ(back->far_clip, 40);
  EXPECT_EQ(back->view, cam->view);  // doubles written with round-trip precision

  ReadParams rp;
  rp.preset = "blender";
  auto planes = read_gbuffer(exr, rp);
  ASSERT_TRUE(planes.ok()) << planes.status().message();
  for (const char* s : {kNormal, kDepth, kObjectId, kMaterialId}) {
    ASSERT_TRUE(planes->has(s)) << s;
    EXPECT_EQ(planes->planes.at(s).data, gb.planes.at(s).data) << s;
  }
  ASSERT_TRUE(planes->has(kColor));
  EXPECT_EQ(planes->planes.at(kColor).data, beauty.data);
}

TEST(WriteGBufferError, MissingPlaneWritesNothing) {
  ScratchDir dir;
  GBuffer gb = small_gbuffer();
  gb.planes.erase(kObjectId);
  GBufferFileInfo info;
  info.camera_path = dir.file("g.camera.json");
  const Status st = write_gbuffer(dir.file("g.exr"), gb, PlaneF(3, 2, 4, 0.f), Camera{}, info);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("no object_id plane"), std::string::npos) << st.message();
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// The EXR and its sidecar land together or not at all: a sidecar that cannot take its place (a
// folder there) puts back the EXR that was at the path, or leaves none where there was none,
// and leaves no temporary file behind.
TEST(WriteGBufferError, SidecarThatCannotBePlacedLeavesTheEarlierExr) {
  ScratchDir dir;
  const GBuffer gb = small_gbuffer();
  auto cam = look_at_camera({1, 2, 3}, {0, 0.5, 0}, {0, 1, 0}, 37, 3, 2, 0.25, 40);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  GBufferFileInfo info;
  info.camera_path = dir.file("g.camera.json");
  const std::string exr = dir.file("g.exr");
  ASSERT_TRUE(write_gbuffer(exr, gb, PlaneF(3, 2, 4, 0.25f), *cam, info).ok());
  const auto slurp = [](const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string before = slurp(exr);

  info.camera_path = dir.file("folder.camera.json");
  std::filesystem::create_directory(info.camera_path);
  const Status st = write_gbuffer(exr, gb, PlaneF(3, 2, 4, 0.75f), *cam, info);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_EQ(st.message(), info.camera_path + ": cannot put the camera sidecar in place: Is a directory; " + exr +
                              " is as it was");
  EXPECT_EQ(slurp(exr), before);

  const Status fresh = write_gbuffer(dir.file("new.exr"), gb, PlaneF(3, 2, 4, 0.75f), *cam, info);
  ASSERT_FALSE(fresh.ok());
  EXPECT_FALSE(std::filesystem::exists(dir.file("new.exr")));
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(exr).parent_path()))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"folder.camera.json", "g.camera.json", "g.exr"}));
}
