// Cryptomatte without files: layer kinds, manifests, the id covering most of a pixel, labels, and
// which layer feeds object_id / material_id (cryptomatte.h).
#include <inkwell/gbuffer/cryptomatte.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/text.h>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace {

using namespace inkwell::gbuffer;
using inkwell::PlaneF;
using inkwell::test::contains;

float h(std::uint32_t bits) { return cryptomatte_id_float(bits); }

TEST(Cryptomatte, KindAndViewLayerComeFromTheName) {
  EXPECT_EQ(cryptomatte_kind("ViewLayer.CryptoObject"), "object");
  EXPECT_EQ(cryptomatte_kind("crypto_material"), "material");  // Arnold
  EXPECT_EQ(cryptomatte_kind("CryptoAsset"), "asset");
  EXPECT_EQ(cryptomatte_kind("Crypto.Matte"), "");
  EXPECT_EQ(cryptomatte_kind("uCryptoLights"), "");
  EXPECT_EQ(cryptomatte_view_layer("ViewLayer.CryptoObject"), "ViewLayer");
  EXPECT_EQ(cryptomatte_view_layer("crypto_object"), "");
}

TEST(Cryptomatte, ManifestKeepsTheFileOrderAndRefusesWhatIsNoHash) {
  auto m = parse_cryptomatte_manifest(R"({"zeta":"9b206cd8","alpha":"0f531ab9"})", "m");
  ASSERT_TRUE(m.ok()) << m.status().message();
  ASSERT_EQ(m->size(), 2u);
  EXPECT_EQ((*m)[0].first, "zeta");
  EXPECT_EQ((*m)[0].second, 0x9b206cd8u);
  EXPECT_EQ((*m)[1].second, 0x0f531ab9u);

  auto bad = parse_cryptomatte_manifest(R"({"a":"9b206cd","b":"0f531ab9"})", "cryptomatte/x/manifest");
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(contains(bad.status().message(), "cryptomatte/x/manifest: entry \"a\": expected 8 hex digits")) << bad.status().message();
  EXPECT_FALSE(parse_cryptomatte_manifest(R"(["a"])", "m").ok());
  EXPECT_FALSE(parse_cryptomatte_manifest(R"({"a":1})", "m").ok());
  auto twice = parse_cryptomatte_manifest(R"({"a":"00000001","a":"00000002"})", "m");
  ASSERT_FALSE(twice.ok());
  EXPECT_TRUE(contains(twice.status().message(), "\"a\"")) << twice.status().message();
}

// One pixel's ranks: (id, coverage) pairs.
PlaneF pixel(const std::vector<float>& pairs) {
  PlaneF p(1, 1, static_cast<int>(pairs.size()), 0.0f);
  p.data = pairs;
  return p;
}

TEST(Cryptomatte, TopIdIsTheMostCoverageSummedOverRanks) {
  const float a = h(0x9b206cd8), b = h(0x5d35b2f2), c = h(0x0f531ab9);
  // Sorted as the specification asks.
  EXPECT_EQ(cryptomatte_top_ids(pixel({a, 0.6f, b, 0.4f})).data[0], a);
  // Rank 1 covering more than rank 0 (Blender's material layer does this).
  EXPECT_EQ(cryptomatte_top_ids(pixel({a, 0.4375f, b, 0.5625f})).data[0], b);
  // An id listed twice is summed: a 0.3 + 0.3 beats b 0.4.
  EXPECT_EQ(cryptomatte_top_ids(pixel({a, 0.3f, b, 0.4f, a, 0.3f, 0.0f, 0.0f})).data[0], a);
  // "Nothing" (0) and a non-finite id never win; a tie goes to the lower rank.
  EXPECT_EQ(cryptomatte_top_ids(pixel({0.0f, 0.7f, c, 0.3f})).data[0], c);
  EXPECT_EQ(cryptomatte_top_ids(pixel({std::numeric_limits<float>::infinity(), 0.7f, c, 0.3f})).data[0], c);
  EXPECT_EQ(cryptomatte_top_ids(pixel({b, 0.5f, a, 0.5f})).data[0], b);
  // No coverage: nothing.
  EXPECT_EQ(cryptomatte_top_ids(pixel({a, 0.0f, 0.0f, 0.0f})).data[0], 0.0f);
}

