// Allocation failure on a huge image: a G-buffer whose display window is 12000x12000 (the
// data window is 16x16, so the file is a few hundred bytes and within ReadLimits), composited
// under RLIMIT_AS = 1.5 GiB. Decoding just the ink's inputs (depth + 3 normal channels, float)
// needs 12000 * 12000 * 4 * 4 B = 2.3 GB > 1.5 GiB, so the run cannot succeed; it must end
// with exit 3 or 4 and a message naming the file, the size and "memory", not by a signal and
// not with a core, and write no output. A 480x270 file of the same layout under the same
// limit must succeed: the limit itself leaves room for a normal run.
#include "fault_run.h"
#include <inkwell/test/scratch_dir.h>

#include <gtest/gtest.h>

#include <cctype>

namespace fs = std::filesystem;
using namespace inkwell::test;

namespace {

constexpr rlim_t kAddressSpace = 1536ull << 20;  // 1.5 GiB

/// A Blender-layout G-buffer (depth, normal) with a 16x16 data window in a w x h display window.
void write_gbuffer(const fs::path& path, int w, int h) {
  OIIO::ImageSpec spec(16, 16, 4, OIIO::TypeDesc::FLOAT);
  spec.full_x = spec.full_y = 0;
  spec.full_width = w;
  spec.full_height = h;
  spec.channelnames = {"ViewLayer.Depth.Z", "ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"};
  spec.attribute("compression", "zip");
  std::vector<float> px(16 * 16 * 4);
  for (size_t i = 0; i < px.size(); i += 4) {
    px[i] = 5.0f;  // depth
    px[i + 1] = 0.0f;
    px[i + 2] = 0.0f;
    px[i + 3] = 1.0f;  // normal facing the camera
  }
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), spec)) << OIIO::geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

TEST(HugeImage, OutOfMemoryIsAnErrorNotACrash) {
  if (const std::string why = address_space_limit_unusable(); !why.empty()) GTEST_SKIP() << why;
  ScratchDir dir;
  const fs::path logs = dir.path() / "logs", out = dir.path() / "out";
  fs::create_directories(logs);
  fs::create_directories(out);
  write_gbuffer(dir.path() / "small.exr", 480, 270);
  write_gbuffer(dir.path() / "huge.exr", 12000, 12000);
  if (HasFatalFailure()) return;

  auto composite = [&](const std::string& input) {
    ChildSpec s;
    s.args = {"composite", (dir.path() / input).string(), "-o", (out / "ink.png").string(), "--output", "ink"};
    s.cwd = dir.path();
    s.logs = logs;
    s.as_limit = kAddressSpace;
    return run_child(s);
  };
  const ChildResult small = composite("small.exr");
  ASSERT_EQ(small.exit_code, 0) << "a 480x270 run fails under the same limit: " << describe(small);
  fs::remove(out / "ink.png");

  const ChildResult r = composite("huge.exr");
  EXPECT_EQ(r.signal, 0) << describe(r);
  EXPECT_FALSE(r.core);
  EXPECT_TRUE(r.exit_code == 3 || r.exit_code == 4) << describe(r);
  EXPECT_NE(r.err.find("huge.exr"), std::string::npos) << "does not name the file: " << r.err;
  EXPECT_NE(lower(r.err).find("memory"), std::string::npos) << "does not say memory: " << r.err;
  EXPECT_NE(r.err.find("12000x12000"), std::string::npos) << "does not name the size: " << r.err;
  EXPECT_EQ(names_in(out), std::vector<std::string>{});
}
