// run_sweep on the in-repo sample: product order, monotonicity, one shared read,
// tiles, metrics and scores. Keys are looked up at test time.
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/sweep.h>
#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/gbuffer/image_read.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "sweep_test_util.h"

namespace fs = std::filesystem;
using inkwell::PlaneF;
using inkwell::compositor::ParamType;
using inkwell::compositor::run_sweep;
using inkwell::compositor::SweepStats;
using namespace inkwell::test;

namespace {

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("inkwell-sweep-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The key of the crease mask among a row's ink counts ("<node>.crease"), "" if none.
std::string crease_key(const inkwell::compositor::SweepRow& row) {
  for (const auto& [k, n] : row.ink_pixels)
    if (k.size() > 7 && k.compare(k.size() - 7, 7, ".crease") == 0) return k;
  return "";
}

}  // namespace

TEST(Sweep, RowsFollowTheCartesianProductOrder) {
  const std::string flag = ink_param_of_type(ParamType::Bool);
  ASSERT_FALSE(flag.empty()) << "ink_lines has no bool parameter to vary";
  auto r = sample_sweep({"ink.crease_deg=30,60", "ink." + flag + "=true,false"});
  std::vector<PlaneF> tiles;
  auto rows = run_sweep(r, &tiles);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  const std::vector<std::vector<std::string>> expected = {
      {"30", "true"}, {"30", "false"}, {"60", "true"}, {"60", "false"}};
  ASSERT_EQ(rows->size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ((*rows)[i].values, expected[i]) << "row " << i;
    EXPECT_GT((*rows)[i].milliseconds, 0.0);
    EXPECT_FALSE((*rows)[i].ink_pixels.empty());
    EXPECT_FALSE((*rows)[i].scored);
  }
  ASSERT_EQ(tiles.size(), expected.size());
  for (const auto& t : tiles) {
    EXPECT_EQ(t.width, 480);
    EXPECT_EQ(t.height, 270);
    EXPECT_EQ(t.channels, 1);  // the ink output is a mask
  }
}

TEST(Sweep, RangeAxisExpandsEvenlyInclusive) {
  auto r = sample_sweep({"ink.crease_deg=30:60:4"});
  auto rows = run_sweep(r);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 4u);
  const char* want[] = {"30", "40", "50", "60"};
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ((*rows)[i].values[0], want[i]);
}

TEST(Sweep, RaisingCreaseAngleNeverAddsCreaseInk) {
  auto r = sample_sweep({"ink.crease_deg=10:150:8"});
  auto rows = run_sweep(r);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 8u);
  const std::string key = crease_key(rows->front());
  ASSERT_FALSE(key.empty()) << "no <node>.crease mask among the ink node's outputs";
  size_t previous = SIZE_MAX;
  for (const auto& row : *rows) {
    const size_t n = row.ink_pixels.at(key);
    std::printf("[sweep] crease_deg %s: %zu crease px\n", row.values[0].c_str(), n);
    EXPECT_LE(n, previous) << "crease_deg " << row.values[0];
    previous = n;
  }
  EXPECT_GT(rows->front().ink_pixels.at(key), rows->back().ink_pixels.at(key));  // the sweep did something
}

TEST(Sweep, GBufferIsReadOncePerReaderConfiguration) {
  const std::string flag = ink_param_of_type(ParamType::Bool);
  ASSERT_FALSE(flag.empty());
  {
    ReadCounter counter;
    SweepStats stats;
    auto rows = run_sweep(sample_sweep({"ink.crease_deg=30,45,60", "ink." + flag + "=true,false"}), nullptr, &stats);
    ASSERT_TRUE(rows.ok()) << rows.status().message();
    EXPECT_EQ(rows->size(), 6u);
    EXPECT_EQ(counter.calls(), 1);  // the real read_exr run, counted by the hook
    EXPECT_EQ(stats.gbuffer_reads, 1u);
    EXPECT_EQ(stats.combinations, 6u);
    EXPECT_FALSE(stats.notes.empty());
  }
  {
    // Control: varying a reader parameter needs one read per distinct value.
    ReadCounter counter;
    SweepStats stats;
    auto rows = run_sweep(sample_sweep({"read.background_depth=1e9,2e9", "ink.crease_deg=30,60"}), nullptr, &stats);
    ASSERT_TRUE(rows.ok()) << rows.status().message();
    EXPECT_EQ(rows->size(), 4u);
    EXPECT_EQ(counter.calls(), 2);
    EXPECT_EQ(stats.gbuffer_reads, 2u);
  }
}

