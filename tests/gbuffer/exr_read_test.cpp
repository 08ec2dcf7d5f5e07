// read_gbuffer / probe_exr / decode_all on synthetic EXRs written by the test.
// Expected values come from the same value() function that wrote the file.
#include <inkwell/gbuffer/exr_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "exr_fixture.h"

using namespace inkwell;
using namespace inkwell::gbuffer;
using inkwell::test::ScratchDir;
using inkwell::test::TestPart;
using inkwell::test::write_exr;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

GBuffer read_ok(const std::string& path, const ReadParams& p = {}) {
  Expected<GBuffer> gb = read_gbuffer(path, p);
  EXPECT_TRUE(gb.ok()) << gb.status().message();
  return gb.ok() ? std::move(*gb) : GBuffer{};
}

bool has_note(const GBuffer& gb, const std::string& text) {
  for (const std::string& n : gb.notes) {
    if (n.find(text) != std::string::npos) return true;
  }
  return false;
}

// Depth 1 + x + y, normal (0,0,1), color from the default value function.
TestPart geometry_part(int w, int h) {
  TestPart p;
  p.width = w;
  p.height = h;
  p.channels = {"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "Z"};
  p.value = [](int c, int x, int y) -> float {
    if (c == 3) return 1.0f;
    if (c == 4 || c == 5) return 0.0f;
    if (c == 6) return 1.0f;
    if (c == 7) return 1.0f + x + y;
    return static_cast<float>(c + 10 * x + 100 * y);
  };
  return p;
}

}  // namespace

TEST(ExrRead, SinglePartGenericPreset) {
  ScratchDir dir;
  const std::string f = dir.file("g.exr");
  ASSERT_EQ(write_exr(f, {geometry_part(5, 4)}), "");
  GBuffer gb = read_ok(f);
  EXPECT_EQ(gb.width, 5);
  EXPECT_EQ(gb.height, 4);
  ASSERT_TRUE(gb.has(kColor) && gb.has(kNormal) && gb.has(kDepth));
  EXPECT_TRUE(has_note(gb, "passes: normal <- N.X, N.Y, N.Z: arnold's N (also redshift's, karma's, nuke's, generic's)"));
  EXPECT_TRUE(has_note(gb, "depth (Z): planar camera depth assumed"));
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 5; ++x) {
      EXPECT_EQ(gb.planes[kDepth].at(x, y), 1.0f + x + y);
      EXPECT_EQ(gb.planes[kColor].at(x, y, 1), 1.0f + 10 * x + 100 * y);
      EXPECT_EQ(gb.planes[kNormal].at(x, y, 2), 1.0f);
      EXPECT_EQ(gb.valid.at(x, y), 1);
    }
  }
}

TEST(ExrRead, OnlyRequestedSemanticsAreDecoded) {
  ScratchDir dir;
  const std::string f = dir.file("g.exr");
  ASSERT_EQ(write_exr(f, {geometry_part(3, 3)}), "");
  ReadParams p;
  p.semantics = {kDepth};
  GBuffer gb = read_ok(f, p);
  EXPECT_EQ(gb.planes.size(), 1u);
  EXPECT_TRUE(gb.has(kDepth));
}

TEST(ExrRead, MultipartDepthInItsOwnPartWithSmallerDataWindow) {
  ScratchDir dir;
  const std::string f = dir.file("mp.exr");
  TestPart rgba;
  rgba.name = "rgba";
  rgba.width = 8;
  rgba.height = 6;
  TestPart depth;
  depth.name = "depth";
  depth.channels = {"Z"};
  depth.x = 2;
  depth.y = 1;
  depth.width = 3;
  depth.height = 2;
  depth.full_width = 8;
  depth.full_height = 6;
  depth.value = [](int, int x, int y) { return 0.5f + x + 10 * y; };
  ASSERT_EQ(write_exr(f, {rgba, depth}), "");
  GBuffer gb = read_ok(f);
  ASSERT_TRUE(gb.has(kDepth));
  ASSERT_TRUE(gb.has(kColor));
  EXPECT_EQ(gb.width, 8);
  int valid = 0;
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool inside = x >= 2 && x < 5 && y >= 1 && y < 3;
      EXPECT_EQ(gb.planes[kDepth].at(x, y), inside ? 0.5f + x + 10 * y : 0.0f) << x << "," << y;
      EXPECT_EQ(gb.valid.at(x, y), inside ? 1 : 0) << x << "," << y;
      valid += gb.valid.at(x, y);
    }
  }
  EXPECT_EQ(valid, 6);
  EXPECT_TRUE(has_note(gb, "42 display pixels outside the data window"));
}

