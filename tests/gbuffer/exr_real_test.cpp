// read_gbuffer on real files from ../shared/data. Expected values are read
// independently through OIIO's ImageBuf in the test.
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include <cmath>

#include <inkwell/test/shared_data.h>

using namespace inkwell;
using namespace inkwell::gbuffer;

namespace {

// Pixel (x, y) channel `name` of subimage `part` in absolute (data-window) coordinates, via OIIO.
struct OiioImage {
  OIIO::ImageBuf buf;
  OiioImage(const std::string& path, int part) : buf(path, part, 0) { buf.read(part, 0, true, OIIO::TypeDesc::FLOAT); }
  int channel(const std::string& name) const { return buf.spec().channelindex(name); }
  float get(int x, int y, int c) const { return buf.getchannel(x, y, 0, c); }
};

}  // namespace

TEST(ExrReal, BunnyBlenderPresetAndBackgroundCount) {
  for (const char* scene : {"scenes/bunny/gbuffer.exr", "scenes/far/gbuffer.exr"}) {
    INKWELL_REQUIRE_SHARED(path, scene);
    Expected<GBuffer> gb = read_gbuffer(path);
    ASSERT_TRUE(gb.ok()) << gb.status().message();
    EXPECT_NE(gb->notes.front().find("passes: color <- ViewLayer.Combined.R, ViewLayer.Combined.G, "
                                     "ViewLayer.Combined.B, ViewLayer.Combined.A: blender's Combined"),
              std::string::npos)
        << gb->notes.front();
    EXPECT_EQ(gb->normal_space, NormalSpace::World);
    for (const std::string& s : semantic_names()) EXPECT_TRUE(gb->has(s)) << s;

    OiioImage ref(path, 0);
    const int zc = ref.channel("ViewLayer.Depth.Z");
    const int ic = ref.channel("ViewLayer.IndexOB.X");
    ASSERT_GE(zc, 0);
    size_t expected_background = 0, actual_background = 0, mismatches = 0;
    for (int y = 0; y < gb->height; ++y) {
      for (int x = 0; x < gb->width; ++x) {
        const float z = ref.get(x, y, zc);
        expected_background += z == 1e10f;
        actual_background += gb->valid.at(x, y) == 0;
        mismatches += gb->planes[kDepth].at(x, y) != z;
        mismatches += gb->planes[kObjectId].at(x, y) != ref.get(x, y, ic);
      }
    }
    EXPECT_EQ(actual_background, expected_background) << scene;
    EXPECT_EQ(mismatches, 0u) << scene;
    if (std::string(scene).find("far") != std::string::npos) {
      EXPECT_GT(expected_background, static_cast<size_t>(gb->width) * gb->height * 9 / 10);  // scenes/README.md: 98 %
    }
  }
}

TEST(ExrReal, DisplayWindowFilesMapDataIntoTheDisplayFrame) {
  for (const char* name : {"openexr-images/DisplayWindow/t07.exr", "openexr-images/DisplayWindow/t08.exr",
                           "openexr-images/DisplayWindow/t09.exr"}) {
    INKWELL_REQUIRE_SHARED(path, name);
    Expected<GBuffer> gb = read_gbuffer(path);
    ASSERT_TRUE(gb.ok()) << gb.status().message();
    OiioImage ref(path, 0);
    const OIIO::ImageSpec& s = ref.buf.spec();
    ASSERT_EQ(gb->width, s.full_width);
    ASSERT_EQ(gb->height, s.full_height);
    const PlaneF& c = gb->planes.at(kColor);
    size_t covered = 0, mismatches = 0;
    for (int row = 0; row < gb->height; ++row) {
      for (int col = 0; col < gb->width; ++col) {
        const int x = col + s.full_x, y = row + s.full_y;
        const bool inside = x >= s.x && x < s.x + s.width && y >= s.y && y < s.y + s.height;
        covered += inside;
        for (int k = 0; k < 3; ++k) {
          const float expect = inside ? ref.get(x, y, ref.channel(k == 0 ? "R" : k == 1 ? "G" : "B")) : 0.0f;
          mismatches += c.at(col, row, k) != expect;
        }
        mismatches += gb->valid.at(col, row) != (inside ? 1 : 0);
        mismatches += c.at(col, row, 3) != (inside ? 1.0f : 0.0f);
      }
    }
    EXPECT_EQ(mismatches, 0u) << name;
    if (std::string(name).find("t09") != std::string::npos) EXPECT_EQ(covered, 0u);  // no overlap
    else EXPECT_GT(covered, 0u);
  }
}