TEST(Sweep, SharedReadGivesTheSameMasksAsAPlainRun) {
  // A combination run on the shared G-buffer equals the graph run on its own (read_exr inside).
  auto r = sample_sweep({"ink.crease_deg=45"});
  std::vector<PlaneF> tiles;
  ASSERT_TRUE(run_sweep(r, &tiles).ok());
  inkwell::compositor::CompositeRequest plain = r.base;
  plain.sets = {"ink.crease_deg=45"};
  auto g = inkwell::compositor::request_graph(plain);
  ASSERT_TRUE(g.ok()) << g.status().message();
  auto plan = inkwell::compositor::compile(*g, {"ink"});
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  auto res = inkwell::compositor::run(*plan);
  ASSERT_TRUE(res.ok()) << res.status().message();
  ASSERT_EQ(tiles.size(), 1u);
  EXPECT_EQ(tiles[0].data, res->outputs.at("ink").plane->data);
}

TEST(Sweep, WritesSheetAndCsv) {
  const fs::path dir = temp_dir("csv");
  auto r = sample_sweep({"ink.crease_deg=30,45,60"});
  r.sheet = (dir / "sheet.png").string();
  r.metrics = (dir / "sweep.csv").string();
  SweepStats stats;
  auto rows = run_sweep(r, nullptr, &stats);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  const auto csv = lines_of(read_text(r.metrics));
  ASSERT_EQ(csv.size(), 4u);  // header + 3 rows
  EXPECT_EQ(csv[0].rfind("ink.crease_deg,ms,", 0), 0u) << csv[0];
  EXPECT_EQ(csv[1].rfind("30,", 0), 0u);
  EXPECT_EQ(csv[0].find("f1"), std::string::npos);  // no --ref, no score columns
  auto sheet = inkwell::gbuffer::read_line_image(r.sheet);
  ASSERT_TRUE(sheet.ok()) << sheet.status().message();
  EXPECT_EQ(sheet->width, stats.sheet.width);
  EXPECT_EQ(sheet->height, stats.sheet.height);
  EXPECT_EQ(stats.sheet.columns, 2);  // ceil(sqrt(3))
  EXPECT_EQ(stats.sheet.rows, 2);
  for (const auto& e : fs::directory_iterator(dir)) {  // no temporary file left behind
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

TEST(Sweep, WideSheetsAreScaledDown) {
  auto r = sample_sweep({"ink.crease_deg=20:120:12"});
  const fs::path dir = temp_dir("wide");
  r.sheet = (dir / "sheet.tif").string();
  r.sheet_params.max_width_px = 1000;
  SweepStats stats;
  ASSERT_TRUE(run_sweep(r, nullptr, &stats).ok());
  EXPECT_EQ(stats.sheet.columns, 4);  // ceil(sqrt(12))
  EXPECT_LE(stats.sheet.width, 1000);
  EXPECT_LT(stats.sheet.scale, 1.0);
  fs::remove_all(dir);
}

TEST(Sweep, JsonMetricsAndScoresAgainstAReference) {
  const fs::path dir = temp_dir("json");
  // Reference: the sample's own ink at crease_deg 45, written as `composite -o x.png` writes it
  // (8-bit PNG, the form the sweep scores), so that row must score 1.
  auto base = sample_sweep({"ink.crease_deg=45"});
  std::vector<PlaneF> ref_tile;
  ASSERT_TRUE(run_sweep(base, &ref_tile).ok());
  const std::string ref = (dir / "ref.png").string();
  ASSERT_TRUE(inkwell::gbuffer::write_image(ref, ref_tile.at(0)).ok());

  auto r = sample_sweep({"ink.crease_deg=20,45,90"});
  r.reference = ref;
  r.metrics = (dir / "sweep.json").string();
  auto rows = run_sweep(r);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  for (const auto& row : *rows) {
    ASSERT_TRUE(row.scored);
    EXPECT_GE(row.score.f1, 0.0);
    EXPECT_LE(row.score.f1, 1.0);
  }
  EXPECT_DOUBLE_EQ((*rows)[1].score.f1, 1.0);
  const auto j = nlohmann::json::parse(read_text(r.metrics));
  ASSERT_EQ(j.at("rows").size(), 3u);
  EXPECT_EQ(j.at("axes").at(0), "ink.crease_deg");
  EXPECT_EQ(j.at("rows").at(1).at("ink.crease_deg"), 45.0);
  EXPECT_DOUBLE_EQ(j.at("rows").at(1).at("f1").get<double>(), 1.0);
  const auto csv = lines_of(inkwell::compositor::sweep_csv(r.axes, *rows));
  EXPECT_NE(csv.at(0).find(",f1,precision,recall,ours_px,ref_px"), std::string::npos) << csv[0];
  fs::remove_all(dir);
}

TEST(Sweep, ImageOutputScoresTheInkMaskAgainstFreestyle) {
  INKWELL_REQUIRE_SHARED(exr, "scenes/bunny/gbuffer.exr");
  INKWELL_REQUIRE_SHARED(camera, "scenes/bunny/camera.json");
  INKWELL_REQUIRE_SHARED(ref, "scenes/bunny/freestyle.png");
  inkwell::compositor::SweepRequest r;
  r.base.input = exr;
  r.base.camera = camera;
  r.base.output_name = "image";  // an RGBA image on the sheet; the "ink" mask is scored
  auto axis = inkwell::compositor::parse_vary("ink.crease_deg=30,60");
  ASSERT_TRUE(axis.ok());
  r.axes = {*axis};
  r.reference = ref;
  std::vector<PlaneF> tiles;
  auto rows = run_sweep(r, &tiles);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  for (const auto& row : *rows) {
    EXPECT_TRUE(row.scored);
    EXPECT_GT(row.score.f1, 0.0);
    EXPECT_LE(row.score.f1, 1.0);
    std::printf("[sweep] bunny crease_deg %s: f1 %.3f precision %.3f recall %.3f\n", row.values[0].c_str(),
                row.score.f1, row.score.precision, row.score.recall);
  }
  EXPECT_EQ(tiles.at(0).channels, 4);
}

// A sweep's F1 is the F1 of the file `inkwell composite --output ink` writes for the same
// parameters (8-bit PNG, read back as ink_score.py reads it). Sobel5 is the case where scoring
// the float plane disagreed: its width-2 lines have neighbours at exactly 0.5 coverage.
TEST(Sweep, ScoreEqualsTheScoreOfTheWrittenPng) {
  INKWELL_REQUIRE_SHARED(exr, "scenes/bunny/gbuffer.exr");
  INKWELL_REQUIRE_SHARED(camera, "scenes/bunny/camera.json");
  INKWELL_REQUIRE_SHARED(ref, "scenes/bunny/freestyle.png");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("inkwell_sweep_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "lines.png").string();
  const std::string cmd = "'" + inkwell::test::cli_path() + "' composite '" + exr + "' --camera '" + camera +
                          "' -o '" + png + "' --output ink --set ink.kernel=sobel5 >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto written = inkwell::gbuffer::read_line_image(png);
  auto reference = inkwell::gbuffer::read_line_image(ref);
  ASSERT_TRUE(written.ok() && reference.ok());
  inkwell::filters::LineScore direct;
  ASSERT_TRUE(inkwell::filters::score_lines(*written, *reference, direct).ok());

  inkwell::compositor::SweepRequest r;
  r.base.input = exr;
  r.base.camera = camera;
  r.base.output_name = "ink";
  auto axis = inkwell::compositor::parse_vary("ink.kernel=sobel5");
  ASSERT_TRUE(axis.ok());
  r.axes = {*axis};
  r.reference = ref;
  auto rows = run_sweep(r);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_DOUBLE_EQ((*rows)[0].score.f1, direct.f1);
  EXPECT_EQ((*rows)[0].score.ours_px, direct.ours_px);
  std::filesystem::remove_all(dir);
}