TEST(Cryptomatte, LabelsFollowTheManifestNamesThenUnnamedHashes) {
  CryptomatteLayer l;
  l.name = "CryptoObject";
  l.manifest = {{"zeta", 0x9b206cd8}, {"alpha", 0x0f531ab9}, {"mid", 0x5d35b2f2}};
  l.manifest_source = "header";
  PlaneF ids(5, 1, 1, 0.0f);
  ids.data = {h(0x9b206cd8), 0.0f, h(0x5d35b2f2), h(0x42c9679f), h(0x12345678)};
  const std::vector<std::string> labels = cryptomatte_ids_to_labels(ids, l);
  // alpha 1, mid 2, zeta 3 (name order, present or not), then the two unnamed in hash order.
  EXPECT_EQ(ids.data, (std::vector<float>{3.0f, 0.0f, 2.0f, 5.0f, 4.0f}));
  ASSERT_EQ(labels.size(), 6u);
  EXPECT_EQ(labels[1], "alpha");
  EXPECT_EQ(labels[4], "hash 12345678");
  EXPECT_EQ(labels[5], "hash 42c9679f");
  const std::string said = describe_labels(l, labels, 2);
  EXPECT_TRUE(contains(said, "1 alpha, 2 mid, ... (3 more); names from the header's manifest")) << said;
}

std::map<std::string, std::string> floats(const std::vector<std::string>& names, const char* type = "float") {
  std::map<std::string, std::string> m;
  for (const std::string& n : names) m[n] = type;
  return m;
}

std::vector<std::string> set_of(const std::string& name, const char* spelling = "rgba") {
  std::vector<std::string> out;
  for (const char* nn : {"00", "01"}) {
    for (int i = 0; i < 4; ++i) out.push_back(name + nn + "." + spelling[i]);
  }
  return out;
}

TEST(Cryptomatte, LayersFromHeaderAttributesWithTheirChannelsAndProblems) {
  inkwell::test::ScratchDir dir;
  dir.write("side/objects.json", R"({"ball":"9b206cd8"})");
  std::map<std::string, std::string> attrs = {
      {"cryptomatte/aaaaaaa/name", "ViewLayer.CryptoObject"},
      {"cryptomatte/aaaaaaa/hash", "MurmurHash3_32"},
      {"cryptomatte/aaaaaaa/conversion", "uint32_to_float32"},
      {"cryptomatte/aaaaaaa/manif_file", "side/objects.json"},
      {"cryptomatte/bbbbbbb/name", "crypto_material"},
      {"cryptomatte/bbbbbbb/hash", "MurmurHash3_32"},
      {"cryptomatte/bbbbbbb/conversion", "uint32_to_float32"},
      {"cryptomatte/bbbbbbb/manifest", "{not json"},
      {"cryptomatte/ccccccc/name", "CryptoAsset"},  // no channels, no hash
      {"cryptomatte/ddddddd/hash", "MurmurHash3_32"},  // no name: not a layer
      {"other/attribute", "x"}};
  auto types = floats(set_of("ViewLayer.CryptoObject"));
  for (const auto& [n, t] : floats(set_of("crypto_material", "RGBA"), "half")) types[n] = t;
  const auto layers = find_cryptomattes(attrs, types, dir.file("shot.exr"));
  ASSERT_EQ(layers.size(), 3u);

  const CryptomatteLayer& obj = layers[0];
  EXPECT_EQ(obj.name, "ViewLayer.CryptoObject");
  EXPECT_EQ(obj.ranks(), 4);
  EXPECT_EQ(obj.channels.front(), "ViewLayer.CryptoObject00.r");
  EXPECT_EQ(obj.channels.back(), "ViewLayer.CryptoObject01.a");
  ASSERT_EQ(obj.manifest.size(), 1u);
  EXPECT_EQ(obj.manifest_source, dir.file("side/objects.json"));
  EXPECT_TRUE(obj.problems.empty()) << obj.problems[0];

  const CryptomatteLayer& mat = layers[1];
  EXPECT_EQ(mat.channels.front(), "crypto_material00.R");
  EXPECT_EQ(mat.id_type, "half");
  ASSERT_EQ(mat.problems.size(), 2u);
  EXPECT_TRUE(contains(mat.problems[0], "cryptomatte/bbbbbbb/manifest")) << mat.problems[0];
  EXPECT_TRUE(contains(mat.problems[1], "crypto_material00.R is half")) << mat.problems[1];

  const CryptomatteLayer& asset = layers[2];
  EXPECT_TRUE(asset.channels.empty());
  ASSERT_EQ(asset.problems.size(), 2u);
  EXPECT_TRUE(contains(asset.problems[0], "MurmurHash3_32")) << asset.problems[0];
  EXPECT_TRUE(contains(asset.problems[1], "no channels CryptoAsset00.r")) << asset.problems[1];

  // A sidecar that is not there: named, the layer still usable.
  attrs["cryptomatte/aaaaaaa/manif_file"] = "missing.json";
  const auto again = find_cryptomattes(attrs, types, dir.file("shot.exr"));
  ASSERT_FALSE(again[0].problems.empty());
  EXPECT_TRUE(contains(again[0].problems[0], "manif_file")) << again[0].problems[0];
  EXPECT_TRUE(contains(again[0].problems[0], "missing.json")) << again[0].problems[0];
  EXPECT_FALSE(again[0].channels.empty());
}

