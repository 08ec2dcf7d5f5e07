// Colour management of PNG/TIFF outputs through OpenColorIO (color_output.h), with the small
// config in tests/data/ocio: its "standard" view is the exact sRGB encoding built from OCIO's
// own transforms, so it must give inkwell's default output; its "half" view halves the linear
// values, which the linear EXR output predicts; every name a user can get wrong is listed back.
#include <inkwell/test/cli_run.h>
#include <inkwell/test/scratch_dir.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>

namespace fs = std::filesystem;
using inkwell::test::run_cli;

namespace {

std::vector<float> pixels(const fs::path& path, int& channels) {
  // As stored: OIIO would otherwise premultiply a PNG's straight colour by its alpha on reading.
  OIIO::ImageSpec hint;
  hint.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &hint);
  if (!in) return {};
  const OIIO::ImageSpec& s = in->spec();
  channels = s.nchannels;
  std::vector<float> px(size_t(s.width) * s.height * s.nchannels);
  // FLOAT from an 8-bit file: value / 255, exactly.
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return {};
  return px;
}

// Largest difference between two 8-bit images, in steps of 1/255.
int max_step(const fs::path& a, const fs::path& b) {
  int ca = 0, cb = 0;
  const std::vector<float> x = pixels(a, ca), y = pixels(b, cb);
  if (x.empty() || x.size() != y.size() || ca != cb) return 1 << 20;
  int worst = 0;
  for (size_t i = 0; i < x.size(); ++i) worst = std::max(worst, int(std::lround(std::abs(x[i] - y[i]) * 255)));
  return worst;
}

class CliColor : public ::testing::Test {
 protected:
  void SetUp() override {
    m_sample = "'" + (fs::path(inkwell::test::source_dir()) / "samples/gbuffers/suzanne_trio_480x270.exr").string() + "'";
    m_config = "'" + (fs::path(inkwell::test::source_dir()) / "tests/data/ocio/config.ocio").string() + "'";
    ::unsetenv("OCIO");
  }
  void TearDown() override { ::unsetenv("OCIO"); }
  int composite(const std::string& args) const {
    auto r = run_cli("composite " + m_sample + " " + args, m_dir);
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    return r.exit_code;
  }
  inkwell::test::ScratchDir m_scratch;
  const fs::path m_dir = m_scratch.path();
  std::string m_sample, m_config;
};

}  // namespace

TEST_F(CliColor, StandardViewIsTheSrgbEncodingAndHalfViewHalvesTheLinearValues) {
  composite("-o srgb.png");
  composite("--ocio " + m_config + " --display test --view standard -o standard.png");
  EXPECT_LE(max_step(m_dir / "srgb.png", m_dir / "standard.png"), 1);

  composite("-o linear.exr");
  composite("--ocio " + m_config + " --display test --view half -o half.png");
  int cl = 0, ch = 0;
  const std::vector<float> lin = pixels(m_dir / "linear.exr", cl), half = pixels(m_dir / "half.png", ch);
  ASSERT_EQ(cl, 4);
  ASSERT_EQ(ch, 4);
  ASSERT_EQ(lin.size(), half.size());
  int worst = 0;
  size_t covered = 0;
  for (size_t i = 0; i < lin.size() / 4; ++i) {
    const float a = lin[i * 4 + 3];
    if (!(a > 0)) continue;
    ++covered;
    for (int k = 0; k < 3; ++k) {
      const float want = std::clamp(0.5f * lin[i * 4 + k] / a, 0.0f, 1.0f);
      worst = std::max(worst, int(std::lround(std::abs(want - half[i * 4 + k]) * 255)));
    }
    worst = std::max(worst, int(std::lround(std::abs(a - half[i * 4 + 3]) * 255)));
  }
  EXPECT_GT(covered, lin.size() / 8);
  EXPECT_LE(worst, 1);

  // The same transform named as a colour space; and the config from $OCIO.
  composite("--ocio " + m_config + " --colorspace half_gain -o space.png");
  EXPECT_EQ(max_step(m_dir / "half.png", m_dir / "space.png"), 0);
  const std::string config = m_config.substr(1, m_config.size() - 2);
  ::setenv("OCIO", config.c_str(), 1);
  composite("--display test -o env.png");  // the display's default view: standard
  EXPECT_LE(max_step(m_dir / "srgb.png", m_dir / "env.png"), 1);
}

TEST_F(CliColor, WrongNamesAreListedBackAndNothingIsWritten) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--ocio " + m_config + " --display tv -o a.png", "no display \"tv\" (it has test)"},
      {"--ocio " + m_config + " --display test --view filmic -o a.png",
       "display \"test\" has no view \"filmic\" (it has standard, half)"},
      {"--ocio " + m_config + " --colorspace acescg -o a.png",
       "no colour space \"acescg\" (it has linear, srgb_exact, half_gain)"},
      {"--ocio " + m_config + " --colorspace half_gain --display test -o a.png", "give one"},
      {"--ocio " + m_config + " --display test -o a.exr", "an EXR output stays scene-linear"},
      {"--display test -o a.png", "need an OpenColorIO config: --ocio FILE or $OCIO"},
      {"--view half -o a.png", "--view half needs --display"},
  };
  for (const Case& c : cases) {
    auto r = run_cli("composite " + m_sample + " " + c.args, m_dir);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(m_dir / "a.png") || fs::exists(m_dir / "a.exr")) << c.args;
  }
  auto r = run_cli("composite " + m_sample + " --ocio missing.ocio --display test -o a.png", m_dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing.ocio"), std::string::npos) << r.err;
}
