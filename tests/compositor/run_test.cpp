// On-demand evaluation: culling, plane selection, freeing, trace.
#include "test_graphs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>

using namespace inkwell;
using namespace inkwell::compositor;

namespace {

std::atomic<int> g_probe_runs{0};

/// A node type that counts its runs: proof that a culled node never executes.
void register_probe() {
  if (find_node_type("test_probe")) return;
  NodeType t;
  t.name = "test_probe";
  t.inputs = {{"image", ValueType::Image, ""}};
  t.outputs = {{"image", ValueType::Image, ""}};
  t.run = [](NodeContext& ctx) {
    ++g_probe_runs;
    ctx.outputs["image"] = Value::of_image(*ctx.inputs.at("image")->plane);
    return Status{};
  };
  register_node_type(t);
}

std::vector<std::string> semantics_of(const Plan& plan, const std::string& node) {
  for (const auto& s : plan.steps)
    if (s.node == node) return s.semantics;
  return {"<node culled>"};
}

}  // namespace

TEST(Compile, BeautyOnlyCullsInkAndReadsOnlyColor) {
  auto plan = compile(test::memory_graph(), {"beauty"});
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  EXPECT_EQ(plan->steps.size(), 2u);
  EXPECT_EQ(semantics_of(*plan, "in"), (std::vector<std::string>{"color"}));
  EXPECT_EQ(plan->culled, (std::vector<std::string>{"ink", "comp"}));
}

TEST(Compile, InkOnlyReadsNormalAndDepth) {
  auto plan = compile(test::memory_graph(), {"ink"});
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(semantics_of(*plan, "in"), (std::vector<std::string>{"normal", "depth"}));
  EXPECT_EQ(semantics_of(*plan, "beauty"), (std::vector<std::string>{"<node culled>"}));
}

TEST(Compile, IdsAreOptionalAndIdsOffDropsThem) {
  auto plan = compile(test::memory_graph(), {"ink"});
  ASSERT_TRUE(plan.ok());
  const auto& in = plan->steps.front();
  ASSERT_EQ(in.node, "in");
  EXPECT_EQ(in.optional_semantics, (std::vector<std::string>{"object_id", "material_id"}));
  Graph g = test::memory_graph();
  ASSERT_TRUE(apply_set(g, "ink.ids=false").ok());
  ASSERT_TRUE(apply_set(g, "ink.border=false").ok());
  auto no_ids = compile(g, {"ink"});
  ASSERT_TRUE(no_ids.ok());
  EXPECT_TRUE(no_ids->steps.front().optional_semantics.empty());
}

TEST(Compile, CreaseOffDropsTheNormalPlane) {
  Graph g = test::memory_graph();
  ASSERT_TRUE(apply_set(g, "ink.crease=false").ok());
  auto plan = compile(g, {"ink"});
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(semantics_of(*plan, "in"), (std::vector<std::string>{"depth"}));
}

TEST(Compile, DefaultGraphFullImageReadsThreePlanes) {
  Graph g = default_graph();
  g.find("read")->params["file"] = std::string("x.exr");
  auto plan = compile(g, {"image"});
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(semantics_of(*plan, "read"), (std::vector<std::string>{"color", "normal", "depth"}));
  EXPECT_TRUE(plan->culled.empty());
}

TEST(Run, CulledNodeNeverRuns) {
  register_probe();
  Graph g = test::memory_graph();
  g.nodes.push_back({"probe", "test_probe", {}, {{"image", {"beauty", "image"}}}});
  g.outputs["probed"] = {"probe", "image"};
  gbuffer::GBuffer gb = test::square_gbuffer();
  RunInputs in;
  in.gbuffers["frame"] = &gb;

  g_probe_runs = 0;
  auto plan = compile(g, {"ink"});
  ASSERT_TRUE(plan.ok());
  Trace trace;
  ASSERT_TRUE(run(*plan, in, &trace).ok());
  EXPECT_EQ(g_probe_runs.load(), 0);
  ASSERT_EQ(trace.entries.size(), 2u);  // in, ink
  EXPECT_EQ(trace.entries[1].node, "ink");

  auto plan2 = compile(g, {"probed"});
  ASSERT_TRUE(plan2.ok());
  ASSERT_TRUE(run(*plan2, in).ok());
  EXPECT_EQ(g_probe_runs.load(), 1);
}

TEST(Run, InMemoryGraphProducesInkOverBeauty) {
  gbuffer::GBuffer gb = test::square_gbuffer();
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  auto plan = compile(test::memory_graph());
  ASSERT_TRUE(plan.ok());
  auto res = run(*plan, in);
  ASSERT_TRUE(res.ok()) << res.status().message();
  const PlaneF& ink = *res->outputs.at("ink").plane;
  const PlaneF& img = *res->outputs.at("image").plane;
  ASSERT_EQ(ink.width, 32);
  // The square's left edge (x = 8) is a depth step 4 -> 2: ink. Far from any edge: none.
  EXPECT_EQ(ink.at(8, 12), 1.0f);
  EXPECT_EQ(ink.at(2, 2), 0.0f);
  // Where ink is 1, the black ink hides the grey beauty; elsewhere the beauty shows.
  EXPECT_FLOAT_EQ(img.at(8, 12, 0), 0.0f);
  EXPECT_FLOAT_EQ(img.at(2, 2, 0), 0.5f);
  EXPECT_FLOAT_EQ(img.at(2, 2, 3), 0.5f);
}