TEST(ExrRead, TiledHalfChannels) {
  ScratchDir dir;
  const std::string f = dir.file("tiled.exr");
  TestPart p;
  p.width = 37;  // partial edge tiles in both directions
  p.height = 21;
  p.tile = 16;
  p.type = OIIO::TypeDesc::HALF;
  p.channels = {"Z"};
  p.value = [](int, int x, int y) { return 0.25f * (x + 37 * y); };  // multiples of 1/4 below 256: exact in half
  ASSERT_EQ(write_exr(f, {p}), "");
  Expected<ExrInfo> info = probe_exr(f);
  ASSERT_TRUE(info.ok()) << info.status().message();
  EXPECT_TRUE(info->tiled);
  EXPECT_EQ(info->channels.at(0).type, "half");
  GBuffer gb = read_ok(f);
  for (int y = 0; y < 21; ++y) {
    for (int x = 0; x < 37; ++x) ASSERT_EQ(gb.planes[kDepth].at(x, y), 0.25f * (x + 37 * y));
  }
  Expected<std::uint64_t> n = decode_all(f);  // tiled path of decode_all
  ASSERT_TRUE(n.ok()) << n.status().message();
  EXPECT_EQ(*n, 37u * 21);
}

TEST(ExrRead, UintIdsKeepTheirIntegerValues) {
  ScratchDir dir;
  const std::string f = dir.file("ids.exr");
  TestPart z;
  z.name = "z";
  z.channels = {"Z"};
  TestPart id;
  id.name = "id";
  id.channels = {"ID"};
  id.type = OIIO::TypeDesc::UINT;
  id.value = [](int, int x, int y) { return static_cast<float>(70000 + x + 4 * y); };
  ASSERT_EQ(write_exr(f, {z, id}), "");
  Expected<ExrInfo> info = probe_exr(f);
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->parts, 2);
  EXPECT_EQ(info->channels.at(1).type, "uint");
  GBuffer gb = read_ok(f);
  ASSERT_TRUE(gb.has(kObjectId));
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(gb.planes[kObjectId].at(x, y), 70000.0f + x + 4 * y);
  }
}

TEST(ExrRead, DataWindowOffsetInsideDisplay) {
  ScratchDir dir;
  const std::string f = dir.file("off.exr");
  TestPart p = geometry_part(4, 3);
  p.x = 3;
  p.y = 2;
  p.full_width = 10;
  p.full_height = 8;
  ASSERT_EQ(write_exr(f, {p}), "");
  GBuffer gb = read_ok(f);
  EXPECT_EQ(gb.width, 10);
  EXPECT_EQ(gb.height, 8);
  EXPECT_EQ(gb.planes[kDepth].at(3, 2), 1.0f + 3 + 2);
  EXPECT_EQ(gb.planes[kDepth].at(6, 4), 1.0f + 6 + 4);
  EXPECT_EQ(gb.planes[kDepth].at(2, 2), 0.0f);
  EXPECT_EQ(gb.valid.at(2, 2), 0);
  EXPECT_EQ(gb.valid.at(3, 2), 1);
  EXPECT_EQ(gb.planes[kColor].at(0, 0, 3), 0.0f);
}

