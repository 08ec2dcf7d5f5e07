// Every graph shipped in samples/graphs parses and compiles (samples must not rot).
#include <inkwell/test/shared_data.h>

#include <inkwell/compositor/evaluate.h>

#include <gtest/gtest.h>

#include <filesystem>

using namespace inkwell::compositor;

TEST(SampleGraphs, EveryShippedGraphCompiles) {
  const std::filesystem::path dir = std::filesystem::path(inkwell::test::source_dir()) / "samples/graphs";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    auto g = load_graph_file(entry.path().string());
    ASSERT_TRUE(g.ok()) << g.status().message();
    for (auto& node : g->nodes)
      if (node.type == "read_exr") node.params["file"] = std::string("any.exr");
    auto plan = compile(*g);
    EXPECT_TRUE(plan.ok()) << entry.path() << ": " << plan.status().message();
    ++n;
  }
  EXPECT_GE(n, 2);
}
