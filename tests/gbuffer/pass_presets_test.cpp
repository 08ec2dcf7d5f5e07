// Presets, auto-detection, overrides and the require_semantics message, on synthetic channel lists.
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/pass_presets.h>

#include <gtest/gtest.h>

using namespace inkwell;
using namespace inkwell::gbuffer;
using Names = std::vector<std::string>;

namespace {
PassMapping map_ok(const Names& channels, const std::string& preset = "",
                   const std::map<std::string, std::string>& overrides = {}) {
  Expected<PassMapping> m = map_passes(channels, preset, overrides);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? *m : PassMapping{};
}
const Names kBlender = {"ViewLayer.Combined.A", "ViewLayer.Combined.B", "ViewLayer.Combined.G",
                        "ViewLayer.Combined.R", "ViewLayer.Depth.Z",    "ViewLayer.IndexMA.X",
                        "ViewLayer.IndexOB.X",  "ViewLayer.Normal.X",   "ViewLayer.Normal.Y",
                        "ViewLayer.Normal.Z"};
}  // namespace

TEST(PassPresets, NamesInDetectionOrder) {
  EXPECT_EQ(preset_names(),
            (Names{"blender", "arnold", "renderman", "vray", "redshift", "karma", "nuke", "generic"}));
}

TEST(PassPresets, BlenderMapsEverySemantic) {
  PassMapping m = map_ok(kBlender);
  EXPECT_EQ(m.preset, "blender");
  EXPECT_EQ(m.channels[kColor], (Names{"ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B",
                                       "ViewLayer.Combined.A"}));
  EXPECT_EQ(m.channels[kNormal], (Names{"ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"}));
  EXPECT_EQ(m.channels[kDepth], (Names{"ViewLayer.Depth.Z"}));
  EXPECT_EQ(m.channels[kObjectId], (Names{"ViewLayer.IndexOB.X"}));
  EXPECT_EQ(m.channels[kMaterialId], (Names{"ViewLayer.IndexMA.X"}));
}

TEST(PassPresets, BlenderAcceptsAnyViewLayerName) {
  PassMapping m = map_ok({"My Layer.001.Normal.X", "My Layer.001.Normal.Y", "My Layer.001.Normal.Z",
                          "My Layer.001.Depth.Z"});
  EXPECT_EQ(m.preset, "blender");
  EXPECT_EQ(m.channels[kDepth], (Names{"My Layer.001.Depth.Z"}));
  EXPECT_EQ(m.channels[kNormal].front(), "My Layer.001.Normal.X");
}

TEST(PassPresets, BlenderPicksTheLayerWithMostPasses) {
  PassMapping m = map_ok({"A.Depth.Z", "B.Depth.Z", "B.Normal.X", "B.Normal.Y", "B.Normal.Z"});
  EXPECT_EQ(m.channels[kDepth], (Names{"B.Depth.Z"}));
  EXPECT_EQ(m.channels[kNormal].front(), "B.Normal.X");
}

TEST(PassPresets, ArnoldChannelsAndId) {
  PassMapping m = map_ok({"A", "B", "G", "ID", "N.B", "N.G", "N.R", "R", "Z"});
  EXPECT_EQ(m.preset, "arnold");
  EXPECT_EQ(m.channels[kNormal], (Names{"N.R", "N.G", "N.B"}));
  EXPECT_EQ(m.channels[kDepth], (Names{"Z"}));
  EXPECT_EQ(m.channels[kObjectId], (Names{"ID"}));
  EXPECT_EQ(m.channels[kColor], (Names{"R", "G", "B", "A"}));
}

TEST(PassPresets, NukeDepthAndRgba) {
  PassMapping m = map_ok({"depth.Z", "rgba.alpha", "rgba.blue", "rgba.green", "rgba.red"});
  EXPECT_EQ(m.preset, "nuke");
  EXPECT_EQ(m.channels[kDepth], (Names{"depth.Z"}));
  EXPECT_EQ(m.channels[kColor], (Names{"rgba.red", "rgba.green", "rgba.blue", "rgba.alpha"}));
}