TEST(ExrRead, NegativeDisplayOriginAndDataPartlyOutside) {
  ScratchDir dir;
  const std::string f = dir.file("neg.exr");
  TestPart p = geometry_part(6, 4);
  p.x = -7;  // display spans x -5..-1 and y -3..0; the data covers x -7..-2, y -3..0
  p.y = -3;
  p.full_x = -5;
  p.full_y = -3;
  p.full_width = 5;
  p.full_height = 4;
  // Depth 20 + x + y: positive at these negative coordinates (depth at or below 0 is background).
  const auto value = p.value;
  p.value = [value](int c, int x, int y) { return c == 7 ? 20.0f + x + y : value(c, x, y); };
  ASSERT_EQ(write_exr(f, {p}), "");
  GBuffer gb = read_ok(f);
  ASSERT_EQ(gb.width, 5);
  ASSERT_EQ(gb.height, 4);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 5; ++col) {
      const int x = col - 5, y = row - 3;  // absolute coordinates
      const bool inside = x <= -2;
      EXPECT_EQ(gb.planes[kDepth].at(col, row), inside ? 20.0f + x + y : 0.0f) << col << "," << row;
      EXPECT_EQ(gb.valid.at(col, row), inside ? 1 : 0);
    }
  }
}

TEST(ExrRead, DataWindowFullyOutsideDisplayIsAllBackground) {
  ScratchDir dir;
  const std::string f = dir.file("out.exr");
  TestPart p = geometry_part(4, 3);
  p.x = 20;
  p.full_width = 6;
  p.full_height = 5;
  ASSERT_EQ(write_exr(f, {p}), "");
  GBuffer gb = read_ok(f);
  EXPECT_EQ(gb.width, 6);
  for (size_t i = 0; i < gb.valid.data.size(); ++i) {
    EXPECT_EQ(gb.valid.data[i], 0);
    EXPECT_EQ(gb.planes[kDepth].data[i], 0.0f);
  }
}

TEST(ExrRead, NanInfCountedReplacedAndBackground) {
  ScratchDir dir;
  const std::string f = dir.file("nan.exr");
  TestPart p = geometry_part(4, 3);
  p.value = [](int c, int x, int y) -> float {
    const int i = x + 4 * y;
    if (c == 7) {
      if (i < 3) return kNaN;
      if (i < 5) return i == 3 ? kInf : -kInf;
      if (i == 5) return 1e10f;
      return 2.0f;
    }
    if (c == 4 && i >= 10) return kNaN;  // two normals with a NaN component
    if (c == 6) return 1.0f;
    return 0.5f;
  };
  ASSERT_EQ(write_exr(f, {p}), "");
  GBuffer gb = read_ok(f);
  EXPECT_TRUE(has_note(gb, "depth: 3 NaN, 2 Inf replaced by 0")) << ::testing::PrintToString(gb.notes);
  EXPECT_TRUE(has_note(gb, "normal: 2 NaN, 0 Inf replaced by 0"));
  for (const auto& [name, plane] : gb.planes) {
    for (float v : plane.data) ASSERT_TRUE(std::isfinite(v)) << name;
  }
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(gb.valid.data[i], i < 6 ? 0 : 1) << i;
  }
  EXPECT_EQ(gb.planes[kDepth].data[5], 1e10f);  // finite background value left as written
  EXPECT_EQ(gb.planes[kNormal].at(2, 2, 2), 0.0f);  // the whole vector is zeroed
}

TEST(ExrRead, OneByNAndNByOne) {
  ScratchDir dir;
  for (auto [w, h] : {std::pair{1, 9}, std::pair{9, 1}}) {
    const std::string f = dir.file("strip" + std::to_string(w) + ".exr");
    ASSERT_EQ(write_exr(f, {geometry_part(w, h)}), "");
    GBuffer gb = read_ok(f);
    EXPECT_EQ(gb.width, w);
    EXPECT_EQ(gb.height, h);
    EXPECT_EQ(gb.planes[kDepth].data.back(), 1.0f + (w - 1) + (h - 1));
  }
}

TEST(ExrRead, RgbWithoutAlphaGetsAlphaOne) {
  ScratchDir dir;
  const std::string f = dir.file("rgb.exr");
  TestPart p;
  p.channels = {"R", "G", "B"};
  ASSERT_EQ(write_exr(f, {p}), "");
  GBuffer gb = read_ok(f);
  ASSERT_TRUE(gb.has(kColor));
  EXPECT_EQ(gb.planes[kColor].at(2, 1, 3), 1.0f);
  EXPECT_EQ(gb.planes[kColor].at(2, 1, 2), 2.0f + 20 + 100);
  EXPECT_TRUE(has_note(gb, "alpha = 1"));
  EXPECT_EQ(gb.valid.at(0, 0), 1);
}

