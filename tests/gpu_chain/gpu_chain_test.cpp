// A GL chain in one graph: the mesh into the G-buffer pass's target (float32, rgba16 or the
// lecture's packed rgba8), the GLSL ink reading that texture, over the toon pass, with
// RunInputs::gpu_values on (nothing leaves the GPU before the output: the trace says what was
// kept there and that nothing was downloaded) and off (each GL node reads back at once). Both
// runs draw the same ink: the texture path decodes the codes in GLSL as the read-back does on
// the CPU, and over on the GPU is within an ulp (a fused multiply-add) of the CPU's.
// A CPU node after a GPU value gets exactly the read-back's bytes.
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include <inkwell/test/shared_data.h>

namespace compositor = inkwell::compositor;
using inkwell::PlaneF;

namespace {

std::string sample(const std::string& relative) { return inkwell::test::source_dir() + "/" + relative; }

// The lecture chain over the trio sample at 320x180 (small: the comparison is per pixel).
std::string chain_graph(const std::string& format, const std::string& ink_backend = "gl") {
  const std::string scene = sample("samples/scenes/trio.json");
  const std::string src = "\"file\": \"" + scene + "\", \"width\": 320, \"height\": 180";
  return R"({"nodes": {
    "gbuf": {"type": "render_gbuffer", "params": {)" + src + R"(, "format": ")" + format + R"("}},
    "toon": {"type": "render_toon", "params": {)" + src + R"(, "tones": 3}},
    "ink":  {"type": "ink_lines", "inputs": {"gbuffer": "gbuf.gbuffer"},
             "params": {"backend": ")" + ink_backend + R"(", "preset": "custom", "crease_color": [0.9, 0.2, 0.1]}},
    "comp": {"type": "over", "inputs": {"fg": "ink.image", "bg": "toon.image"}}},
    "outputs": {"image": "comp.image", "toon": "toon.image"}})";
}

struct GraphRun {
  PlaneF image, toon;
  compositor::Trace trace;
  std::string error;
};

GraphRun run_graph(const std::string& json, bool gpu_values) {
  GraphRun r;
  auto g = compositor::parse_graph_json(json, "<gpu chain test>");
  if (!g) return r.error = g.status().message(), r;
  auto plan = compositor::compile(*g, {"image", "toon"});
  if (!plan) return r.error = plan.status().message(), r;
  compositor::RunInputs in;
  in.gpu_values = gpu_values;
  auto res = compositor::run(*plan, in, &r.trace);
  if (!res) return r.error = res.status().message(), r;
  r.image = *res->outputs.at("image").plane;
  r.toon = *res->outputs.at("toon").plane;
  return r;
}

bool any_note(const compositor::Trace& t, const std::string& node, const std::string& text) {
  for (const auto& e : t.entries)
    if (node.empty() || e.node == node)
      for (const auto& n : e.notes)
        if (n.find(text) != std::string::npos) return true;
  return false;
}

// Pixels where the composite is not the toon image: where ink was drawn.
size_t inked_pixels(const GraphRun& r) {
  size_t k = 0;
  for (size_t i = 0; i < r.image.pixel_count(); ++i)
    k += !std::equal(&r.image.data[i * 4], &r.image.data[i * 4] + 4, &r.toon.data[i * 4]);
  return k;
}

}  // namespace

class GpuChain : public ::testing::TestWithParam<const char*> {};

TEST_P(GpuChain, StaysOnTheGpuAndDrawsWhatTheReadBackChainDraws) {
  const std::string format = GetParam();
  const GraphRun gpu = run_graph(chain_graph(format), true);
  ASSERT_TRUE(gpu.error.empty()) << gpu.error;
  const GraphRun readback = run_graph(chain_graph(format), false);
  ASSERT_TRUE(readback.error.empty()) << readback.error;

  for (const char* node : {"gbuf", "toon", "ink", "comp"})
    EXPECT_TRUE(any_note(gpu.trace, node, "kept on the GPU")) << node << "\n" << gpu.trace.to_text();
  EXPECT_FALSE(any_note(gpu.trace, "", "downloaded")) << gpu.trace.to_text();
  EXPECT_TRUE(any_note(gpu.trace, "ink", "on the G-buffer pass's textures")) << gpu.trace.to_text();
  EXPECT_FALSE(any_note(readback.trace, "", "kept on the GPU")) << readback.trace.to_text();

  ASSERT_EQ(gpu.image.width, 320);
  ASSERT_EQ(gpu.image.height, 180);
  ASSERT_EQ(gpu.image.data.size(), readback.image.data.size());
  double max_d = 0;
  size_t differ = 0, nonfinite = 0;
  for (size_t i = 0; i < gpu.image.data.size(); ++i) {
    nonfinite += !std::isfinite(gpu.image.data[i]);
    const double d = std::fabs(double(gpu.image.data[i]) - readback.image.data[i]);
    max_d = std::max(max_d, d);
    differ += d > 0;
  }
  std::printf("  %s chain: %zu of %zu channel values differ from the read-back chain, max|d| %.3g; %zu inked "
              "pixels\n", format.c_str(), differ, gpu.image.data.size(), max_d, inked_pixels(gpu));
  EXPECT_GT(inked_pixels(gpu), 1000u);  // real lines: the comparison is not of two toon images
  EXPECT_EQ(inked_pixels(gpu), inked_pixels(readback));
  EXPECT_EQ(gpu.toon.data, readback.toon.data);  // the toon pass's read-back, either way
  EXPECT_EQ(nonfinite, 0u);
  EXPECT_LE(max_d, 2 * FLT_EPSILON);  // over's fused multiply-add on values <= 1
}

INSTANTIATE_TEST_SUITE_P(Formats, GpuChain, ::testing::Values("rgba8", "rgba16", "float32"));

TEST(GpuChainMixed, ACpuNodeAfterAGpuValueGetsTheReadBackBytes) {
  // ink on the CPU: the G-buffer and the toon image are downloaded for it and for over.
  const GraphRun gpu = run_graph(chain_graph("rgba8", "cpu"), true);
  ASSERT_TRUE(gpu.error.empty()) << gpu.error;
  const GraphRun readback = run_graph(chain_graph("rgba8", "cpu"), false);
  ASSERT_TRUE(readback.error.empty()) << readback.error;
  EXPECT_TRUE(any_note(gpu.trace, "ink", "downloaded gbuf.gbuffer from the GPU")) << gpu.trace.to_text();
  EXPECT_TRUE(any_note(gpu.trace, "comp", "downloaded toon.image from the GPU")) << gpu.trace.to_text();
  EXPECT_EQ(gpu.image.data, readback.image.data);
}