CryptomatteLayer layer(const std::string& name) {
  CryptomatteLayer l;
  l.name = name;
  l.channels = {name + "00.r", name + "00.g", name + "00.b", name + "00.a"};
  l.id_type = "float";
  return l;
}

TEST(Cryptomatte, IdsComeFromTheViewLayerReadOrTheOneTheUserNames) {
  const std::vector<CryptomatteLayer> layers = {layer("Background.CryptoObject"), layer("ViewLayer.CryptoObject"),
                                                layer("ViewLayer.CryptoAsset"), layer("ViewLayer.CryptoMaterial")};
  PassMapping m;
  m.layer = "ViewLayer";
  auto notes = map_cryptomattes(m, layers, {}, "f.exr", semantic_names());
  EXPECT_TRUE(notes.empty()) << notes[0];
  ASSERT_EQ(m.channels[kObjectId].size(), 4u);
  EXPECT_EQ(m.channels[kObjectId].front(), "ViewLayer.CryptoObject00.r");
  EXPECT_EQ(m.matched[kObjectId].preset, "cryptomatte");
  EXPECT_EQ(m.matched[kMaterialId].pass, "ViewLayer.CryptoMaterial");

  // Only the planes asked about.
  PassMapping only;
  only.layer = "ViewLayer";
  map_cryptomattes(only, layers, {}, "f.exr", {kMaterialId});
  EXPECT_FALSE(only.channels.count(kObjectId));

  // A view layer without a Cryptomatte takes none from another layer.
  PassMapping other;
  other.layer = "Shadows";
  map_cryptomattes(other, layers, {}, "f.exr", semantic_names());
  EXPECT_TRUE(other.channels.empty());

  // Names without a view layer: two object Cryptomattes are a guess, said.
  PassMapping none;
  notes = map_cryptomattes(none, layers, {}, "f.exr", semantic_names());
  EXPECT_EQ(none.matched[kObjectId].pass, "Background.CryptoObject");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(contains(notes[0], "warning: f.exr: object_id: several object Cryptomattes")) << notes[0];
  EXPECT_TRUE(contains(notes[0], "--ch object_id=ViewLayer.CryptoObject")) << notes[0];

  // A named id pass is kept, and the Cryptomatte beside it is mentioned.
  PassMapping named;
  named.layer = "ViewLayer";
  named.channels[kObjectId] = {"ViewLayer.IndexOB.X"};
  notes = map_cryptomattes(named, layers, {}, "f.exr", {kObjectId});
  EXPECT_EQ(named.channels[kObjectId], std::vector<std::string>{"ViewLayer.IndexOB.X"});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(contains(notes[0], "--ch object_id=ViewLayer.CryptoObject reads it")) << notes[0];

  // --ch object_id=CryptoAsset (no view layer) chooses the asset layer over IndexOB.
  std::map<std::string, std::string> overrides = {{kObjectId, "CryptoAsset"}, {kDepth, "Z"}};
  const auto chosen = take_cryptomatte_overrides(overrides, layers);
  EXPECT_EQ(overrides.size(), 1u);  // depth=Z stays for map_passes
  map_cryptomattes(named, layers, chosen, "f.exr", {kObjectId});
  EXPECT_EQ(named.matched[kObjectId].pass, "ViewLayer.CryptoAsset");
}

}  // namespace
