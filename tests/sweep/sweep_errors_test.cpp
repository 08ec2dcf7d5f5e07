// Sweep errors: bad keys, values and ranges are refused before any pixel work
// (the read_exr hook must not have run), with messages naming the --vary text.
#include <inkwell/compositor/sweep.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "sweep_test_util.h"

using inkwell::ErrorKind;
using inkwell::compositor::parse_vary;
using inkwell::compositor::run_sweep;
using namespace inkwell::test;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(SweepErrors, ParseVaryRejectsMalformedText) {
  for (const char* bad : {"crease_deg=30", "ink.crease_deg", "ink.=30", ".x=1", "ink.crease_deg=", "ink.crease_deg=30,,60",
                          "ink.crease_deg=30:60", "ink.crease_deg=30:60:0", "ink.crease_deg=30:60:-2",
                          "ink.crease_deg=30:60:2.5", "ink.crease_deg=a:60:3", "ink.crease_deg=30:60:x"}) {
    auto a = parse_vary(bad);
    ASSERT_FALSE(a.ok()) << bad;
    EXPECT_EQ(a.status().kind(), ErrorKind::Usage) << bad;
    EXPECT_TRUE(has(a.status().message(), std::string("--vary ") + bad)) << a.status().message();
  }
}

TEST(SweepErrors, ParseVaryKeepsListsLiteralAndExpandsRanges) {
  auto list = parse_vary("ink.kernel=sobel3,sobel5");
  ASSERT_TRUE(list.ok());
  EXPECT_EQ(list->key, "ink.kernel");
  EXPECT_EQ(list->values, (std::vector<std::string>{"sobel3", "sobel5"}));
  auto range = parse_vary("ink.depth_rel=0.005:0.05:4");
  ASSERT_TRUE(range.ok());
  EXPECT_EQ(range->values, (std::vector<std::string>{"0.005", "0.02", "0.035", "0.05"}));
  auto one = parse_vary("ink.crease_deg=30:60:1");
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->values, (std::vector<std::string>{"30"}));
}

TEST(SweepErrors, MisspelledKeyIsRefusedBeforeAnyRead) {
  ReadCounter counter;
  auto rows = run_sweep(sample_sweep({"ink.crease_dg=30"}));
  ASSERT_FALSE(rows.ok());
  EXPECT_EQ(rows.status().kind(), ErrorKind::Usage);
  const std::string& m = rows.status().message();
  EXPECT_TRUE(has(m, "--vary ink.crease_dg=30: node \"ink\": key \"crease_dg\" is not a parameter of ink_lines")) << m;
  EXPECT_TRUE(has(m, "did you mean \"crease_deg\"")) << m;
  EXPECT_EQ(counter.calls(), 0);
}

TEST(SweepErrors, UnknownNodeIsRefused) {
  auto rows = run_sweep(sample_sweep({"inc.crease_deg=30"}));
  ASSERT_FALSE(rows.ok());
  EXPECT_TRUE(has(rows.status().message(), "has no node \"inc\"")) << rows.status().message();
  EXPECT_TRUE(has(rows.status().message(), "did you mean \"ink\"")) << rows.status().message();
}

TEST(SweepErrors, OutOfRangeOrMistypedValueIsRefusedBeforeAnyRead) {
  ReadCounter counter;
  for (const char* vary : {"ink.crease_deg=30,200", "ink.crease_deg=30,abc", "ink.crease_deg=0:300:3"}) {
    auto rows = run_sweep(sample_sweep({vary}));
    ASSERT_FALSE(rows.ok()) << vary;
    EXPECT_EQ(rows.status().kind(), ErrorKind::Usage) << vary;
    EXPECT_TRUE(has(rows.status().message(), std::string("--vary ") + vary)) << rows.status().message();
    EXPECT_TRUE(has(rows.status().message(), "crease_deg")) << rows.status().message();
  }
  EXPECT_EQ(counter.calls(), 0);
}