TEST(ExrRead, ValidityFromNormalLengthWithoutDepth) {
  ScratchDir dir;
  const std::string f = dir.file("n.exr");
  TestPart p;
  p.channels = {"N.X", "N.Y", "N.Z"};
  p.value = [](int c, int x, int) { return (c == 2 && x >= 2) ? 1.0f : 0.0f; };
  ASSERT_EQ(write_exr(f, {p}), "");
  GBuffer gb = read_ok(f);
  EXPECT_EQ(gb.valid.at(1, 0), 0);
  EXPECT_EQ(gb.valid.at(2, 0), 1);
}

TEST(ExrRead, OverrideAndOtherChannel) {
  ScratchDir dir;
  const std::string f = dir.file("o.exr");
  TestPart p;
  p.channels = {"dist", "mask", "Layer.N.R", "Layer.N.G", "Layer.N.B"};
  p.value = [](int c, int x, int y) { return c == 0 ? 3.0f + x : c == 1 ? 0.5f * y : (c == 4 ? 1.0f : 0.0f); };
  ASSERT_EQ(write_exr(f, {p}), "");
  ReadParams rp;
  rp.overrides = {{"depth", "dist"}, {"normal", "Layer.N"}};
  rp.semantics = {kDepth, kNormal, "other:mask"};
  GBuffer gb = read_ok(f, rp);
  EXPECT_EQ(gb.planes[kDepth].at(2, 0), 5.0f);
  EXPECT_EQ(gb.planes[kNormal].at(0, 0, 2), 1.0f);
  EXPECT_EQ(gb.planes["other:mask"].at(0, 2), 1.0f);
}

TEST(ExrRead, DecodeAllCountsEveryValueOfEveryPart) {
  ScratchDir dir;
  const std::string f = dir.file("mp.exr");
  TestPart a;
  a.name = "a";
  a.width = 5;
  a.height = 7;  // 4 channels
  TestPart b;
  b.name = "b";
  b.channels = {"Z"};
  b.width = 3;
  b.height = 2;
  b.full_width = 5;  // OpenEXR wants one display window for all parts
  b.full_height = 7;
  ASSERT_EQ(write_exr(f, {a, b}), "");
  Expected<std::uint64_t> n = decode_all(f);
  ASSERT_TRUE(n.ok()) << n.status().message();
  EXPECT_EQ(*n, 5u * 7 * 4 + 3 * 2);
}

TEST(ExrReadError, MissingFileAndDirectoryAreDistinct) {
  ScratchDir dir;
  const std::string missing = dir.file("nope.exr");
  Expected<GBuffer> a = read_gbuffer(missing);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().message(), missing + ": no such file");
  EXPECT_EQ(a.status().kind(), ErrorKind::Input);
  Expected<GBuffer> b = read_gbuffer(dir.path().string());
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().message(), dir.path().string() + ": is a directory, not an EXR file");
  EXPECT_FALSE(probe_exr(missing).ok());
  EXPECT_FALSE(decode_all(missing).ok());
}

TEST(ExrReadError, TextFileIsNotAnExr) {
  ScratchDir dir;
  const std::string f = dir.file("notes.exr");
  { std::ofstream(f) << "hello, not an image\n"; }
  Expected<GBuffer> gb = read_gbuffer(f);
  ASSERT_FALSE(gb.ok());
  EXPECT_EQ(gb.status().message(), f + ": not an OpenEXR file");
  Expected<ExrInfo> info = probe_exr(f);
  ASSERT_FALSE(info.ok());
  EXPECT_EQ(info.status().message(), f + ": not an OpenEXR file");
}

