// load_shell_stack: PNG levels written here with OpenImageIO (8-bit, straight alpha, so every
// expected texel is a known byte / 255), an EXR with associated alpha, and the errors.
#include <inkwell/fur/fur_textures.h>

#include <inkwell/test/scratch_dir.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace inkwell::fur {
namespace {

/// The byte a test image holds at (x, y, c) of level `level`: texel (0, 0) is (200, 0, ...) so
/// that grey+alpha and RGBA have a transparent texel with a colour, (7, 7) is all 255.
std::uint8_t byte_at(int level, int x, int y, int c) {
  if (x == 0 && y == 0) return c == 0 ? 200 : 0;
  if (x == 7 && y == 7) return 255;
  return static_cast<std::uint8_t>((x * 37 + y * 11 + c * 71 + level * 5) * 3 % 256);
}

/// Writes a w x h PNG with `nch` channels (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA), straight alpha.
std::string write_png(const test::ScratchDir& dir, const std::string& name, int level, int w, int h, int nch) {
  const std::string path = dir.file(name);
  std::vector<std::uint8_t> px(static_cast<size_t>(w) * h * nch);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < nch; ++c) px[(static_cast<size_t>(y) * w + x) * nch + c] = byte_at(level, x, y, c);
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out) << path;
  OIIO::ImageSpec spec(w, h, nch, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the bytes are straight: do not un-premultiply
  EXPECT_TRUE(out->open(path, spec)) << out->geterror();
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data())) << out->geterror();
  out->close();
  return path;
}

TEST(LoadShellStack, ReadsPngLevelsAsStraightRgbaWithin1Of255) {
  test::ScratchDir dir;
  const std::vector<std::string> files = {write_png(dir, "skin.png", 0, 8, 8, 3),   // RGB: alpha 1
                                          write_png(dir, "s1.png", 1, 8, 8, 4),     // RGBA
                                          write_png(dir, "s2.png", 2, 8, 8, 2)};    // grey + alpha
  const TextureStats before = texture_stats();
  std::vector<PlaneF> stack;
  const Status st = load_shell_stack(files, stack);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_EQ(texture_stats().shell_levels - before.shell_levels, 3u);
  ASSERT_EQ(stack.size(), 3u);
  const float tol = 1.f / 255;
  bool saw_transparent = false;
  for (int l = 0; l < 3; ++l) {
    ASSERT_EQ(stack[l].width, 8);
    ASSERT_EQ(stack[l].height, 8);
    ASSERT_EQ(stack[l].channels, 4);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const float* px = &stack[l].at(x, y);
        float want[4];
        if (l == 0) {
          for (int c = 0; c < 3; ++c) want[c] = byte_at(0, x, y, c) / 255.f;
          want[3] = 1;
        } else if (l == 1) {
          for (int c = 0; c < 4; ++c) want[c] = byte_at(1, x, y, c) / 255.f;
        } else {
          want[0] = want[1] = want[2] = byte_at(2, x, y, 0) / 255.f;
          want[3] = byte_at(2, x, y, 1) / 255.f;
        }
        saw_transparent |= want[3] == 0;
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(px[c], want[c], tol) << "level " << l << " " << x << "," << y << " c" << c;
      }
  }
  EXPECT_TRUE(saw_transparent) << "the test images should include alpha 0 (straight colour kept)";
}

TEST(LoadShellStack, AssociatedAlphaIsMadeStraight) {
  // EXR stores premultiplied colour: 0.25 at alpha 0.5 is the straight colour 0.5.
  test::ScratchDir dir;
  const std::string exr = dir.file("shell.exr");
  {
    std::vector<float> px(4 * 4 * 4);
    for (size_t p = 0; p < 16; ++p) {
      px[p * 4 + 0] = px[p * 4 + 1] = px[p * 4 + 2] = p == 0 ? 0.f : 0.25f;
      px[p * 4 + 3] = p == 0 ? 0.f : 0.5f;
    }
    auto out = OIIO::ImageOutput::create(exr);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(exr, OIIO::ImageSpec(4, 4, 4, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
  }
  std::vector<PlaneF> stack;
  const Status st = load_shell_stack({exr, exr}, stack);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_NEAR(stack[1].at(1, 0, 0), 0.5f, 1e-6);
  EXPECT_NEAR(stack[1].at(1, 0, 3), 0.5f, 1e-6);
  EXPECT_EQ(stack[1].at(0, 0, 0), 0.f);  // alpha 0: colour 0, not NaN
}

TEST(LoadShellStack, MissingFileIsAnInputErrorNamingIt) {
  test::ScratchDir dir;
  const std::string skin = write_png(dir, "skin.png", 0, 8, 8, 4);
  const std::string missing = dir.file("no_such_shell.png");
  std::vector<PlaneF> stack(1);
  const Status st = load_shell_stack({skin, missing}, stack);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_EQ(st.message().rfind(missing, 0), 0u) << st.message();  // the location comes first
  EXPECT_EQ(stack.size(), 1u);  // untouched
}

TEST(LoadShellStack, LevelsOfAnotherSizeAreRefused) {
  test::ScratchDir dir;
  const std::string a = write_png(dir, "a.png", 0, 8, 8, 4), b = write_png(dir, "b.png", 1, 16, 16, 4);
  std::vector<PlaneF> stack;
  const Status st = load_shell_stack({a, a, b}, stack);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_NE(st.message().find(b + ": 16x16, expected 8x8"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find(a), std::string::npos) << st.message();
}

TEST(LoadShellStack, NonSquareLevelsAreRefused) {
  test::ScratchDir dir;
  const std::string a = write_png(dir, "wide.png", 0, 16, 8, 4);
  std::vector<PlaneF> stack;
  const Status st = load_shell_stack({a, a}, stack);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_NE(st.message().find(a + ": 16x8 is not square"), std::string::npos) << st.message();
}

TEST(LoadShellStack, NeedsTheSkinAndAtLeastOneShell) {
  test::ScratchDir dir;
  const std::string a = write_png(dir, "a.png", 0, 8, 8, 4);
  std::vector<PlaneF> stack;
  for (const auto& files : {std::vector<std::string>{}, std::vector<std::string>{a}}) {
    const Status st = load_shell_stack(files, stack);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.kind(), ErrorKind::Usage);
    EXPECT_NE(st.message().find("need 2 to 513"), std::string::npos) << st.message();
  }
}

}  // namespace
}  // namespace inkwell::fur
