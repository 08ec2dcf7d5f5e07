// write_image / write_exr_layers: round trips through OIIO with independently
// derived values, the temp-file-then-rename contract, and error messages.
#include <inkwell/gbuffer/exr_io.h>

#include <Imath/half.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "exr_fixture.h"

using namespace inkwell;
using namespace inkwell::gbuffer;
using inkwell::test::ScratchDir;

namespace {

// sRGB OETF written out independently of the library (IEC 61966-2-1).
double srgb(double v) { return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

// Raw integer samples of a PNG/TIFF, alpha left straight.
std::vector<unsigned> read_raw(const std::string& path, OIIO::TypeDesc type, int& channels) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& s = in->spec();
  channels = s.nchannels;
  std::vector<unsigned> out(s.image_pixels() * s.nchannels);
  if (type == OIIO::TypeDesc::UINT8) {
    std::vector<unsigned char> v(out.size());
    EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, type, v.data()));
    std::copy(v.begin(), v.end(), out.begin());
  } else {
    std::vector<unsigned short> v(out.size());
    EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, type, v.data()));
    std::copy(v.begin(), v.end(), out.begin());
  }
  return out;
}

// Premultiplied RGBA: straight colour c, alpha a  ->  stored (c*a, a).
PlaneF premultiplied_ramp() {
  PlaneF img(4, 1, 4);
  const float straight[4][4] = {{0.5f, 0.25f, 1.0f, 1.0f}, {0.2f, 0.8f, 0.001f, 0.5f}, {0.7f, 0.1f, 0.0f, 0.25f},
                                {0.9f, 0.9f, 0.9f, 0.0f}};
  for (int x = 0; x < 4; ++x) {
    for (int c = 0; c < 3; ++c) img.at(x, 0, c) = straight[x][c] * straight[x][3];
    img.at(x, 0, 3) = straight[x][3];
  }
  return img;
}

std::vector<std::string> folder_entries(const ScratchDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(ImageWrite, Png8UnpremultipliesAndEncodesSrgb) {
  ScratchDir dir;
  const std::string f = dir.file("out.png");
  const PlaneF img = premultiplied_ramp();
  ASSERT_TRUE(write_image(f, img).ok());
  int nch = 0;
  std::vector<unsigned> px = read_raw(f, OIIO::TypeDesc::UINT8, nch);
  ASSERT_EQ(nch, 4);
  for (int x = 0; x < 4; ++x) {
    const double a = img.at(x, 0, 3);
    for (int c = 0; c < 3; ++c) {
      const double straight = a > 0 ? img.at(x, 0, c) / a : 0.0;
      EXPECT_EQ(px[x * 4 + c], std::lround(srgb(std::min(1.0, straight)) * 255)) << x << "," << c;
    }
    EXPECT_EQ(px[x * 4 + 3], std::lround(a * 255));
  }
  EXPECT_EQ(px[3 * 4 + 0], 0u);  // alpha 0 -> colour 0
}

// The 8-bit encode is the exact formula for every value, including the floats on either side of
// each step of the 8-bit output (where a faster encode would round the other way) and values
// outside [0, 1]. The steps are found here by the test's own search over float bit patterns.
TEST(ImageWrite, Png8SrgbIsExactAtEveryStep) {
  auto encode = [](float v) -> unsigned {
    return unsigned(std::lround(srgb(std::clamp(std::isnan(v) ? 0.0 : double(v), 0.0, 1.0)) * 255));
  };
  auto bits = [](float f) { std::uint32_t b; std::memcpy(&b, &f, 4); return b; };
  auto from = [](std::uint32_t b) { float f; std::memcpy(&f, &b, 4); return f; };
  std::vector<float> values = {0.0f, -0.0f, -1.0f, 1.0f, 2.0f, std::nanf(""), std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::denorm_min(), 0.0031308f};
  for (unsigned k = 1; k < 256; ++k) {
    std::uint32_t lo = 0, hi = bits(1.0f);
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (encode(from(mid)) >= k ? hi : lo) = mid;
    }
    for (int d = -64; d <= 64; ++d) values.push_back(from(hi + d));
  }
  for (std::uint32_t b = 0; b <= bits(1.0f); b += 4099) values.push_back(from(b));  // every 4099th float of [0, 1]
  const int w = 1024, h = int((values.size() + w - 1) / w);
  PlaneF img(w, h, 4, 1.0f);  // alpha 1: colour is written as it is
  for (size_t i = 0; i < values.size(); ++i) img.data[i * 4] = values[i];
  ScratchDir dir;
  const std::string f = dir.file("steps.png");
  ASSERT_TRUE(write_image(f, img).ok());
  int nch = 0;
  const std::vector<unsigned> px = read_raw(f, OIIO::TypeDesc::UINT8, nch);
  ASSERT_EQ(px.size(), img.data.size());
  size_t wrong = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (px[i * 4] == encode(values[i])) continue;
    if (++wrong <= 5) ADD_FAILURE() << "value " << values[i] << " (bits " << bits(values[i]) << "): " << px[i * 4] << " vs " << encode(values[i]);
  }
  EXPECT_EQ(wrong, 0u) << "of " << values.size();
}