TEST(PassPresets, SharedNamesAreSaidAndTheirSpaceIsNotGuessed) {
  PassMapping m = map_ok({"A", "B", "G", "N.X", "N.Y", "N.Z", "R", "Z"});
  EXPECT_EQ(m.preset, "arnold");  // the first preset that names all three
  EXPECT_EQ(m.channels[kNormal], (Names{"N.X", "N.Y", "N.Z"}));
  const PlaneMatch& n = m.matched[kNormal];
  EXPECT_EQ(n.preset, "arnold");
  EXPECT_EQ(n.shared_with, (Names{"redshift", "karma", "nuke", "generic"}));
  EXPECT_EQ(n.normal_space, "");  // Arnold and Redshift write world space, the others do not say
  EXPECT_EQ(m.matched[kDepth].depth, "");  // generic's Z says nothing: planar is assumed, and said
}

TEST(PassPresets, AutoDetectTieGoesToTheEarlierPreset) {
  // arnold and generic both find color + depth: arnold comes first.
  PassMapping m = map_ok({"A", "B", "G", "R", "Z"});
  EXPECT_EQ(m.preset, "arnold");
  EXPECT_EQ(m.tried, preset_names());
}

TEST(PassPresets, AutoDetectGeometryBeatsMoreColorOnly) {
  // nuke finds depth only (1 semantic); arnold/generic find color only. Geometry wins.
  PassMapping m = map_ok({"depth.Z", "R", "G", "B"});
  EXPECT_EQ(m.preset, "nuke");
  EXPECT_TRUE(m.channels.count(kDepth));
}

TEST(PassPresets, ColorWithoutAlphaListsThreeChannels) {
  PassMapping m = map_ok({"B", "G", "R"});
  EXPECT_EQ(m.channels[kColor], (Names{"R", "G", "B"}));
}

TEST(PassPresets, ExplicitPresetIgnoresOthers) {
  PassMapping m = map_ok({"A", "B", "G", "N.X", "N.Y", "N.Z", "R", "Z"}, "vray");
  EXPECT_EQ(m.preset, "vray");
  EXPECT_FALSE(m.channels.count(kNormal));  // V-Ray's normals are VRayNormals
  EXPECT_FALSE(m.channels.count(kDepth));
  EXPECT_EQ(m.tried, (Names{"vray"}));
}

TEST(PassPresetsError, UnknownPresetIsUsageError) {
  Expected<PassMapping> m = map_passes({"Z"}, "maya");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().kind(), ErrorKind::Usage);
  EXPECT_NE(m.status().message().find("\"maya\""), std::string::npos) << m.status().message();
}

TEST(PassOverrides, LayerExpandsToXyz) {
  PassMapping m = map_ok({"Layer.N.X", "Layer.N.Y", "Layer.N.Z", "N.X", "N.Y", "N.Z"}, "", {{"normal", "Layer.N"}});
  EXPECT_EQ(m.channels[kNormal], (Names{"Layer.N.X", "Layer.N.Y", "Layer.N.Z"}));
}

TEST(PassOverrides, LayerExpandsToRgb) {
  PassMapping m = map_ok({"Layer.N.B", "Layer.N.G", "Layer.N.R"}, "", {{"normal", "Layer.N"}});
  EXPECT_EQ(m.channels[kNormal], (Names{"Layer.N.R", "Layer.N.G", "Layer.N.B"}));
  EXPECT_EQ(m.preset, "override");
}

TEST(PassOverrides, ExplicitListAndSingleChannel) {
  PassMapping m = map_ok({"nx", "ny", "nz", "dist", "R", "G", "B", "A"}, "",
                         {{"normal", "nx,ny,nz"}, {"depth", "dist"}});
  EXPECT_EQ(m.channels[kNormal], (Names{"nx", "ny", "nz"}));
  EXPECT_EQ(m.channels[kDepth], (Names{"dist"}));
  EXPECT_EQ(m.channels[kColor], (Names{"R", "G", "B", "A"}));  // preset still fills the rest
}

TEST(PassOverrides, DepthLayerExpandsToZ) {
  PassMapping m = map_ok({"ViewLayer.Depth.Z", "Other.Depth.Z"}, "", {{"depth", "Other.Depth"}});
  EXPECT_EQ(m.channels[kDepth], (Names{"Other.Depth.Z"}));
}

TEST(PassOverridesError, MissingChannelNamesTheOverride) {
  Expected<PassMapping> m = map_passes({"N.X", "N.Y"}, "", {{"normal", "N"}});
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("normal=N"), std::string::npos) << m.status().message();
  EXPECT_NE(m.status().message().find("N.X/N.Y/N.Z"), std::string::npos) << m.status().message();
}

