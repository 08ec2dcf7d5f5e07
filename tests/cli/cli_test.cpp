// The CLI end to end on the sample G-buffer shipped in samples/ (no ../shared needed):
// exit codes, one-line errors, outputs, temp-file safety, frame sequences.
#include <inkwell/test/cli_run.h>
#include <inkwell/test/shared_data.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <unistd.h>

namespace fs = std::filesystem;
using inkwell::test::run_cli;

namespace {

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() / ("inkwell_cli_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
    m_sample = fs::path(inkwell::test::source_dir()) / "samples/gbuffers/suzanne_trio_480x270.exr";
    m_camera = fs::path(inkwell::test::source_dir()) / "samples/gbuffers/suzanne_trio_480x270.camera.json";
    ASSERT_TRUE(fs::exists(m_sample)) << m_sample;
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string sample() const { return "'" + m_sample.string() + "'"; }
  /// Files in the temp dir other than the captured stdout/stderr.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(m_dir)) {
      const std::string n = e.path().filename().string();
      if (n != "cli.stdout" && n != "cli.stderr") names.push_back(n);
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path m_dir, m_sample, m_camera;
};

}  // namespace

TEST_F(Cli, CompositeWritesInkedPngAndSaysWhere) {
  auto r = run_cli("composite " + sample() + " --camera '" + m_camera.string() + "' -o inked.png", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote inked.png"), std::string::npos);
  EXPECT_EQ(files(), (std::vector<std::string>{"inked.png"}));
}

namespace {

/// Pixel counts of a grey 8-bit PNG: full ink (255), partial (1..254), total.
struct GreyCounts {
  size_t full = 0, partial = 0, total = 0;
  int channels = 0;
};

GreyCounts grey_counts(const fs::path& png) {
  GreyCounts c;
  auto in = OIIO::ImageInput::open(png.string());
  if (!in) return c;
  c.channels = in->spec().nchannels;
  std::vector<unsigned char> px(in->spec().image_pixels() * c.channels);
  if (!in->read_image(0, 0, 0, c.channels, OIIO::TypeDesc::UINT8, px.data())) return c;
  c.total = px.size();
  for (unsigned char v : px) {
    c.full += v == 255;
    c.partial += v != 0 && v != 255;
  }
  return c;
}

}  // namespace

TEST_F(Cli, InkOutputIsAGreyCoverageImage) {
  auto r = run_cli("composite " + sample() + " -o lines.png --output ink", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const GreyCounts aa = grey_counts(m_dir / "lines.png");
  EXPECT_EQ(aa.channels, 1);
  EXPECT_GT(aa.full, 1000u);  // suzanne, torus, cube and the horizon all carry lines
  EXPECT_LT(aa.full, aa.total / 4);
  EXPECT_GT(aa.partial, 0u);  // 2 px lines are anti-aliased by coverage

  // A 1 px line has no partial pixels: coverage is written linearly (1 -> 255), never sRGB-encoded.
  r = run_cli("composite " + sample() + " -o thin.png --output ink --set ink.width_px=1", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const GreyCounts thin = grey_counts(m_dir / "thin.png");
  EXPECT_GT(thin.full, 500u);
  EXPECT_EQ(thin.partial, 0u);
}

// --png-compression trades size for time and nothing else: the same pixels at every level, a
// level outside zlib's 0..9 refused before any work.
TEST_F(Cli, PngCompressionLevelChangesOnlyTheSize) {
  std::uintmax_t size[10] = {};
  for (int level : {0, 1, 9}) {
    const std::string out = "c" + std::to_string(level) + ".png";
    auto r = run_cli("composite " + sample() + " -o " + out + " --png-compression " + std::to_string(level), m_dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    size[level] = fs::file_size(m_dir / out);
  }
  EXPECT_GT(size[0], size[1]);
  EXPECT_GT(size[1], size[9]);
  // Decoded, both are the default output's pixels.
  auto pixels = [](const fs::path& p) {
    auto in = OIIO::ImageInput::open(p.string());
    std::vector<unsigned char> v;
    if (!in) return v;
    v.resize(in->spec().image_bytes());
    in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::UINT8, v.data());
    return v;
  };
  EXPECT_EQ(pixels(m_dir / "c0.png"), pixels(m_dir / "c1.png"));
  EXPECT_FALSE(pixels(m_dir / "c1.png").empty());
  EXPECT_EQ(pixels(m_dir / "c9.png"), pixels(m_dir / "c1.png"));
  auto r = run_cli("composite " + sample() + " -o bad.png --png-compression 10", m_dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--png-compression 10: expects 0..9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m_dir / "bad.png"));
}
TEST_F(Cli, AllOutputsGoToOneExrAsLayers) {
  auto r = run_cli("composite " + sample() + " -o layers.exr --output all", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto in = OIIO::ImageInput::open((m_dir / "layers.exr").string());
  ASSERT_TRUE(in);
  std::vector<std::string> names;
  for (int c = 0; c < in->spec().nchannels; ++c) names.push_back(in->spec().channel_name(c));
  for (const char* want : {"R", "A", "ink", "ink.silhouette", "ink.border", "ink.crease", "ink.material",
                           "ink.object", "beauty.R"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
  r = run_cli("composite " + sample() + " -o layers.png --output image,ink", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("several outputs need an .exr file"), std::string::npos) << r.err;
}

TEST_F(Cli, TraceShowsOnlyWhatRanAndWhatWasRead) {
  auto r = run_cli("composite " + sample() + " -o beauty.exr --output beauty --trace", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("trace: read"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("planes: color"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("trace: ink "), std::string::npos) << r.err;  // ink node did not run
  EXPECT_NE(r.err.find("not run (no requested output needs them): ink, comp"), std::string::npos) << r.err;
}

TEST_F(Cli, MissingInputIsExit3NamingTheFile) {
  auto r = run_cli("composite nothere.exr -o out.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("nothere.exr"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  EXPECT_TRUE(files().empty());
}

TEST_F(Cli, NotAnExrIsExit3) {
  { std::ofstream(m_dir / "fake.exr") << "this is not an EXR file\n"; }
  auto r = run_cli("composite fake.exr -o out.png", m_dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("fake.exr"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m_dir / "out.png"));
}

TEST_F(Cli, BadFlagIsExit2) {
  auto r = run_cli("composite " + sample() + " -o out.png --no-such-flag", m_dir);
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(Cli, UnknownSetKeyIsExit2BeforeAnyWork) {
  auto r = run_cli("composite " + sample() + " -o out.png --set ink.widht=2", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key \"widht\" is not a parameter of ink_lines"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m_dir / "out.png"));
}

TEST_F(Cli, UnwritableOutputFolderIsExit3) {
  auto r = run_cli("composite " + sample() + " -o no/such/dir/out.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no/such/dir/out.png"), std::string::npos) << r.err;
}

TEST_F(Cli, RefusesToOverwriteItsInput) {
  fs::copy_file(m_sample, m_dir / "in.exr");
  const auto before = fs::file_size(m_dir / "in.exr");
  auto r = run_cli("composite in.exr -o in.exr", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(m_dir / "in.exr"), before);
}

TEST_F(Cli, FailedRunKeepsThePreviousOutput) {
  { std::ofstream(m_dir / "out.png") << "previous"; }
  { std::ofstream(m_dir / "broken.exr") << "garbage"; }
  auto r = run_cli("composite broken.exr -o out.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(inkwell::test::slurp(m_dir / "out.png"), "previous");
  EXPECT_EQ(files(), (std::vector<std::string>{"broken.exr", "out.png"}));  // no temp file left
}

TEST_F(Cli, FrameSequenceFinishesGoodFramesAndNamesBadOnes) {
  fs::copy_file(m_sample, m_dir / "shot.0001.exr");
  { std::ofstream(m_dir / "shot.0002.exr") << "damaged"; }
  fs::copy_file(m_sample, m_dir / "shot.0003.exr");
  auto r = run_cli("composite shot.####.exr --frames 1-3 -o out.####.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("frame 2: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shot.0002.exr: not an OpenEXR file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 frames failed: 2"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(m_dir / "out.0001.png"));
  EXPECT_TRUE(fs::exists(m_dir / "out.0003.png"));
  EXPECT_FALSE(fs::exists(m_dir / "out.0002.png"));
}

// A sequence whose frames are mostly missing names the first ten, per line and in the summary,
// and gives the rest as ranges: no line per frame of a million.
TEST_F(Cli, MissingFramesOfALongSequenceAreSummarised) {
  fs::copy_file(m_sample, m_dir / "shot.0001.exr");
  auto r = run_cli("composite shot.####.exr --frames 1-40 -o out.####.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  size_t frame_lines = 0;
  for (size_t at = r.err.find("inkwell: frame "); at != std::string::npos; at = r.err.find("inkwell: frame ", at + 1))
    ++frame_lines;
  EXPECT_EQ(frame_lines, 10u) << r.err;
  EXPECT_NE(r.err.find("39 of 40 frames failed: 2 (shot.0002.exr), 3 (shot.0003.exr)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", 11 (shot.0011.exr) and 29 more: 12-40\n"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(m_dir / "out.0001.png"));
}

// A farm's array task: --shard K/N takes the K-th contiguous chunk; --skip-existing resumes a
// re-queued job without redoing finished frames; --frame-log gets one JSON line per frame.
TEST_F(Cli, ShardsSkipFinishedFramesAndLogEachFrame) {
  for (const char* f : {"shot.0001.exr", "shot.0002.exr", "shot.0003.exr", "shot.0004.exr", "shot.0005.exr"})
    fs::copy_file(m_sample, m_dir / f);
  // 5 frames in 2 chunks: [1, 2] and [3, 4, 5].
  auto second = run_cli("composite shot.####.exr --frames 1-5 --shard 2/2 -o out.####.png", m_dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_FALSE(fs::exists(m_dir / "out.0002.png"));
  EXPECT_TRUE(fs::exists(m_dir / "out.0003.png") && fs::exists(m_dir / "out.0005.png"));
  { std::ofstream(m_dir / "out.0001.png") << "finished before"; }
  auto resumed = run_cli("composite shot.####.exr --frames 1-5 --skip-existing --frame-log log.jsonl -o out.####.png",
                         m_dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("wrote 1 frames (4 skipped: already written)"), std::string::npos) << resumed.out;
  EXPECT_EQ(inkwell::test::slurp(m_dir / "out.0001.png"), "finished before");
  EXPECT_TRUE(fs::exists(m_dir / "out.0002.png"));
  const std::string log = inkwell::test::slurp(m_dir / "log.jsonl");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 5) << log;
  EXPECT_NE(log.find("\"frame\":2,\"input\":\"shot.0002.exr\",\"output\":\"out.0002.png\",\"seconds\":"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("\"status\":\"skipped\""), std::string::npos) << log;
  // A failed frame is in the log with its error, and in the exit code.
  fs::remove(m_dir / "out.0004.png");
  { std::ofstream(m_dir / "shot.0004.exr", std::ios::trunc) << "damaged"; }
  auto failed = run_cli("composite shot.####.exr --frames 4 --frame-log log.jsonl -o out.####.png", m_dir);
  EXPECT_EQ(failed.exit_code, 3);
  const std::string log2 = inkwell::test::slurp(m_dir / "log.jsonl");
  EXPECT_NE(log2.find("\"error\":\"<default graph>: node \\\"read\\\" (read_exr): shot.0004.exr: not an OpenEXR file"),
            std::string::npos)
      << log2;
  EXPECT_NE(log2.find("\"status\":\"failed\""), std::string::npos) << log2;
  EXPECT_FALSE(fs::exists(m_dir / "out.0004.png"));
  // Bad shards and the options without --frames are usage errors.
  EXPECT_EQ(run_cli("composite shot.####.exr --frames 1-5 --shard 3/2 -o out.####.png", m_dir).exit_code, 2);
  EXPECT_EQ(run_cli("composite shot.####.exr --frames 1-5 --shard x -o out.####.png", m_dir).exit_code, 2);
  EXPECT_EQ(run_cli("composite shot.0001.exr --skip-existing -o one.png", m_dir).exit_code, 2);
}

// Two frames never share a path: checked before the first write, so nothing is written.
TEST_F(Cli, FramesWritingOverAnInputAreRefusedBeforeAnyWrite) {
  fs::copy_file(m_sample, m_dir / "s.0.exr");
  fs::copy_file(m_sample, m_dir / "s.10.exr");
  const std::string before = inkwell::test::slurp(m_dir / "s.10.exr");
  auto r = run_cli("composite s.#.exr --frames 0,10 -o s.1#.exr", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frame 0 would write s.10.exr, the input of frame 10"), std::string::npos) << r.err;
  EXPECT_EQ(inkwell::test::slurp(m_dir / "s.10.exr"), before);
  EXPECT_EQ(files(), (std::vector<std::string>{"s.0.exr", "s.10.exr"}));
}

// -o is checked against every input, the graph and camera files too, whatever their names.
TEST_F(Cli, OutputOverTheGraphOrCameraFileIsRefused) {
  fs::copy_file(fs::path(inkwell::test::source_dir()) / "samples/graphs/default.json", m_dir / "g.png");
  fs::copy_file(m_camera, m_dir / "cam.png");
  const std::string graph = inkwell::test::slurp(m_dir / "g.png"), camera = inkwell::test::slurp(m_dir / "cam.png");
  auto r = run_cli("composite " + sample() + " --graph g.png -o g.png", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "inkwell: -o g.png: is the --graph input (g.png); refusing to overwrite it\n");
  r = run_cli("composite " + sample() + " --camera cam.png -o ./cam.png", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "inkwell: -o ./cam.png: is the --camera input (cam.png); refusing to overwrite it\n");
  EXPECT_EQ(inkwell::test::slurp(m_dir / "g.png"), graph);
  EXPECT_EQ(inkwell::test::slurp(m_dir / "cam.png"), camera);
  EXPECT_EQ(files(), (std::vector<std::string>{"cam.png", "g.png"}));
}

// composite and info read --ch with one parser: an empty item is refused by both.
TEST_F(Cli, EmptyChannelOverrideIsRefusedByCompositeAndInfo) {
  for (const std::string& verb : {"composite " + sample() + " -o o.png", "info " + sample()}) {
    auto r = run_cli(verb + " --ch ''", m_dir);
    EXPECT_EQ(r.exit_code, 2) << verb;
    EXPECT_EQ(r.err, "inkwell: channel override \"\": expected semantic=channels (e.g. normal=N)\n") << verb;
  }
  EXPECT_FALSE(fs::exists(m_dir / "o.png"));
}

TEST_F(Cli, UnknownCommandIsNamed) {
  auto r = run_cli("frobnicate", m_dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "inkwell: unknown command \"frobnicate\" (commands: composite, info, nodes, sweep, render)\n");
}

// A report that cannot reach stdout, and a file past the size limit (ulimit -f), are failed
// commands with a message: exit 3, not 0, and not death by SIGXFSZ.
TEST_F(Cli, FailedWritesToStdoutAndPastTheFileSizeLimitAreErrors) {
  const auto sh = [&](const std::string& cmd) {
    const int status = std::system(("cd '" + m_dir.string() + "' && " + cmd + " 2>cli.stderr").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  };
  const std::string cli = "'" + inkwell::test::cli_path() + "'";
  EXPECT_EQ(sh(cli + " nodes >/dev/full"), 3);
  EXPECT_NE(inkwell::test::slurp(m_dir / "cli.stderr").find("writing to standard output failed: No space left"),
            std::string::npos)
      << inkwell::test::slurp(m_dir / "cli.stderr");
  EXPECT_EQ(sh("(ulimit -f 16; " + cli + " composite " + sample() + " -o big.exr >/dev/null)"), 3);
  const std::string err = inkwell::test::slurp(m_dir / "cli.stderr");
  EXPECT_NE(err.find("big.exr"), std::string::npos) << err;
  EXPECT_NE(err.find("File too large"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(m_dir / "big.exr"));
}

TEST_F(Cli, PrintfFramePatternWorks) {
  fs::copy_file(m_sample, m_dir / "shot.0004.exr");
  auto r = run_cli("composite shot.%04d.exr --frames 4 -o out.%04d.png --output ink", m_dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(m_dir / "out.0004.png"));
}

TEST_F(Cli, InfoPrintsChannelsPresetMappingAndNeeds) {
  auto r = run_cli("info " + sample(), m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ViewLayer.Normal.X"), std::string::npos);
  EXPECT_NE(r.out.find("preset: blender (auto-detected"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("normal <- ViewLayer.Normal.X, ViewLayer.Normal.Y, ViewLayer.Normal.Z"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("ink (ink_lines) needs normal: found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera: none given"), std::string::npos) << r.out;
}

TEST_F(Cli, ChannelOverrideThatMatchesNothingFailsWithTheName) {
  auto r = run_cli("composite " + sample() + " -o out.png --ch normal=Nope.N", m_dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("Nope.N"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpHasExamplesAndExitsZero) {
  auto r = run_cli("--help", m_dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Examples:"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
}

namespace {

// Every channel of `src` (one part) as float, and its spec.
bool read_floats(const fs::path& src, OIIO::ImageSpec& spec, std::vector<float>& px) {
  auto in = OIIO::ImageInput::open(src.string());
  if (!in) return false;
  spec = in->spec();
  px.resize(size_t(spec.width) * spec.height * spec.nchannels);
  return in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data());
}

// The sample re-written with DWAA compression (one part, every channel as it was), through
// OIIO as a host's EXR writer would.
bool write_dwaa_copy(const fs::path& src, const fs::path& dst) {
  OIIO::ImageSpec spec;
  std::vector<float> px;
  if (!read_floats(src, spec, px)) return false;
  spec.attribute("compression", "dwaa");
  auto out = OIIO::ImageOutput::create("openexr");
  return out && out->open(dst.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close();
}

}  // namespace

// A plane the ink reads from lossily stored channels is said on stderr without --trace (DWA
// quantises Blender's Normal.Y), once, naming the file, the plane and the channel; the lossy
// beauty (Combined.R, G, B) is not.
TEST_F(Cli, LossyNormalsAreWarnedAboutWithoutTrace) {
  ASSERT_TRUE(write_dwaa_copy(m_sample, m_dir / "dwaa.exr"));
  auto r = run_cli("composite dwaa.exr -o o.png", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("inkwell: warning: dwaa.exr: normal (ViewLayer.Normal.Y) is stored with lossy DWAA compression"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("warning", r.err.find("warning") + 1), std::string::npos) << "one warning: " << r.err;
  // The sample itself (ZIP) gives none.
  r = run_cli("composite " + sample() + " -o p.png", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

namespace {

// The sample with a second view layer, "Background", holding the same passes and listed first
// (Blender orders layers alphabetically).
bool write_two_layer_copy(const fs::path& src, const fs::path& dst) {
  OIIO::ImageSpec s;
  std::vector<float> px;
  if (!read_floats(src, s, px)) return false;
  OIIO::ImageSpec spec(s.width, s.height, 2 * s.nchannels, OIIO::TypeDesc::FLOAT);
  spec.channelnames.clear();
  for (int c = 0; c < s.nchannels; ++c) {
    const std::string n = s.channel_name(c);
    spec.channelnames.push_back("Background" + n.substr(n.find('.')));
  }
  for (int c = 0; c < s.nchannels; ++c) spec.channelnames.push_back(s.channel_name(c));
  spec.alpha_channel = -1;
  std::vector<float> two(px.size() * 2);
  const size_t n = size_t(s.nchannels);
  for (size_t i = 0; i < size_t(s.width) * s.height; ++i) {
    std::copy_n(&px[i * n], n, &two[i * 2 * n]);
    std::copy_n(&px[i * n], n, &two[i * 2 * n + n]);
  }
  auto out = OIIO::ImageOutput::create("openexr");
  return out && out->open(dst.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, two.data()) && out->close();
}

}  // namespace

// Two view layers: info lists both with their planes and says which is read; composite warns
// about the tie and --layer reads the other without a word; an unknown layer names the layers.
TEST_F(Cli, ViewLayersAreListedChosenByNameAndATieIsSaid) {
  ASSERT_TRUE(write_two_layer_copy(m_sample, m_dir / "two.exr"));
  auto r = run_cli("info two.exr", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("layers (2):\n  Background: color depth material_id normal object_id  <- read\n"
                       "  ViewLayer: color depth material_id normal object_id\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("normal <- Background.Normal.X"), std::string::npos) << r.out;
  r = run_cli("info two.exr --layer ViewLayer", m_dir);
  EXPECT_NE(r.out.find("normal <- ViewLayer.Normal.X"), std::string::npos) << r.out;

  r = run_cli("composite two.exr -o a.png", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("inkwell: warning: two.exr: layers Background, ViewLayer each carry"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--layer ViewLayer reads the other"), std::string::npos) << r.err;
  r = run_cli("composite two.exr --layer ViewLayer -o b.png", m_dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  r = run_cli("composite two.exr --layer Foreground -o c.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no layer \"Foreground\" (layers: Background, ViewLayer)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m_dir / "c.png"));
  // sweep reads through the same node: its --layer is the same choice.
  r = run_cli("sweep two.exr --layer Foreground --vary ink.crease_deg=30,60 -o sheet.png", m_dir);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no layer \"Foreground\""), std::string::npos) << r.err;
  r = run_cli("sweep two.exr --layer ViewLayer --vary ink.crease_deg=30,60 -o sheet.png", m_dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}