TEST(ImageWrite, Png16AndTiff16RoundTrip) {
  ScratchDir dir;
  const PlaneF img = premultiplied_ramp();
  for (const char* name : {"out16.png", "out16.TIF"}) {
    const std::string f = dir.file(name);
    WriteParams p;
    p.type = SampleType::U16;
    ASSERT_TRUE(write_image(f, img, p).ok()) << name;
    int nch = 0;
    std::vector<unsigned> px = read_raw(f, OIIO::TypeDesc::UINT16, nch);
    ASSERT_EQ(nch, 4);
    const double a = img.at(1, 0, 3);
    EXPECT_EQ(px[4 + 1], std::lround(srgb(img.at(1, 0, 1) / a) * 65535)) << name;
    EXPECT_EQ(px[4 + 3], std::lround(a * 65535)) << name;
  }
}

TEST(ImageWrite, GreyIsWrittenLinearly) {
  ScratchDir dir;
  const std::string f = dir.file("mask.png");
  PlaneF mask(3, 1, 1);
  mask.data = {1.0f, 0.5f, -2.0f};
  ASSERT_TRUE(write_image(f, mask).ok());
  int nch = 0;
  std::vector<unsigned> px = read_raw(f, OIIO::TypeDesc::UINT8, nch);
  ASSERT_EQ(nch, 1);
  EXPECT_EQ(px, (std::vector<unsigned>{255, 128, 0}));
}

TEST(ImageWrite, ExrHalfAndFloatAreLinearAsIs) {
  ScratchDir dir;
  PlaneF img(2, 1, 4);
  img.data = {1.0f / 3, 2.0f, 0.5f, 0.5f, 100.25f, 0.0f, 1e-3f, 1.0f};
  for (SampleType t : {SampleType::Half, SampleType::Float}) {
    const std::string f = dir.file(t == SampleType::Half ? "h.exr" : "f.exr");
    WriteParams p;
    p.type = t;
    ASSERT_TRUE(write_image(f, img, p).ok());
    auto in = OIIO::ImageInput::open(f);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, t == SampleType::Half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
    std::vector<float> back(8);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, back.data()));
    for (size_t i = 0; i < 8; ++i) {
      const float expect = t == SampleType::Half ? static_cast<float>(Imath::half(img.data[i])) : img.data[i];
      EXPECT_EQ(back[i], expect) << i;
    }
  }
}

// Beyond ±65504 a half is Inf: a beauty with Blender's 1e10 background wrote Inf into its EXR.
// Half outputs saturate there (images and layers); float outputs keep the value.
TEST(ImageWrite, HalfExrSaturatesWhatAHalfCannotHold) {
  ScratchDir dir;
  PlaneF img(2, 1, 4);
  img.data = {1e10f, -1e10f, 65504.0f, 0.5f, 70000.0f, 3e38f, -65520.0f, 1.0f};
  const std::vector<float> want = {65504.0f, -65504.0f, 65504.0f, 0.5f, 65504.0f, 65504.0f, -65504.0f, 1.0f};
  WriteParams p;
  p.type = SampleType::Half;
  const std::string image = dir.file("image.exr"), layers = dir.file("layers.exr");
  ASSERT_TRUE(write_image(image, img, p).ok());
  ASSERT_TRUE(write_exr_layers(layers, {{"image", &img}}, p).ok());
  for (const std::string& f : {image, layers}) {
    auto in = OIIO::ImageInput::open(f);
    ASSERT_TRUE(in) << f;
    std::vector<float> back(8);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, back.data()));
    EXPECT_EQ(back, want) << f;
  }
  p.type = SampleType::Float;
  ASSERT_TRUE(write_image(dir.file("float.exr"), img, p).ok());
  auto in = OIIO::ImageInput::open(dir.file("float.exr"));
  std::vector<float> back(8);
  ASSERT_TRUE(in && in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, back.data()));
  EXPECT_EQ(back, img.data);
}