TEST(PassOverridesError, WrongCountInExplicitList) {
  Expected<PassMapping> m = map_passes({"a", "b"}, "", {{"normal", "a,b"}});
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find("takes 3 channels, got 2"), std::string::npos) << m.status().message();
}

TEST(PassOverridesError, UnknownSemanticIsUsageErrorNamingIt) {
  Expected<std::map<std::string, std::string>> o = parse_channel_overrides({"normal=N", "nromal=N"});
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.status().kind(), ErrorKind::Usage);
  EXPECT_NE(o.status().message().find("unknown semantic \"nromal\""), std::string::npos) << o.status().message();
  Expected<PassMapping> m = map_passes({"Z"}, "", {{"dpeth", "Z"}});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().kind(), ErrorKind::Usage);
  EXPECT_NE(m.status().message().find("\"dpeth\""), std::string::npos);
}

TEST(PassOverrides, ParseSplitsAtFirstEquals) {
  Expected<std::map<std::string, std::string>> o = parse_channel_overrides({"normal=nx,ny,nz", "other:mask=m"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->at("normal"), "nx,ny,nz");
  EXPECT_EQ(o->at("other:mask"), "m");
}

TEST(PassOverridesError, ParseRejectsMalformedAndDuplicates) {
  for (const std::string bad : {"normal", "=N", "normal="}) {
    Expected<std::map<std::string, std::string>> o = parse_channel_overrides({bad});
    ASSERT_FALSE(o.ok()) << bad;
    EXPECT_NE(o.status().message().find("\"" + bad + "\""), std::string::npos) << o.status().message();
  }
  Expected<std::map<std::string, std::string>> d = parse_channel_overrides({"depth=Z", "depth=W"});
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("given twice"), std::string::npos);
}

TEST(RequireSemanticsError, MessageNamesFileChannelsAndPresets) {
  const Names chans = {"R", "G", "B", "A", "Z"};
  PassMapping m = map_ok(chans);
  Status st = require_semantics("shot.exr", m, chans, {kDepth, kNormal});
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_EQ(st.message(),
            "shot.exr: no normal pass (found: R,G,B,A,Z; tried presets blender, arnold, renderman, vray, redshift, "
            "karma, nuke, generic)");
  EXPECT_TRUE(require_semantics("shot.exr", m, chans, {kDepth, kColor}).ok());
}

TEST(RequireSemanticsError, ForcedPresetIsNamedAlone) {
  const Names chans = {"Z"};
  PassMapping m = map_ok(chans, "nuke");
  Status st = require_semantics("a.exr", m, chans, {kDepth, kNormal});
  EXPECT_EQ(st.message(), "a.exr: no depth, normal passes (found: Z; tried preset nuke)");
}

// Each plane is matched on its own, across presets: the issue's file (generic normals beside
// Nuke's depth) reads both, and says where each came from.
TEST(PassPresetsPerPlane, MixedNamingReadsEveryPlane) {
  PassMapping m = map_ok({"N.X", "N.Y", "N.Z", "depth.Z", "rgba.red", "rgba.green", "rgba.blue", "rgba.alpha"});
  EXPECT_EQ(m.channels[kNormal], (Names{"N.X", "N.Y", "N.Z"}));
  EXPECT_EQ(m.channels[kDepth], (Names{"depth.Z"}));
  EXPECT_EQ(m.matched[kDepth].preset, "nuke");
  EXPECT_EQ(m.matched[kDepth].depth, "inverse");
  EXPECT_EQ(m.matched[kColor].preset, "nuke");
  EXPECT_EQ(m.preset, "nuke");  // explains all three planes
  const Names lines = describe_mapping(m);
  EXPECT_NE(std::find(lines.begin(), lines.end(), "depth <- depth.Z: nuke's depth; inverse depth"), lines.end())
      << ::testing::PrintToString(lines);
}

TEST(PassPresetsPerPlane, ArnoldMaterialIdAndRgbaProduct) {
  PassMapping m = map_ok({"RGBA.R", "RGBA.G", "RGBA.B", "RGBA.A", "N.R", "N.G", "N.B", "Z", "ID", "matID"});
  EXPECT_EQ(m.preset, "arnold");
  EXPECT_EQ(m.channels[kMaterialId], (Names{"matID"}));
  EXPECT_EQ(m.channels[kObjectId], (Names{"ID"}));
  EXPECT_EQ(m.channels[kColor], (Names{"RGBA.R", "RGBA.G", "RGBA.B", "RGBA.A"}));
}

