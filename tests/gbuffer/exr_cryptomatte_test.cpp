// Cryptomatte through read_gbuffer: a file whose only ids are Cryptomatte reads them as labels,
// only when an id plane is asked for, from the header's manifest or a sidecar, and says so.
#include <inkwell/gbuffer/exr_io.h>

#include "exr_fixture.h"

#include <inkwell/test/text.h>

namespace {

using inkwell::gbuffer::GBuffer;
using inkwell::gbuffer::ReadParams;
using inkwell::test::contains;
using inkwell::test::ScratchDir;
using inkwell::test::TestPart;
using inkwell::test::warnings_of;
using inkwell::test::write_exr;

// Hashes within half range (1.2345 and 3.1416), so that the half file keeps them apart.
constexpr std::uint32_t kBall = 0x3f9e0419, kBox = 0x40490fdb;

float id(std::uint32_t bits) { return inkwell::gbuffer::cryptomatte_id_float(bits); }

// 4x3, Blender's names: columns 0-1 the ball, column 2 mixed (ranks out of order: the box covers
// more), column 3 background.
TestPart planes() {
  TestPart p;
  p.channels = {"ViewLayer.Depth.Z", "ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"};
  p.value = [](int c, int x, int) { return c == 0 ? (x == 3 ? 1e10f : 5.0f) : c == 3 ? 1.0f : 0.0f; };
  return p;
}
TestPart crypto(OIIO::TypeDesc type, const std::string& manifest_attr, const std::string& manifest) {
  TestPart p;
  p.name = "crypto";
  p.type = type;
  p.channels = {"ViewLayer.CryptoObject00.r", "ViewLayer.CryptoObject00.g", "ViewLayer.CryptoObject00.b",
                "ViewLayer.CryptoObject00.a"};
  p.value = [](int c, int x, int) {
    const float px[4][4] = {{id(kBall), 1, 0, 0}, {id(kBall), 1, 0, 0}, {id(kBall), 0.4f, id(kBox), 0.6f}, {0, 0, 0, 0}};
    return px[x][c];
  };
  p.attributes = {{"cryptomatte/542cafa/name", "ViewLayer.CryptoObject"},
                  {"cryptomatte/542cafa/hash", "MurmurHash3_32"},
                  {"cryptomatte/542cafa/conversion", "uint32_to_float32"},
                  {"cryptomatte/542cafa/" + manifest_attr, manifest}};
  return p;
}
const std::string kManifest = R"({"box":"40490fdb","ball":"3f9e0419"})";

GBuffer read(const std::string& f, ReadParams rp) {
  auto gb = inkwell::gbuffer::read_gbuffer(f, rp);
  EXPECT_TRUE(gb.ok()) << gb.status().message();
  return gb.ok() ? *gb : GBuffer{};
}

std::string notes_of(const GBuffer& gb) {
  std::string all;
  for (const std::string& n : gb.notes) all += n + "\n";
  return all;
}

TEST(ExrCryptomatte, OnlyCryptomatteIdsAreReadAsLabelsWhenAsked) {
  ScratchDir dir;
  const std::string f = dir.file("crypto.exr");
  TestPart p = planes(), c = crypto(OIIO::TypeDesc::FLOAT, "manifest", kManifest);
  p.channels.insert(p.channels.end(), c.channels.begin(), c.channels.end());
  p.attributes = c.attributes;
  auto planes_value = planes().value, crypto_value = c.value;
  p.value = [=](int ch, int x, int y) { return ch < 4 ? planes_value(ch, x, y) : crypto_value(ch - 4, x, y); };
  ASSERT_EQ(write_exr(f, {p}), "");

  ReadParams rp;
  rp.semantics = {"normal", "depth"};
  EXPECT_FALSE(read(f, rp).has("object_id"));  // not asked: not read
  rp.optional_semantics = {"object_id"};
  const GBuffer gb = read(f, rp);
  ASSERT_TRUE(gb.has("object_id"));
  for (int y = 0; y < 3; ++y) {
    // ball 1, box 2 (name order), the mixed pixel takes the box (0.6 over 0.4), background 0.
    const float want[4] = {1, 1, 2, 0};
    for (int x = 0; x < 4; ++x) EXPECT_EQ(gb.planes.at("object_id").at(x, y), want[x]) << x << "," << y;
  }
  const std::string notes = notes_of(gb);
  EXPECT_TRUE(contains(notes, "object_id <- ViewLayer.CryptoObject00.r ... ViewLayer.CryptoObject00.a (2 id/coverage "
                              "pairs): Cryptomatte ViewLayer.CryptoObject"))
      << notes;
  EXPECT_TRUE(contains(notes, "1 ball, 2 box; names from the header's manifest")) << notes;
  EXPECT_TRUE(warnings_of(gb).empty()) << warnings_of(gb)[0];
}

TEST(ExrCryptomatte, HalfIdsInAnotherPartWithASidecarManifest) {
  ScratchDir dir;
  dir.write("shot.manifest.json", kManifest);
  const std::string f = dir.file("crypto.exr");
  ASSERT_EQ(write_exr(f, {planes(), crypto(OIIO::TypeDesc::HALF, "manif_file", "shot.manifest.json")}), "");
  ReadParams rp;
  rp.semantics = {"normal", "depth", "object_id"};
  const GBuffer gb = read(f, rp);
  ASSERT_TRUE(gb.has("object_id"));
  // Half ids are not the manifest's hashes: labels by hash, still one per object, and said.
  const auto& ids = gb.planes.at("object_id");
  EXPECT_GT(ids.at(0, 0), 0.0f);
  EXPECT_EQ(ids.at(0, 0), ids.at(1, 0));
  EXPECT_NE(ids.at(2, 0), ids.at(0, 0));
  EXPECT_EQ(ids.at(3, 0), 0.0f);
  const auto w = warnings_of(gb);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(contains(w[0], "ViewLayer.CryptoObject00.r is half")) << w[0];
  EXPECT_TRUE(contains(notes_of(gb), "names from " + dir.file("shot.manifest.json"))) << notes_of(gb);
}

}  // namespace