TEST(ExrReal, BeachballDepthComesFromItsOwnPart) {
  INKWELL_REQUIRE_SHARED(path, "openexr-images/Beachball/multipart.0001.exr");
  Expected<ExrInfo> info = probe_exr(path);
  ASSERT_TRUE(info.ok()) << info.status().message();
  int z_part = -1;
  for (const ChannelInfo& ch : info->channels) {
    if (ch.name == "Z" && z_part < 0) z_part = ch.part;
  }
  ASSERT_GT(z_part, 0) << "Z should live in a part of its own";
  ReadParams p;
  p.semantics = {kDepth};
  Expected<GBuffer> gb = read_gbuffer(path, p);
  ASSERT_TRUE(gb.ok()) << gb.status().message();
  OiioImage ref(path, z_part);
  const OIIO::ImageSpec& s = ref.buf.spec();
  EXPECT_EQ(gb->width, s.full_width);
  size_t mismatches = 0, valid = 0;
  for (int y = s.y; y < s.y + s.height; ++y) {
    for (int x = s.x; x < s.x + s.width; ++x) {
      const int col = x - s.full_x, row = y - s.full_y;
      if (col < 0 || row < 0 || col >= gb->width || row >= gb->height) continue;
      float z = ref.get(x, y, 0);
      if (!std::isfinite(z)) z = 0;
      mismatches += gb->planes[kDepth].at(col, row) != z;
      valid += gb->valid.at(col, row);
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(valid, 0u);
  EXPECT_LT(valid, static_cast<size_t>(gb->width) * gb->height);  // outside the Z data window: background
}

TEST(ExrRealError, DeepSubsampledAndDamagedFilesAreCleanErrors) {
  for (const char* name : {"openexr-images/v2/LowResLeftView/Trunks.exr", "openexr-images/Chromaticities/Rec709_YC.exr",
                           "openexr-images/Damaged/memory_DOS_2.1"}) {
    INKWELL_REQUIRE_SHARED(path, name);
    Expected<GBuffer> gb = read_gbuffer(path);
    ASSERT_FALSE(gb.ok()) << name;
    EXPECT_EQ(gb.status().kind(), ErrorKind::Input);
    EXPECT_EQ(gb.status().message().rfind(path + ": ", 0), 0u) << gb.status().message();
    EXPECT_EQ(gb.status().message().find('\n'), std::string::npos);
    if (std::string(name).find("Trunks") != std::string::npos) {
      EXPECT_NE(gb.status().message().find("deep EXR not supported"), std::string::npos);
    }
  }
}

TEST(CameraReal, BunnyNormalsPointTowardTheCamera) {
  INKWELL_REQUIRE_SHARED(exr, "scenes/bunny/gbuffer.exr");
  INKWELL_REQUIRE_SHARED(json, "scenes/bunny/camera.json");
  Expected<Camera> cam = load_camera_json(json, CameraUse::Normals);
  ASSERT_TRUE(cam.ok()) << cam.status().message();
  EXPECT_EQ(cam->width, 960);
  EXPECT_EQ(cam->height, 540);
  EXPECT_DOUBLE_EQ(cam->cx, 480.0);
  ReadParams p;
  p.semantics = {kNormal, kDepth};
  Expected<GBuffer> gb = read_gbuffer(exr, p);
  ASSERT_TRUE(gb.ok()) << gb.status().message();
  const PlaneF world = gb->planes[kNormal];
  ASSERT_TRUE(normals_to_view(*gb, *cam).ok());
  EXPECT_EQ(gb->normal_space, NormalSpace::View);
  const PlaneF& n = gb->planes[kNormal];
  size_t unit = 0, toward = 0;
  for (size_t i = 0; i < n.pixel_count(); ++i) {
    const float* w = &world.data[i * 3];
    const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!gb->valid.data[i] || std::abs(len - 1.0) > 1e-3) continue;
    ++unit;
    toward += n.data[i * 3 + 2] > 0.0f;
    const double vlen = std::sqrt(n.data[i * 3] * n.data[i * 3] + n.data[i * 3 + 1] * n.data[i * 3 + 1] +
                                  n.data[i * 3 + 2] * n.data[i * 3 + 2]);
    ASSERT_NEAR(vlen, 1.0, 1e-5);
  }
  ASSERT_GT(unit, n.pixel_count() / 2);
  EXPECT_GT(toward, unit * 95 / 100) << toward << " of " << unit;
  // Converting twice would be wrong and is refused.
  EXPECT_FALSE(normals_to_view(*gb, *cam).ok());
}