TEST(ExrReadError, PngIsRejected) {
  ScratchDir dir;
  const std::string f = dir.file("img.png");
  auto out = OIIO::ImageOutput::create(f);
  OIIO::ImageSpec spec(2, 2, 3, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out->open(f, spec));
  std::vector<unsigned char> px(12, 7);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
  out->close();
  Expected<GBuffer> gb = read_gbuffer(f);
  ASSERT_FALSE(gb.ok());
  EXPECT_EQ(gb.status().message(), f + ": not an OpenEXR file");
}

TEST(ExrReadError, TruncatedFileFailsWithFileName) {
  ScratchDir dir;
  const std::string f = dir.file("trunc.exr");
  TestPart p = geometry_part(64, 64);
  p.value = [](int c, int x, int y) { return std::sin(0.1f * x * (c + 1)) + std::cos(0.37f * y); };  // incompressible-ish
  ASSERT_EQ(write_exr(f, {p}), "");
  const auto size = std::filesystem::file_size(f);
  std::filesystem::resize_file(f, size * 2 / 3);
  Expected<GBuffer> gb = read_gbuffer(f);
  ASSERT_FALSE(gb.ok());
  EXPECT_EQ(gb.status().message().rfind(f + ": ", 0), 0u) << gb.status().message();
  EXPECT_EQ(gb.status().message().find('\n'), std::string::npos);
  Expected<std::uint64_t> n = decode_all(f);
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.status().message().find("read failed"), std::string::npos) << n.status().message();
}

// exr_header_scan.cpp: attribute sizes no file can hold are refused before OpenEXR parses
// the header (OpenEXR allocates what a size declares). The file is a valid EXR from
// write_exr with one attribute's int32 size patched in place; the attribute is named.
namespace {
std::string with_attribute_size(const std::string& path, const std::string& name_and_type, std::int32_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = name_and_type;  // "name\0type\0"
  const size_t at = bytes.find(key);
  if (at == std::string::npos) return "";
  const auto u = static_cast<std::uint32_t>(size);
  for (int i = 0; i < 4; ++i) bytes[at + key.size() + i] = static_cast<char>((u >> (8 * i)) & 0xff);
  const std::string out = path + ".patched.exr";
  std::ofstream(out, std::ios::binary) << bytes;
  return out;
}
}  // namespace

TEST(ExrReadError, HeaderAttributeSizesThatNoFileCanHoldAreRefused) {
  ScratchDir dir;
  const std::string f = dir.file("ok.exr");
  ASSERT_EQ(write_exr(f, {geometry_part(8, 6)}), "");
  ASSERT_TRUE(read_gbuffer(f).ok());  // unpatched, the walk lets it through
  struct Case {
    std::string attribute;  // name\0type\0 as in the file
    std::int32_t size;
    std::string expected;   // the message after "path: "
  };
  const std::vector<Case> cases = {
      {std::string("dataWindow\0box2i\0", 17), 284,
       "damaged header: attribute \"dataWindow\" (box2i) declares 284 bytes; a box2i is 16"},
      {std::string("channels\0chlist\0", 16), 0x7fffffff,
       "damaged header: attribute \"channels\" (chlist) declares 2147483647 bytes, only "},
      {std::string("lineOrder\0lineOrder\0", 20), -5,
       "damaged header: attribute \"lineOrder\" (lineOrder) declares a negative size -5"},
  };
  for (const Case& c : cases) {
    const std::string bad = with_attribute_size(f, c.attribute, c.size);
    ASSERT_FALSE(bad.empty()) << "write_exr's file has no attribute " << c.attribute.c_str();
    for (const Status& st : {read_gbuffer(bad).status(), probe_exr(bad).status(), decode_all(bad).status()}) {
      ASSERT_FALSE(st.ok()) << c.attribute.c_str();
      EXPECT_EQ(st.message().rfind(bad + ": " + c.expected, 0), 0u) << st.message();
    }
  }
}

TEST(ExrReadError, AbsurdDimensionsHitThePixelLimitBeforeAllocating) {
  ScratchDir dir;
  const std::string f = dir.file("big.exr");
  TestPart p = geometry_part(40, 30);
  ASSERT_EQ(write_exr(f, {p}), "");
  ReadParams rp;
  rp.limits.max_pixels = 1000;
  Expected<GBuffer> gb = read_gbuffer(f, rp);
  ASSERT_FALSE(gb.ok());
  EXPECT_EQ(gb.status().message(),
            f + ": declared size 40x30 exceeds the pixel limit 1000 (ReadLimits.max_pixels)");
  EXPECT_FALSE(probe_exr(f, rp.limits).ok());
  EXPECT_FALSE(decode_all(f, rp.limits).ok());
}