TEST(ImageWrite, ExrLayersNameTheirChannels) {
  ScratchDir dir;
  const std::string f = dir.file("layers.exr");
  PlaneF sil(2, 2, 1, 0.25f);
  PlaneF ink(2, 2, 4, 0.5f);
  ASSERT_TRUE(write_exr_layers(f, {{"ink.silhouette", &sil}, {"ink", &ink}}).ok());
  auto in = OIIO::ImageInput::open(f);
  ASSERT_TRUE(in);
  std::vector<std::string> names = in->spec().channelnames;
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"ink.A", "ink.B", "ink.G", "ink.R", "ink.silhouette"}));
  const int c = in->spec().channelindex("ink.silhouette");
  std::vector<float> v(4);
  ASSERT_TRUE(in->read_image(0, 0, c, c + 1, OIIO::TypeDesc::FLOAT, v.data()));
  EXPECT_EQ(v, (std::vector<float>{0.25f, 0.25f, 0.25f, 0.25f}));
}

TEST(ImageWrite, TempFileIsRenamedAndNothingIsLeft) {
  ScratchDir dir;
  const std::string f = dir.file("a.png");
  PlaneF img(2, 2, 1, 1.0f);
  ASSERT_TRUE(write_image(f, img).ok());
  ASSERT_TRUE(write_image(f, img).ok());  // replacing an existing output works too
  EXPECT_EQ(folder_entries(dir), (std::vector<std::string>{"a.png"}));
}

TEST(ImageWriteError, MissingFolderLeavesNoFile) {
  ScratchDir dir;
  const std::string f = dir.file("missing/out.exr");
  PlaneF img(2, 2, 1, 1.0f);
  Status st = write_image(f, img);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_EQ(st.message(), f + ": output folder " + dir.file("missing") + " does not exist");
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(ImageWriteError, UnknownExtensionAndBadPlanes) {
  ScratchDir dir;
  PlaneF img(2, 2, 1, 1.0f);
  Status st = write_image(dir.file("out.jpg"), img);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Usage);
  EXPECT_NE(st.message().find("out.jpg"), std::string::npos);
  EXPECT_NE(st.message().find("\".jpg\""), std::string::npos);

  PlaneF rgb(2, 2, 3, 1.0f);
  st = write_image(dir.file("out.png"), rgb);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("3 channels"), std::string::npos);

  WriteParams p;
  p.type = SampleType::U8;
  EXPECT_FALSE(write_image(dir.file("out.exr"), img, p).ok());
  p.type = SampleType::Half;
  EXPECT_FALSE(write_image(dir.file("out.png"), img, p).ok());
  EXPECT_FALSE(write_exr_layers(dir.file("l.png"), {{"a", &img}}).ok());
  PlaneF other(3, 3, 1);
  EXPECT_FALSE(write_exr_layers(dir.file("l.exr"), {{"a", &img}, {"b", &other}}).ok());
  EXPECT_FALSE(write_exr_layers(dir.file("l.exr"), {{"a", &img}, {"a", &img}}).ok());
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(ImageWriteError, FailedWriteLeavesTheTargetUntouched) {
  ScratchDir dir;
  const std::string f = dir.file("keep.png");
  { std::ofstream(f) << "original"; }
  PlaneF bad(2, 2, 2, 1.0f);
  EXPECT_FALSE(write_image(f, bad).ok());
  std::ifstream in(f);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "original");
  EXPECT_EQ(folder_entries(dir), (std::vector<std::string>{"keep.png"}));
}
