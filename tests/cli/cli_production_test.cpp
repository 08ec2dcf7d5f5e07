// A Blender 3.4 production layout (tests/data/production, made by make_production.py there): two
// view layers, Cryptomatte object / material / asset passes beside IndexOB / IndexMA.
// - info lists both layers and the objects and materials by name;
// - the id lines from Cryptomatte alone match the lines from IndexOB / IndexMA of the same render;
// - the asset layer joins the parts of one asset;
// - the view layer read is the one with every plane, said, and --layer reads the other.
#include <inkwell/filters/line_score.h>
#include <inkwell/test/cli_run.h>
#include <inkwell/test/exr_test_read.h>
#include <inkwell/test/scratch_dir.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>


#include <algorithm>
#include <cstdio>

namespace fs = std::filesystem;
using inkwell::test::run_cli;

namespace {

// Channel `name` of an EXR as a 1-channel plane (empty if missing: the test then fails on it).
inkwell::PlaneF read_channel(const fs::path& path, const std::string& name) {
  std::string error;
  inkwell::PlaneF p = inkwell::test::read_exr_channels(path.string(), {name}, error);
  EXPECT_TRUE(error.empty()) << error;
  return p;
}

size_t ink_pixels(const inkwell::PlaneF& p) {
  size_t n = 0;
  for (float v : p.data) n += v > 0.5f;
  return n;
}

class CliProduction : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path data = fs::path(inkwell::test::source_dir()) / "tests/data/production";
    m_exr = data / "gbuffer.exr";
    m_camera = data / "camera.json";
    ASSERT_TRUE(fs::exists(m_exr)) << m_exr;
  }
  /// The render without IndexOB / IndexMA, every header attribute (the manifests) kept: what a
  /// delivery with Cryptomatte as its only ids looks like.
  fs::path cryptomatte_only() const {
    const fs::path out = m_dir / "crypto_only.exr";
    auto in = OIIO::ImageInput::open(m_exr.string());
    EXPECT_TRUE(in);
    const OIIO::ImageSpec& s = in->spec();
    std::vector<float> px(size_t(s.width) * s.height * s.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    std::vector<int> keep;
    for (int c = 0; c < s.nchannels; ++c)
      if (s.channel_name(c).find(".Index") == std::string::npos) keep.push_back(c);
    EXPECT_EQ(keep.size(), size_t(s.nchannels) - 2);
    OIIO::ImageSpec o(s.width, s.height, int(keep.size()), OIIO::TypeDesc::FLOAT);
    o.extra_attribs = s.extra_attribs;
    o.channelnames.clear();
    for (int c : keep) o.channelnames.push_back(s.channel_name(c));
    o.alpha_channel = -1;
    o.attribute("compression", "zip");
    std::vector<float> kept(size_t(s.width) * s.height * keep.size());
    for (size_t i = 0; i < size_t(s.width) * s.height; ++i)
      for (size_t k = 0; k < keep.size(); ++k) kept[i * keep.size() + k] = px[i * s.nchannels + keep[k]];
    auto w = OIIO::ImageOutput::create("openexr");
    EXPECT_TRUE(w && w->open(out.string(), o) && w->write_image(OIIO::TypeDesc::FLOAT, kept.data()) && w->close());
    return out;
  }

  /// Ink of `file` as EXR layers `outputs` into `out`; the CLI's stderr.
  std::string ink(const fs::path& file, const std::string& out, const std::string& outputs,
                  const std::string& args = "") const {
    auto r = run_cli("composite '" + file.string() + "' --camera '" + m_camera.string() + "' --output " + outputs +
                         " -o " + out + " " + args,
                     m_dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.err;
  }

  /// F1 (2 px) of channel `name` of ours against the same channel of ref, printed.
  double f1(const std::string& ours, const std::string& ref, const std::string& name) const {
    const inkwell::PlaneF a = read_channel(m_dir / ours, name), b = read_channel(m_dir / ref, name);
    inkwell::filters::LineScore s;
    const inkwell::Status st = inkwell::filters::score_lines(a, b, s);
    EXPECT_TRUE(st.ok()) << st.message();
    std::printf("%s of %s vs %s: F1 %.4f (precision %.4f, recall %.4f, %zu vs %zu skeleton px)\n", name.c_str(),
                ours.c_str(), ref.c_str(), s.f1, s.precision, s.recall, s.ours_px, s.ref_px);
    return s.f1;
  }

  inkwell::test::ScratchDir m_scratch;
  const fs::path m_dir = m_scratch.path();
  fs::path m_exr, m_camera;
};

const char* const kIdLinesOnly = "--set ink.silhouette=false --set ink.crease=false --set ink.border=false";

TEST_F(CliProduction, InfoListsTheLayersAndNamesTheObjectsAndMaterials) {
  auto r = run_cli("info '" + cryptomatte_only().string() + "'", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* want : {
           "  Background: color depth normal\n",
           "  ViewLayer: color depth material_id normal object_id  <- read\n",
           "object_id <- ViewLayer.CryptoObject00.r ... ViewLayer.CryptoObject02.a (6 id/coverage pairs): Cryptomatte "
           "ViewLayer.CryptoObject",
           "ViewLayer.CryptoObject (object; 6 ranks; read as object_id): 8 names from the header: ball_1, ball_2, "
           "ball_3, two_tone_box, lamp_base, lamp_shade, ring, ground\n",
           "ViewLayer.CryptoMaterial (material; 6 ranks; read as material_id): 10 names from the header: "
           "default_surface, default_volume, default_light, default_background, default_empty, shader, red_paint, "
           "blue_plastic, white_enamel, ground\n",
           "ViewLayer.CryptoAsset (asset; 6 ranks): 7 names from the header:",
           "ink (ink_lines) uses object_id: found"}) {
    EXPECT_NE(r.out.find(want), std::string::npos) << want << "\n---\n" << r.out;
  }
  // With IndexOB there, it is read, and the Cryptomatte beside it is named with its --ch.
  r = run_cli("info '" + m_exr.string() + "'", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("object_id: read from ViewLayer.IndexOB.X; the file also has Cryptomatte "
                       "ViewLayer.CryptoObject (--ch object_id=ViewLayer.CryptoObject reads it)"),
            std::string::npos)
      << r.out;
}

TEST_F(CliProduction, IdLinesFromCryptomatteMatchTheIndexPasses) {
  const fs::path crypto = cryptomatte_only();
  ink(m_exr, "index_ids.exr", "ink.object,ink.material", kIdLinesOnly);
  const std::string err = ink(crypto, "crypto_ids.exr", "ink.object,ink.material", std::string(kIdLinesOnly) + " --trace");
  EXPECT_NE(err.find("object_id: labels from Cryptomatte ViewLayer.CryptoObject"), std::string::npos) << err;
  EXPECT_NE(err.find("material_id: labels from Cryptomatte ViewLayer.CryptoMaterial"), std::string::npos) << err;
  EXPECT_GE(f1("crypto_ids.exr", "index_ids.exr", "ink.object"), 0.99);
  EXPECT_GE(f1("crypto_ids.exr", "index_ids.exr", "ink.material"), 0.99);
  // Every type together, as a user inks it.
  ink(m_exr, "index_all.exr", "ink");
  ink(crypto, "crypto_all.exr", "ink");
  EXPECT_GE(f1("crypto_all.exr", "index_all.exr", "Y"), 0.99);
}

TEST_F(CliProduction, TheAssetLayerJoinsThePartsOfOneAsset) {
  const fs::path crypto = cryptomatte_only();
  ink(crypto, "objects.exr", "ink.object", kIdLinesOnly);
  ink(crypto, "assets.exr", "ink.object", std::string(kIdLinesOnly) + " --ch object_id=CryptoAsset");
  // One output: the EXR's channel is Y.
  const inkwell::PlaneF objects = read_channel(m_dir / "objects.exr", "Y");
  const inkwell::PlaneF assets = read_channel(m_dir / "assets.exr", "Y");
  ASSERT_FALSE(objects.data.empty());
  ASSERT_FALSE(assets.data.empty());
  // The lamp's base and shade are one asset: the line between them goes, every other stays.
  size_t only_assets = 0, only_objects = 0;
  int x0 = objects.width, x1 = -1, y0 = objects.height, y1 = -1;  // where the objects' ink has more
  for (int y = 0; y < objects.height; ++y) {
    for (int x = 0; x < objects.width; ++x) {
      const bool o = objects.at(x, y) > 0.5f, a = assets.at(x, y) > 0.5f;
      only_assets += a && !o;
      if (!o || a) continue;
      ++only_objects;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  std::printf("object lines: %zu px from CryptoObject, %zu from CryptoAsset; %zu only in the objects' ink, in "
              "x %d..%d, y %d..%d\n",
              ink_pixels(objects), ink_pixels(assets), only_objects, x0, x1, y0, y1);
  EXPECT_EQ(only_assets, 0u);
  // The seam where the base meets the shade: the base is 0.24 m wide at about 6 m with a 533 px
  // focal length, about 21 px of line, in one place.
  EXPECT_GT(only_objects, 15u);
  EXPECT_LE(x1 - x0, 30);
  EXPECT_LE(y1 - y0, 10);
}

TEST_F(CliProduction, TheLayerWithEveryPlaneIsReadAndLayerReadsTheOther) {
  const std::string err = ink(m_exr, "default.exr", "ink");
  EXPECT_NE(err.find("layers ViewLayer, Background each carry normal, depth; read from ViewLayer (the one with the "
                     "most planes"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("--layer Background reads the other"), std::string::npos) << err;
  const std::string chosen = ink(m_exr, "view_layer.exr", "ink", "--layer ViewLayer");
  EXPECT_EQ(chosen.find("warning"), std::string::npos) << chosen;
  ink(m_exr, "background.exr", "ink", "--layer Background");
  const size_t all = ink_pixels(read_channel(m_dir / "view_layer.exr", "Y"));
  const size_t ground = ink_pixels(read_channel(m_dir / "background.exr", "Y"));
  std::printf("ink: %zu px from ViewLayer, %zu from Background (the ground alone)\n", all, ground);
  EXPECT_EQ(ink_pixels(read_channel(m_dir / "default.exr", "Y")), all);
  EXPECT_LT(ground * 3, all);  // only the ground's outline is left
}

}  // namespace
