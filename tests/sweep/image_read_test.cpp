// read_line_image: files written here with OIIO, expected coverage derived by hand
// from ink_score.py's load_ink rule (see image_read.h).
#include <inkwell/gbuffer/image_read.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <unistd.h>

namespace fs = std::filesystem;
using inkwell::gbuffer::read_line_image;

namespace {

fs::path dir() {
  fs::path d = fs::temp_directory_path() / ("inkwell-imread-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

template <class T>
std::string write(const std::string& name, int w, int h, std::vector<std::string> channels, OIIO::TypeDesc type,
                  const std::vector<T>& data) {
  const std::string path = (dir() / name).string();
  OIIO::ImageSpec spec(w, h, static_cast<int>(channels.size()), type);
  spec.channelnames = channels;
  spec.alpha_channel = -1;
  for (size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == "A") spec.alpha_channel = static_cast<int>(i);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // store exactly these samples
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec)) << path;
  EXPECT_TRUE(out->write_image(type, data.data())) << out->geterror();
  out->close();
  return path;
}

}  // namespace

TEST(ReadLineImage, RgbaPngGivesAlphaOverMaxWithoutColourDecode) {
  const std::vector<std::uint8_t> px = {10, 20, 30, 0, 200, 200, 200, 128, 0, 0, 0, 255};
  auto p = read_line_image(write("rgba.png", 3, 1, {"R", "G", "B", "A"}, OIIO::TypeDesc::UINT8, px));
  ASSERT_TRUE(p.ok()) << p.status().message();
  ASSERT_EQ(p->channels, 1);
  EXPECT_EQ(p->data[0], 0.0f);
  EXPECT_EQ(p->data[1], 128.0f / 255.0f);
  EXPECT_EQ(p->data[2], 1.0f);
}

TEST(ReadLineImage, RgbPngGivesMeanOfTheChannels) {
  const std::vector<std::uint8_t> px = {30, 60, 90, 255, 255, 255};
  auto p = read_line_image(write("rgb.png", 2, 1, {"R", "G", "B"}, OIIO::TypeDesc::UINT8, px));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_NEAR(p->data[0], 60.0 / 255.0, 1e-6);  // (30 + 60 + 90) / 3 / 255, no sRGB decode
  EXPECT_EQ(p->data[1], 1.0f);
}

TEST(ReadLineImage, SixteenBitGreyIsDividedBy65535) {
  const std::vector<std::uint16_t> px = {0, 32768, 65535};
  auto p = read_line_image(write("grey16.png", 3, 1, {"Y"}, OIIO::TypeDesc::UINT16, px));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->data[0], 0.0f);
  EXPECT_EQ(p->data[1], 32768.0f / 65535.0f);
  EXPECT_EQ(p->data[2], 1.0f);
}

TEST(ReadLineImage, ExrNonFiniteValuesBecomeZeroOrOne) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> px = {std::nanf(""), inf, -inf, 0.25f};
  auto p = read_line_image(write("y.exr", 4, 1, {"Y"}, OIIO::TypeDesc::FLOAT, px));
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->data, (std::vector<float>{0.0f, 1.0f, 0.0f, 0.25f}));
}

TEST(ReadLineImage, NamedChannels) {
  const std::vector<float> px = {0.25f, 0.5f, 0.75f, 0.125f};
  const std::string path = write("rgba.exr", 1, 1, {"R", "G", "B", "A"}, OIIO::TypeDesc::FLOAT, px);
  auto alpha = read_line_image(path);
  ASSERT_TRUE(alpha.ok());
  EXPECT_EQ(alpha->data[0], 0.125f);
  auto g = read_line_image(path, "G");
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->data[0], 0.5f);
  auto rgb = read_line_image(path, "R,G,B");
  ASSERT_TRUE(rgb.ok());
  EXPECT_EQ(rgb->data[0], 0.5f);
  auto bad = read_line_image(path, "Z");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().kind(), inkwell::ErrorKind::Usage);
  EXPECT_NE(bad.status().message().find(path), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("R,G,B,A"), std::string::npos) << bad.status().message();
}

TEST(ReadLineImage, MissingFileIsAnInputErrorNamingIt) {
  auto p = read_line_image("/nonexistent/lines.png");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().kind(), inkwell::ErrorKind::Input);
  EXPECT_NE(p.status().message().find("/nonexistent/lines.png"), std::string::npos);
}
