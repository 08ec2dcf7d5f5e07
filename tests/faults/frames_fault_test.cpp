// A frame sequence with damaged frames: six copies of the sample G-buffer, frame 3 cut to
// half its length, frame 5's header overwritten. `--frames 1-6` must finish the four good
// frames (each byte-equal to a single-frame run on the undamaged sample), exit 3, list the
// two failures by number and file, leave no output or temporary file for them, and touch no
// input.
#include "fault_run.h"
#include <inkwell/test/scratch_dir.h>

#include <gtest/gtest.h>

#include <cstdio>

namespace fs = std::filesystem;
using namespace inkwell::test;

namespace {

std::string frame_name(const std::string& stem, int f, const std::string& ext) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", f);
  return stem + "." + buf + ext;
}

/// True if OIIO (independently of inkwell) can read every pixel of `path`.
bool oiio_decodes(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return false;
  std::vector<float> px(in->spec().image_pixels() * in->spec().nchannels);
  return in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, px.data());
}

}  // namespace

TEST(DamagedFrames, GoodFramesCompleteAndFailuresAreListed) {
  ASSERT_TRUE(fs::exists(sample_gbuffer())) << sample_gbuffer();
  ScratchDir dir;
  const fs::path in = dir.path() / "in", out = dir.path() / "out", logs = dir.path() / "logs";
  for (const auto& d : {in, out, logs}) fs::create_directories(d);
  const std::string good = read_bytes(sample_gbuffer());
  for (int f = 1; f <= 6; ++f) write_bytes(in / frame_name("shot", f, ".exr"), good);
  // Frame 3: truncated (the scanline table points past the end). Frame 5: bytes 8..71 of the
  // header (attribute names, types and sizes right after the magic and version) set to 0xff.
  write_bytes(in / frame_name("shot", 3, ".exr"), good.substr(0, good.size() / 2));
  std::string five = good;
  for (size_t i = 8; i < 72; ++i) five[i] = '\xff';
  write_bytes(in / frame_name("shot", 5, ".exr"), five);
  ASSERT_FALSE(oiio_decodes(in / frame_name("shot", 3, ".exr"))) << "the truncation did not damage frame 3";
  ASSERT_FALSE(oiio_decodes(in / frame_name("shot", 5, ".exr"))) << "the overwrite did not damage frame 5";
  std::vector<std::string> inputs;
  for (int f = 1; f <= 6; ++f) inputs.push_back(read_bytes(in / frame_name("shot", f, ".exr")));

  // Reference: one frame of the undamaged sample, on its own.
  ChildSpec one;
  one.args = {"composite", sample_gbuffer().string(), "-o", (dir.path() / "ref.png").string()};
  one.cwd = dir.path();
  one.logs = logs;
  const ChildResult ref = run_child(one);
  ASSERT_EQ(ref.exit_code, 0) << describe(ref);
  const std::string expected_png = read_bytes(dir.path() / "ref.png");

  ChildSpec seq;
  seq.args = {"composite", (in / "shot.####.exr").string(), "--frames", "1-6", "-o", (out / "out.####.png").string()};
  seq.cwd = dir.path();
  seq.logs = logs;
  const ChildResult r = run_child(seq);
  EXPECT_EQ(r.signal, 0) << describe(r);
  EXPECT_EQ(r.exit_code, 3) << describe(r);

  const std::vector<std::string> want = {frame_name("out", 1, ".png"), frame_name("out", 2, ".png"),
                                         frame_name("out", 4, ".png"), frame_name("out", 6, ".png")};
  EXPECT_EQ(names_in(out), want) << "only the good frames, and nothing else, belong in the output folder";
  for (const std::string& name : want) {
    EXPECT_TRUE(reads_completely((out / name).string(), 480, 270, 4)) << name;
    EXPECT_TRUE(read_bytes(out / name) == expected_png) << name << " differs from a single-frame run";
  }
  for (int f : {3, 5}) {
    const std::string line = "frame " + std::to_string(f) + ": ";
    const size_t at = r.err.find(line);
    ASSERT_NE(at, std::string::npos) << "no line for frame " << f << ": " << r.err;
    const std::string rest = r.err.substr(at, r.err.find('\n', at) - at);
    EXPECT_NE(rest.find(frame_name("shot", f, ".exr")), std::string::npos) << "frame line does not name the file: " << rest;
  }
  for (int f : {1, 2, 4, 6}) EXPECT_EQ(r.err.find("frame " + std::to_string(f) + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 of 6 frames failed: 3 ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", 5 ("), std::string::npos) << r.err;
  for (int f = 1; f <= 6; ++f) {
    EXPECT_TRUE(read_bytes(in / frame_name("shot", f, ".exr")) == inputs[f - 1]) << "input frame " << f << " changed";
  }
  EXPECT_EQ(names_in(in).size(), 6u);
}