TEST(ExrReadError, ByteLimit) {
  ScratchDir dir;
  const std::string f = dir.file("b.exr");
  ASSERT_EQ(write_exr(f, {geometry_part(40, 30)}), "");
  ReadParams rp;
  rp.limits.max_bytes = 4096;
  Expected<GBuffer> gb = read_gbuffer(f, rp);
  ASSERT_FALSE(gb.ok());
  EXPECT_NE(gb.status().message().find("ReadLimits.max_bytes"), std::string::npos) << gb.status().message();
  EXPECT_EQ(gb.status().message().rfind(f, 0), 0u);
}

TEST(ExrReadError, PartsWithDifferentDisplayWindowsAreNamed) {
  ScratchDir dir;
  const std::string f = dir.file("dw.exr");
  TestPart rgba;
  rgba.name = "beauty";
  rgba.width = 8;
  rgba.height = 6;
  TestPart z;
  z.name = "zdepth";
  z.channels = {"Z"};
  z.width = 4;
  z.height = 3;
  z.full_width = 8;
  z.full_height = 6;
  // OpenEXR refuses to write parts with different display windows, so write
  // equal ones and patch the second part's displayWindow max to (3, 2) in place.
  ASSERT_EQ(write_exr(f, {rgba, z}), "");
  ASSERT_TRUE(inkwell::test::patch_second_display_window(f, 3, 2));
  // OpenEXR 3.1 itself rejects such a file when opening it (display windows
  // are a shared multipart attribute); our own check is the backstop for
  // libraries that let it through. Either way: one line, file and part named.
  Expected<GBuffer> gb = read_gbuffer(f);
  ASSERT_FALSE(gb.ok());
  const std::string& m = gb.status().message();
  EXPECT_EQ(gb.status().kind(), ErrorKind::Input);
  EXPECT_EQ(m.rfind(f + ": ", 0), 0u) << m;
  EXPECT_NE(m.find("zdepth"), std::string::npos) << m;
  EXPECT_NE(m.find("displayWindow"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);
}

TEST(ExrReadError, MissingSemanticListsChannelsAndPresets) {
  ScratchDir dir;
  const std::string f = dir.file("shot.exr");
  TestPart p;
  p.channels = {"R", "G", "B", "A", "Z"};
  ASSERT_EQ(write_exr(f, {p}), "");
  ReadParams rp;
  rp.semantics = {kNormal};
  Expected<GBuffer> gb = read_gbuffer(f, rp);
  ASSERT_FALSE(gb.ok());
  // EXR stores channels sorted by name; OIIO lists R,G,B,A first, then the rest in file order.
  EXPECT_EQ(gb.status().message(),
            f + ": no normal pass (found: R,G,B,A,Z; tried presets blender, arnold, renderman, vray, redshift, karma, "
                "nuke, generic)");
}

TEST(ExrReadError, UnknownOverrideSemanticAndBadOverride) {
  ScratchDir dir;
  const std::string f = dir.file("o.exr");
  ASSERT_EQ(write_exr(f, {geometry_part(2, 2)}), "");
  ReadParams rp;
  rp.overrides = {{"nromal", "N"}};
  Expected<GBuffer> a = read_gbuffer(f, rp);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.status().kind(), ErrorKind::Usage);
  EXPECT_NE(a.status().message().find("\"nromal\""), std::string::npos);
  rp.overrides = {{"normal", "Nope"}};
  Expected<GBuffer> b = read_gbuffer(f, rp);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.status().message().rfind(f + ": channel override normal=Nope", 0), 0u) << b.status().message();
  ReadParams rs;
  rs.semantics = {"colour"};
  Expected<GBuffer> c = read_gbuffer(f, rs);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().kind(), ErrorKind::Usage);
}
