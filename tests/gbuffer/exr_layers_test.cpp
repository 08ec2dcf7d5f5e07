// Two view layers carrying the same planes: which one was read is said, never silent, and
// ReadParams::layer (--layer) reads the other; a --ch that mixes layers is said too; one layer,
// a chosen layer, or --ch choosing one layer for every plane, says nothing.
#include <inkwell/gbuffer/exr_io.h>

#include "exr_fixture.h"

#include <inkwell/test/text.h>

namespace {

using inkwell::gbuffer::GBuffer;
using inkwell::test::contains;
using inkwell::test::ScratchDir;
using inkwell::test::TestPart;
using inkwell::test::warnings_of;
using inkwell::test::write_exr;

// Blender's layout for each of `layers`, in that order; depth = 10 * (layer index + 1).
TestPart blender_layers(const std::vector<std::string>& layers) {
  TestPart p;
  p.name = "layers";
  p.channels.clear();
  for (const std::string& l : layers) {
    for (const char* c : {"Depth.Z", "Normal.X", "Normal.Y", "Normal.Z"}) p.channels.push_back(l + "." + c);
  }
  p.value = [](int c, int, int) { return c % 4 == 0 ? 10.0f * float(c / 4 + 1) : c % 4 == 3 ? 1.0f : 0.0f; };
  return p;
}

GBuffer read(const std::string& f, const std::map<std::string, std::string>& overrides = {},
             const std::string& layer = "") {
  inkwell::gbuffer::ReadParams rp;
  rp.semantics = {"normal", "depth"};
  rp.overrides = overrides;
  rp.layer = layer;
  auto gb = inkwell::gbuffer::read_gbuffer(f, rp);
  EXPECT_TRUE(gb.ok()) << gb.status().message();
  return gb.ok() ? *gb : GBuffer{};
}

TEST(ExrLayers, TwoCompleteLayersSayWhichWasReadAndHowToReadTheOther) {
  ScratchDir dir;
  const std::string f = dir.file("two.exr");
  ASSERT_EQ(write_exr(f, {blender_layers({"Background", "ViewLayer"})}), "");
  GBuffer gb = read(f);
  EXPECT_EQ(gb.planes["depth"].at(0, 0), 10.0f);  // Background: first in the file
  const auto w = warnings_of(gb);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(contains(w[0], f + ": layers Background, ViewLayer each carry normal, depth; read from Background")) << w[0];
  EXPECT_TRUE(contains(w[0], "--layer ViewLayer reads the other")) << w[0];

  // The --layer it suggests reads the other layer and says nothing more; so does the first,
  // chosen by name.
  gb = read(f, {}, "ViewLayer");
  EXPECT_EQ(gb.planes["depth"].at(0, 0), 20.0f);
  EXPECT_TRUE(warnings_of(gb).empty()) << warnings_of(gb)[0];
  gb = read(f, {}, "Background");
  EXPECT_EQ(gb.planes["depth"].at(0, 0), 10.0f);
  EXPECT_TRUE(warnings_of(gb).empty()) << warnings_of(gb)[0];
  inkwell::gbuffer::ReadParams rp;
  rp.layer = "Viewlayer";
  auto bad = inkwell::gbuffer::read_gbuffer(f, rp);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), f + ": no layer \"Viewlayer\" (layers: Background, ViewLayer)");

  // --ch choosing one layer for every plane says nothing either.
  gb = read(f, {{"normal", "ViewLayer.Normal"}, {"depth", "ViewLayer.Depth"}});
  EXPECT_EQ(gb.planes["depth"].at(0, 0), 20.0f);
  EXPECT_TRUE(warnings_of(gb).empty()) << warnings_of(gb)[0];

  // Half of it mixes the layers: said.
  gb = read(f, {{"normal", "ViewLayer.Normal"}});
  const auto mixed = warnings_of(gb);
  ASSERT_EQ(mixed.size(), 1u);
  EXPECT_TRUE(contains(mixed[0], "the planes read come from different layers (normal from ViewLayer, depth from "
                                 "Background): --ch asked for it"))
      << mixed[0];
}

TEST(ExrLayers, OneLayerOrAnIncompleteSecondSaysNothing) {
  ScratchDir dir;
  const std::string one = dir.file("one.exr");
  ASSERT_EQ(write_exr(one, {blender_layers({"ViewLayer"})}), "");
  EXPECT_TRUE(warnings_of(read(one)).empty());
  // A second layer without normals cannot be read for these planes: no guess was made.
  TestPart p = blender_layers({"ViewLayer"});
  p.channels.push_back("Shadow.Depth.Z");
  const std::string partial = dir.file("partial.exr");
  ASSERT_EQ(write_exr(partial, {p}), "");
  EXPECT_TRUE(warnings_of(read(partial)).empty());
}

}  // namespace