TEST(Run, ResultsAreFreedAfterLastConsumer) {
  gbuffer::GBuffer gb = test::square_gbuffer(64, 64);
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  auto plan = compile(test::memory_graph(), {"image"});
  ASSERT_TRUE(plan.ok());
  Trace trace;
  ASSERT_TRUE(run(*plan, in, &trace).ok());
  // What each node allocated: the beauty pass shares the G-buffer's own plane (nothing), the ink
  // node keeps its image only (no consumer reads its masks), comp its result.
  std::map<std::string, size_t> bytes;
  for (const auto& e : trace.entries) bytes[e.node] = e.bytes;
  const size_t rgba = 64 * 64 * 4 * sizeof(float);
  EXPECT_EQ(bytes.at("beauty"), 0u);
  EXPECT_EQ(bytes.at("ink"), rgba);
  EXPECT_EQ(bytes.at("comp"), rgba);
  // comp is the ink image's last reader: it writes the result into that image (run.cpp hands
  // it over), so one RGBA image is alive at a time.
  EXPECT_EQ(trace.peak_bytes, rgba);
  EXPECT_NE(trace.to_text().find("trace: ink"), std::string::npos);
}

// A result that is also a requested output, or read by a later step, is not handed over: the
// over node writes a new image and the ink image stays as the ink node made it.
TEST(Run, SharedResultsAreNotWrittenInto) {
  gbuffer::GBuffer gb = test::square_gbuffer(64, 64);
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  Graph g = test::memory_graph();
  g.outputs["ink_image"] = {"ink", "image"};
  auto alone = compile(g, {"ink_image"});
  auto both = compile(g, {"image", "ink_image"});
  auto comp_only = compile(g, {"image"});
  ASSERT_TRUE(alone.ok() && both.ok() && comp_only.ok());
  auto a = run(*alone, in);
  Trace trace;
  auto b = run(*both, in, &trace);
  auto c = run(*comp_only, in);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  const PlaneF& ink_alone = *a->outputs.at("ink_image").plane;
  EXPECT_GT(*std::max_element(ink_alone.data.begin(), ink_alone.data.end()), 0.f);  // there is ink
  EXPECT_EQ(b->outputs.at("ink_image").plane->data, ink_alone.data);      // untouched by comp
  EXPECT_EQ(b->outputs.at("image").plane->data, c->outputs.at("image").plane->data);  // same result
  EXPECT_NE(b->outputs.at("image").plane->data, ink_alone.data);
  const size_t rgba = 64 * 64 * 4 * sizeof(float);
  EXPECT_EQ(trace.peak_bytes, 2 * rgba);  // both images are alive
}

// Asked for its coverage as well, the ink node keeps it (and still no centre line).
TEST(Run, InkKeepsTheMasksThatAreRead) {
  gbuffer::GBuffer gb = test::square_gbuffer(64, 64);
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  auto plan = compile(test::memory_graph(), {"image", "ink"});
  ASSERT_TRUE(plan.ok());
  Trace trace;
  auto res = run(*plan, in, &trace);
  ASSERT_TRUE(res.ok());
  const size_t rgba = 64 * 64 * 4 * sizeof(float), mask = 64 * 64 * sizeof(float);
  for (const auto& e : trace.entries)
    if (e.node == "ink") {
      EXPECT_EQ(e.bytes, rgba + mask);
    }
  const auto& coverage = *res->outputs.at("ink").plane;
  ASSERT_EQ(coverage.data.size(), 64u * 64u);
  EXPECT_GT(*std::max_element(coverage.data.begin(), coverage.data.end()), 0.f);  // the square's outline
}

// The ink image is painted band by band while it is styled when no type's mask is read, and from
// whole styled planes when one is: the same image bit for bit either way.
TEST(Run, InkImageIsTheSameWhetherTypeMasksAreReadOrNot) {
  gbuffer::GBuffer gb = test::square_gbuffer(64, 64);
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  Graph g = test::memory_graph();
  g.outputs["ink_image"] = {"ink", "image"};
  g.outputs["sil"] = {"ink", "silhouette"};
  auto banded = compile(g, {"ink_image"});
  auto planes = compile(g, {"ink_image", "sil"});
  ASSERT_TRUE(banded.ok() && planes.ok());
  auto a = run(*banded, in);
  auto b = run(*planes, in);
  ASSERT_TRUE(a.ok() && b.ok());
  const PlaneF& image = *a->outputs.at("ink_image").plane;
  EXPECT_GT(*std::max_element(image.data.begin(), image.data.end()), 0.f);  // there is ink
  EXPECT_EQ(b->outputs.at("ink_image").plane->data, image.data);
  const PlaneF& sil = *b->outputs.at("sil").plane;
  EXPECT_GT(*std::max_element(sil.data.begin(), sil.data.end()), 0.f);
}

TEST(Run, MissingCallerGBufferIsAUsageError) {
  auto plan = compile(test::memory_graph());
  ASSERT_TRUE(plan.ok());
  auto res = run(*plan, {});
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.status().message(),
            "test.json: node \"in\" (gbuffer_input): no G-buffer named \"frame\" was handed to run()");
}

TEST(Run, CallerGBufferWithoutNeededPlaneIsAnInputError) {
  gbuffer::GBuffer gb = test::square_gbuffer();
  gb.planes.erase(gbuffer::kNormal);
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  auto plan = compile(test::memory_graph(), {"ink"});
  ASSERT_TRUE(plan.ok());
  auto res = run(*plan, in);
  ASSERT_FALSE(res.ok());
  EXPECT_EQ(res.status().kind(), ErrorKind::Input);
  EXPECT_NE(res.status().message().find("has no normal plane"), std::string::npos);
}
