// The render_fur node: only when called for (no texture generated, no shell drawn, no G-buffer
// layers when nothing reads them; the trace says so) and the one-command fur sample
// `inkwell render samples/fur_bunny.json -o fur.png`.
#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/evaluate.h>
#include <inkwell/fur/fur_textures.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <inkwell/test/cli_run.h>
#include <inkwell/test/scratch_dir.h>

namespace compositor = inkwell::compositor;

namespace {

std::string sample(const std::string& relative) { return inkwell::test::source_dir() + "/" + relative; }

compositor::Graph sample_graph(const std::vector<std::string>& sets) {
  compositor::CompositeRequest r;
  r.graph_file = sample("samples/fur_bunny.json");
  r.sets = {"toon.file=" + sample("samples/scenes/bunny.json"), "fur.file=" + sample("samples/scenes/bunny.json"),
            "toon.width=240", "toon.height=135", "fur.width=240", "fur.height=135"};
  r.sets.insert(r.sets.end(), sets.begin(), sets.end());
  auto g = compositor::request_graph(r);
  EXPECT_TRUE(g.ok()) << g.status().message();
  return g.ok() ? *g : compositor::Graph{};
}

}  // namespace

TEST(FurNode, NotReachableMeansNoTextureAndNoDraw) {
  auto plan = compositor::compile(sample_graph({}), {"toon"});
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const auto before = inkwell::fur::texture_stats();
  compositor::Trace trace;
  auto res = compositor::run(*plan, {}, &trace);
  ASSERT_TRUE(res.ok()) << res.status().message();
  const auto after = inkwell::fur::texture_stats();
  EXPECT_EQ(after.shell_levels, before.shell_levels);
  EXPECT_EQ(after.fin_textures, before.fin_textures);
  EXPECT_NE(std::find(trace.culled.begin(), trace.culled.end(), "fur"), trace.culled.end());
  for (const auto& e : trace.entries) EXPECT_NE(e.type, "render_fur");
}

TEST(FurNode, GBufferLayersOnlyWhenSomethingReadsThem) {
  // The fur image alone: the G-buffer port has no reader, so its layers are not drawn.
  auto plan = compositor::compile(sample_graph({}), {"fur"});
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  const auto before = inkwell::fur::texture_stats();
  compositor::Trace trace;
  auto res = compositor::run(*plan, {}, &trace);
  ASSERT_TRUE(res.ok()) << res.status().message();
  EXPECT_EQ(inkwell::fur::texture_stats().shell_levels - before.shell_levels, 25u) << "skin + 24 shells";
  const std::string text = trace.to_text();
  EXPECT_NE(text.find("G-buffer not drawn (no reader)"), std::string::npos) << text;
  // With the inks: drawn.
  auto full = compositor::compile(sample_graph({}), {"image"});
  ASSERT_TRUE(full.ok());
  compositor::Trace t2;
  auto res2 = compositor::run(*full, {}, &t2);
  ASSERT_TRUE(res2.ok()) << res2.status().message();
  EXPECT_EQ(t2.to_text().find("G-buffer not drawn"), std::string::npos);
  const inkwell::PlaneF& img = *res2->outputs.at("image").plane;
  size_t nonfinite = 0, covered = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    for (int c = 0; c < 4; ++c) nonfinite += !std::isfinite(img.data[i * 4 + c]);
    covered += img.data[i * 4 + 3] > 0.5f;
  }
  EXPECT_EQ(nonfinite, 0u);
  EXPECT_GT(covered, img.pixel_count() / 20);
}

TEST(FurNode, CliRendersTheFurSampleInOneCommand) {
  // Run from the repository root, as a user runs the samples: the sample's paths are relative to it.
  inkwell::test::ScratchDir dir;
  const auto r = inkwell::test::run_cli("render samples/fur_bunny.json -o '" + dir.file("fur.png") +
                                            "' --set toon.width=320 --set toon.height=180 --set fur.width=320 "
                                            "--set fur.height=180 --trace",
                                        inkwell::test::source_dir(), dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("fur.png")));
  EXPECT_NE(r.err.find("render_fur"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ink_lines"), std::string::npos) << r.err;
}