TEST(SweepErrors, MoreThanAThousandCombinationsAreRefused) {
  ReadCounter counter;
  auto rows = run_sweep(sample_sweep({"ink.crease_deg=10:100:40", "read.background_depth=1e9:2e9:30"}));
  ASSERT_FALSE(rows.ok());
  EXPECT_EQ(rows.status().kind(), ErrorKind::Usage);
  EXPECT_TRUE(has(rows.status().message(), "1200 combinations")) << rows.status().message();
  EXPECT_EQ(counter.calls(), 0);
}

TEST(SweepErrors, DuplicateAxisAndBadOutputsAreRefused) {
  auto twice = run_sweep(sample_sweep({"ink.crease_deg=30", "ink.crease_deg=60"}));
  ASSERT_FALSE(twice.ok());
  EXPECT_TRUE(has(twice.status().message(), "varied twice")) << twice.status().message();

  auto r = sample_sweep({"ink.crease_deg=30"});
  r.metrics = "/tmp/sweep.txt";
  auto bad_ext = run_sweep(r);
  ASSERT_FALSE(bad_ext.ok());
  EXPECT_EQ(bad_ext.status().kind(), ErrorKind::Usage);
  EXPECT_TRUE(has(bad_ext.status().message(), ".csv, .json")) << bad_ext.status().message();

  r.metrics = "";
  r.sheet = "/nonexistent-folder/sheet.png";
  auto no_dir = run_sweep(r);
  ASSERT_FALSE(no_dir.ok());
  EXPECT_EQ(no_dir.status().kind(), ErrorKind::Input);

  r.sheet = r.base.input.substr(0, r.base.input.size() - 4) + ".exr";  // the input itself
  auto onto_input = run_sweep(r);
  ASSERT_FALSE(onto_input.ok());
  EXPECT_TRUE(has(onto_input.status().message(), "refusing to overwrite")) << onto_input.status().message();
}

// Every file a sweep writes is checked against every input: the camera and graph files too.
TEST(SweepErrors, MetricsOrSheetOverAnInputIsRefused) {
  auto r = sample_sweep({"ink.crease_deg=30"});
  r.metrics = r.base.camera.substr(0, r.base.camera.size() - 5) + ".json";  // the --camera file
  auto onto_camera = run_sweep(r);
  ASSERT_FALSE(onto_camera.ok());
  EXPECT_EQ(onto_camera.status().kind(), ErrorKind::Usage);
  EXPECT_EQ(onto_camera.status().message(),
            "--metrics " + r.metrics + ": is the --camera input (" + r.base.camera + "); refusing to overwrite it");

  r.metrics = "";
  r.base.graph_file = (std::filesystem::path(inkwell::test::source_dir()) / "samples/graphs/default.json").string();
  r.sheet = r.base.graph_file.substr(0, r.base.graph_file.size() - 5) + ".png";
  r.metrics = r.base.graph_file;
  auto onto_graph = run_sweep(r);
  ASSERT_FALSE(onto_graph.ok());
  EXPECT_TRUE(has(onto_graph.status().message(), "is the --graph input")) << onto_graph.status().message();
}

TEST(SweepErrors, MissingInputAndReferenceAreInputErrors) {
  auto r = sample_sweep({"ink.crease_deg=30"});
  r.base.input = "/nonexistent/shot.exr";
  auto rows = run_sweep(r);
  ASSERT_FALSE(rows.ok());
  EXPECT_EQ(rows.status().kind(), ErrorKind::Input);
  EXPECT_TRUE(has(rows.status().message(), "/nonexistent/shot.exr")) << rows.status().message();

  ReadCounter counter;
  auto s = sample_sweep({"ink.crease_deg=30"});
  s.reference = "/nonexistent/freestyle.png";
  auto scored = run_sweep(s);
  ASSERT_FALSE(scored.ok());
  EXPECT_EQ(scored.status().kind(), ErrorKind::Input);
  EXPECT_TRUE(has(scored.status().message(), "/nonexistent/freestyle.png")) << scored.status().message();
  EXPECT_EQ(counter.calls(), 0);
}