TEST(PassPresetsPerPlane, ExplicitArnoldSaysWorldSpace) {
  PassMapping m = map_ok({"N.X", "N.Y", "N.Z", "Z"}, "arnold");
  EXPECT_EQ(m.matched[kNormal].normal_space, "world");
  EXPECT_EQ(m.matched[kDepth].depth, "planar");
}

TEST(PassPresetsPerPlane, VRayRenderElements) {
  PassMapping m = map_ok({"R", "G", "B", "A", "VRayNormals.R", "VRayNormals.G", "VRayNormals.B", "VRayZDepth.R",
                          "VRayZDepth.G", "VRayZDepth.B", "VRayRenderID", "VRayMtlID"});
  EXPECT_EQ(m.preset, "vray");
  EXPECT_EQ(m.channels[kNormal], (Names{"VRayNormals.R", "VRayNormals.G", "VRayNormals.B"}));
  EXPECT_EQ(m.channels[kDepth], (Names{"VRayZDepth.R"}));
  EXPECT_EQ(m.channels[kObjectId], (Names{"VRayRenderID"}));
  EXPECT_EQ(m.channels[kMaterialId], (Names{"VRayMtlID"}));
  EXPECT_EQ(m.matched[kNormal].normal_space, "view");
  EXPECT_EQ(m.matched[kDepth].depth, "normalized");
}

TEST(PassPresetsPerPlane, RenderManCameraSpace) {
  PassMapping m = map_ok({"Ci.r", "Ci.g", "Ci.b", "Nn.x", "Nn.y", "Nn.z", "z"});
  EXPECT_EQ(m.preset, "renderman");
  EXPECT_EQ(m.channels[kColor], (Names{"Ci.r", "Ci.g", "Ci.b"}));
  EXPECT_EQ(m.matched[kNormal].normal_space, "view_left_handed");
  EXPECT_EQ(m.channels[kDepth], (Names{"z"}));
}

TEST(PassPresetsPerPlane, RedshiftIdsAndKarmaDepth) {
  PassMapping r = map_ok({"R", "G", "B", "N.X", "N.Y", "N.Z", "Z", "ObjectID", "MaterialID"});
  EXPECT_EQ(r.preset, "redshift");  // the one preset that names all five
  EXPECT_EQ(r.channels[kObjectId], (Names{"ObjectID"}));
  PassMapping k = map_ok({"C.R", "C.G", "C.B", "C.A", "N.X", "N.Y", "N.Z", "Pz"});
  EXPECT_EQ(k.preset, "karma");
  EXPECT_EQ(k.channels[kDepth], (Names{"Pz"}));
  EXPECT_EQ(k.matched[kNormal].normal_space, "");
}

TEST(PassPresetsPerPlane, TwoNamesForOnePlaneAreAWarningNamingTheOther) {
  PassMapping m = map_ok({"R", "G", "B", "Z", "depth.Z"});
  EXPECT_EQ(m.channels[kDepth], (Names{"Z"}));
  ASSERT_EQ(m.matched[kDepth].others, (Names{"nuke: depth.Z"}));
  const Names w = mapping_warnings("shot.exr", m, {kDepth, kColor});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "warning: shot.exr: depth could be Z (arnold's Z) or nuke: depth.Z; read the first "
                  "(--ch depth=depth.Z reads the other)");
  EXPECT_TRUE(mapping_warnings("shot.exr", m, {kColor}).empty());  // only planes that are read
}

TEST(PassPresetsPerPlane, BlenderLayerBeatsBareNamesAndSaysSo) {
  Names chans = kBlender;
  chans.push_back("Z");
  PassMapping m = map_ok(chans);
  EXPECT_EQ(m.channels[kDepth], (Names{"ViewLayer.Depth.Z"}));
  EXPECT_EQ(m.matched[kDepth].others, (Names{"arnold: Z", "redshift: Z", "generic: Z"}));
}

TEST(RequireSemanticsError, ChosenLayerIsNamed) {
  const Names chans = {"A.Depth.Z", "B.Depth.Z", "B.Normal.X", "B.Normal.Y", "B.Normal.Z"};
  Expected<PassMapping> m = map_passes(chans, "", {}, "A");
  ASSERT_TRUE(m.ok()) << m.status().message();
  Status st = require_semantics("l.exr", *m, chans, {kNormal});
  EXPECT_NE(st.message().find("l.exr: no normal pass in layer A (found: "), std::string::npos) << st.message();
}
