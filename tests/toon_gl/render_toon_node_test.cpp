// The render_toon node: a mesh scene as a graph source (toon image + its own G-buffer) under
// the image-space inks, through the library and the CLI; without OpenGL an Input error that
// names the node (exit 3).
#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/evaluate.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <inkwell/test/cli_run.h>
#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/shared_data.h>

namespace compositor = inkwell::compositor;

namespace {

std::string sample(const std::string& relative) { return inkwell::test::source_dir() + "/" + relative; }

TEST(RenderToonNode, SampleGraphGivesToonImageWithInkOnItsOwnGBuffer) {
  compositor::CompositeRequest r;
  r.input = sample("samples/scenes/trio.json");
  r.graph_file = sample("samples/graphs/toon_scene.json");
  auto g = compositor::request_graph(r);
  ASSERT_TRUE(g.ok()) << g.status().message();
  auto plan = compositor::compile(*g, {"toon", "ink", "image"});
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  compositor::Trace trace;
  auto res = compositor::run(*plan, {}, &trace);
  ASSERT_TRUE(res.ok()) << res.status().message();
  const inkwell::PlaneF& toon = *res->outputs.at("toon").plane;
  const inkwell::PlaneF& ink = *res->outputs.at("ink").plane;
  ASSERT_EQ(toon.width, 960);  // trio.json's camera
  ASSERT_EQ(toon.height, 540);
  size_t surface = 0, inked = 0, nonfinite = 0;
  for (size_t i = 0; i < toon.pixel_count(); ++i) {
    for (int c = 0; c < 4; ++c) nonfinite += !std::isfinite(toon.data[i * 4 + c]);
    surface += toon.data[i * 4 + 3] == 1.f;
    inked += ink.data[i] > 0.5f;
  }
  EXPECT_EQ(nonfinite, 0u);
  // The ground fills the lower part of the frame and the two models stand on it.
  EXPECT_GT(surface, toon.pixel_count() / 3);
  EXPECT_LT(surface, toon.pixel_count());
  // Silhouettes of Suzanne and the bunny at least: thousands of pixels, far from all.
  EXPECT_GT(inked, 2000u);
  EXPECT_LT(inked, toon.pixel_count() / 10);
}

TEST(RenderToonNode, WithoutOpenGlTheCliNamesTheNodeAndExitsThree) {
  inkwell::test::ScratchDir dir;
  ::setenv("INKWELL_GL_DISABLE", "1", 1);
  const auto r = inkwell::test::run_cli("composite '" + sample("samples/scenes/trio.json") + "' --graph '" +
                                            sample("samples/graphs/toon_scene.json") + "' -o out.png",
                                        dir.path());
  ::unsetenv("INKWELL_GL_DISABLE");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("render_toon"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("OpenGL"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.png")));
}

TEST(RenderToonNode, CliWritesTheGoochSample) {
  inkwell::test::ScratchDir dir;
  const auto r = inkwell::test::run_cli("composite '" + sample("samples/scenes/trio.json") + "' --graph '" +
                                            sample("samples/graphs/gooch_scene.json") + "' -o gooch.png --trace",
                                        dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("gooch.png")));
  EXPECT_NE(r.err.find("render_toon"), std::string::npos);
  EXPECT_NE(r.err.find("gooch shading"), std::string::npos) << r.err;
}

TEST(RenderToonNode, RenderVerbWithAGraphWritesTheFinishedImage) {
  // `inkwell render SCENE --graph toon.json -o out.png`: the one-command toon image.
  inkwell::test::ScratchDir dir;
  const auto r = inkwell::test::run_cli("render '" + sample("samples/scenes/trio.json") + "' --graph '" +
                                            sample("samples/graphs/toon_scene.json") +
                                            "' -o toon.png --set toon.width=320 --set toon.height=180",
                                        dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("toon.png")));
  const auto bad = inkwell::test::run_cli("render '" + sample("samples/scenes/trio.json") + "' --graph '" +
                                              sample("samples/graphs/toon_scene.json") + "' -o t.png --size 8x8",
                                          dir.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--set"), std::string::npos) << bad.err;
}

}  // namespace
