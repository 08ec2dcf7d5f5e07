// A plane decoded from lossily stored channels carries a warning naming the plane, the channels
// and the compression; lossless storage carries none. The rules (gbuffer/src/exr_lossy.cpp)
// are checked against what OpenEXR does: the channels warned about come back changed, the
// others bit for bit.
#include <inkwell/gbuffer/exr_io.h>

#include "exr_fixture.h"

#include <inkwell/test/text.h>

#include <Imath/half.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

namespace {

using inkwell::gbuffer::GBuffer;
using inkwell::test::contains;
using inkwell::test::ScratchDir;
using inkwell::test::TestPart;
using inkwell::test::warnings_of;
using inkwell::test::write_exr;

// A value in [0, 1) from (c, x, y) with every mantissa bit used. Lossy codecs are exact on
// some data, so the test data avoids it: a 4x4 block whose spread fits B44's 6-bit steps comes
// through unchanged (depth gets a wide spread), and pure noise makes DWA's output larger than
// the raw block, which OpenEXR then stores raw (normals are a smooth surface plus 2 % noise).
float noise(int c, int x, int y) {
  std::uint32_t h = std::uint32_t(c) * 73856093u ^ std::uint32_t(x) * 19349663u ^ std::uint32_t(y) * 83492791u;
  h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
  return float(h & 0xffffffu) / float(1u << 24);
}

// Blender's names: depth and normal X, Y, Z in one part.
TestPart blender_part(const std::string& compression, OIIO::TypeDesc type) {
  TestPart p;
  p.name = "ViewLayer";
  p.width = p.height = 32;
  p.channels = {"ViewLayer.Depth.Z", "ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"};
  p.type = type;
  p.compression = compression;
  p.value = [](int c, int x, int y) {
    if (c == 0) return 2.0f + 0.5f * noise(c, x, y);  // depth: spread wider than B44's 6-bit steps
    return 0.6f * std::sin(0.21f * x + 0.13f * y + c) + 0.02f * noise(c, x, y);
  };
  return p;
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return s;
}

// Which of the part's channels come back different from what was written.
std::vector<std::string> changed_channels(const std::string& path, const TestPart& p) {
  auto in = OIIO::ImageInput::open(path);
  std::vector<float> px(size_t(p.width) * p.height * p.channels.size());
  in->read_image(0, 0, 0, int(p.channels.size()), OIIO::TypeDesc::FLOAT, px.data());
  std::vector<std::string> changed;
  for (size_t c = 0; c < p.channels.size(); ++c) {
    bool differs = false;
    for (int y = 0; y < p.height && !differs; ++y)
      for (int x = 0; x < p.width && !differs; ++x) {
        float want = p.value(int(c), x, y);
        if (p.type == OIIO::TypeDesc::HALF) want = float(Imath::half(want));
        differs = px[(size_t(y) * p.width + x) * p.channels.size() + c] != want;
      }
    if (differs) changed.push_back(p.channels[c]);
  }
  return changed;
}

struct Case {
  std::string compression;
  OIIO::TypeDesc type;
  std::vector<std::string> lossy;  // the channels OpenEXR changes, and so the warnings name
};

TEST(ExrLossy, WarningsNameThePlanesOpenExrChanged) {
  const OIIO::TypeDesc half = OIIO::TypeDesc::HALF, flt = OIIO::TypeDesc::FLOAT;
  const std::vector<std::string> all = {"ViewLayer.Depth.Z", "ViewLayer.Normal.X", "ViewLayer.Normal.Y",
                                        "ViewLayer.Normal.Z"};
  const std::vector<Case> cases = {
      {"zip", flt, {}},         {"piz", half, {}},          {"dwaa", flt, {"ViewLayer.Normal.Y"}},
      {"dwab", half, {"ViewLayer.Normal.Y"}}, {"b44", half, all}, {"b44a", flt, {}},
      {"pxr24", flt, all},      {"pxr24", half, {}},
  };
  ScratchDir dir;
  for (const Case& c : cases) {
    const std::string what = c.compression + (c.type == half ? " half" : " float");
    const std::string f = dir.file(c.compression + (c.type == half ? "_half" : "_float") + ".exr");
    const TestPart part = blender_part(c.compression, c.type);
    ASSERT_EQ(write_exr(f, {part}), "") << what;
    // The rules agree with the codec: exactly these channels change.
    EXPECT_EQ(changed_channels(f, part), c.lossy) << what;

    inkwell::gbuffer::ReadParams rp;
    rp.semantics = {"normal", "depth"};
    auto gb = inkwell::gbuffer::read_gbuffer(f, rp);
    ASSERT_TRUE(gb.ok()) << what << ": " << gb.status().message();
    const std::vector<std::string> w = warnings_of(*gb);
    bool normal = false, depth = false;
    for (const std::string& ch : c.lossy) (ch.find("Normal") != std::string::npos ? normal : depth) = true;
    ASSERT_EQ(w.size(), size_t(normal) + size_t(depth)) << what << ": " << (w.empty() ? "" : w[0]);
    for (const std::string& line : w) {
      EXPECT_TRUE(contains(line, f + ": ")) << line;
      EXPECT_TRUE(contains(line, "lossy " + upper(c.compression))) << line;
      const bool about_normal = contains(line, ": normal (");
      EXPECT_TRUE(about_normal || contains(line, ": depth (")) << line;
      for (const std::string& ch : c.lossy) {
        if ((ch.find("Normal") != std::string::npos) == about_normal) {
          EXPECT_TRUE(contains(line, ch)) << line;
        }
      }
    }
  }
}

TEST(ExrLossy, ColourIsNotWarnedAbout) {
  ScratchDir dir;
  const std::string f = dir.file("beauty.exr");
  TestPart p;
  p.width = p.height = 32;
  p.compression = "dwaa";  // R, G, B lossy: a beauty is what DWA is for, and no line comes from it
  ASSERT_EQ(write_exr(f, {p}), "");
  inkwell::gbuffer::ReadParams rp;
  rp.semantics = {"color"};
  auto gb = inkwell::gbuffer::read_gbuffer(f, rp);
  ASSERT_TRUE(gb.ok()) << gb.status().message();
  EXPECT_TRUE(warnings_of(*gb).empty());
}

TEST(ExrLossy, OnlyDecodedPlanesAreWarnedAbout) {
  ScratchDir dir;
  const std::string f = dir.file("dwaa.exr");
  ASSERT_EQ(write_exr(f, {blender_part("dwaa", OIIO::TypeDesc::FLOAT)}), "");
  inkwell::gbuffer::ReadParams rp;
  rp.semantics = {"depth"};  // the lossy Normal.Y is not read
  auto gb = inkwell::gbuffer::read_gbuffer(f, rp);
  ASSERT_TRUE(gb.ok()) << gb.status().message();
  EXPECT_TRUE(warnings_of(*gb).empty());
}

}  // namespace
