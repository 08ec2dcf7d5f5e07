// Compositor hard cases: the blend ops at their exact weights (alpha 0 and 1, factor 0 and 1,
// coverage 0 and 1), and whole graphs (ink, cel and Gooch relighting, blends) run on a 17x9
// G-buffer holding background, NaN and Inf pixels as the reader leaves them; in GL builds the
// ink node's two backends on it.
#include <inkwell/compositor/blend.h>
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>

#include <vector>

#include <inkwell/test/hard_gbuffer.h>

#include "hard_case.h"
#include "stability_util.h"

namespace inkwell::stability {
namespace {

using namespace compositor;

/// Premultiplied RGBA with rgb <= a, deterministic values in (0, 1).
PlaneF rgba(int w, int h, float alpha, unsigned seed) {
  PlaneF p(w, h, 4);
  for (size_t i = 0; i < p.pixel_count(); ++i) {
    const float a = alpha >= 0 ? alpha : float((i * 37 + seed) % 97) / 96.f;
    for (int c = 0; c < 3; ++c) p.data[i * 4 + c] = a * float((i * 13 + c * 7 + seed) % 89) / 88.f;
    p.data[i * 4 + 3] = a;
  }
  return p;
}

/// The 17x9 hard G-buffer (<inkwell/test/hard_gbuffer.h>), finalized as the reader leaves it.
gbuffer::GBuffer hard_gbuffer() {
  gbuffer::GBuffer gb = test::hard_wall_gbuffer(rgba(17, 9, -1, 3));
  EXPECT_TRUE(gbuffer::finalize_gbuffer(gb).ok());
  return gb;
}

Graph hard_graph(const std::string& backend) {
  Graph g;
  g.source = "stability.json";
  g.nodes.push_back({"in", "gbuffer_input", {{"name", std::string("frame")}}, {}});
  g.nodes.push_back({"beauty", "pass", {}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.nodes.push_back({"ink", "ink_lines", {{"backend", backend}}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.nodes.push_back({"cel", "cel_shade", {{"tones", 3.0}}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.nodes.push_back({"gooch", "gooch_shade", {{"highlight", true}}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.nodes.push_back({"inked", "over", {}, {{"fg", {"ink", "image"}}, {"bg", {"beauty", "image"}}}});
  g.nodes.push_back({"toon", "multiply", {}, {{"a", {"cel", "image"}}, {"b", {"gooch", "image"}}}});
  g.nodes.push_back({"mixed", "mix", {{"factor", 1.0}}, {{"a", {"inked", "image"}}, {"b", {"toon", "image"}}}});
  for (const char* out : {"image", "coverage", "silhouette", "border", "crease", "material", "object"})
    g.outputs[std::string("ink.") + out] = {"ink", out};
  g.outputs["cel"] = {"cel", "image"};
  g.outputs["gooch"] = {"gooch", "image"};
  g.outputs["mixed"] = {"mixed", "image"};
  g.outputs["inked"] = {"inked", "image"};
  return g;
}

Expected<Results> run_graph(const Graph& g, const gbuffer::GBuffer& gb) {
  auto plan = compile(g);
  if (!plan) return plan.status();
  RunInputs in;
  in.gbuffers["frame"] = &gb;
  return run(*plan, in);
}

}  // namespace

void blend_exact_weights() {
  // Porter-Duff with weights 0 and 1 is exact in float: fg of alpha 0 (premultiplied: all 0)
  // over bg = bg; opaque fg over bg = fg; mix(a, b, 0) = a, mix(a, b, 1) = b; multiply with a
  // transparent b = a; colorize of coverage 0 = (0,0,0,0), of 1 = (rgb, 1).
  const int w = 7, h = 3;
  const PlaneF bg = rgba(w, h, -1, 1), clear = rgba(w, h, 0, 2), opaque = rgba(w, h, 1, 3), a = rgba(w, h, -1, 4);
  PlaneF out;
  ASSERT_TRUE(over(clear, bg, out).ok());
  EXPECT_EQ(out.data, bg.data);
  ASSERT_TRUE(over(opaque, bg, out).ok());
  EXPECT_EQ(out.data, opaque.data);
  ASSERT_TRUE(mix(a, bg, 0.f, out).ok());
  EXPECT_EQ(out.data, a.data);
  ASSERT_TRUE(mix(a, bg, 1.f, out).ok());
  EXPECT_EQ(out.data, bg.data);
  ASSERT_TRUE(multiply(a, clear, out).ok());
  EXPECT_EQ(out.data, a.data);
  const float rgb[3] = {0.25f, 0.5f, 2.f};
  PlaneF cov(w, h, 1, 0.f);
  cov.data[1] = 1.f;
  ASSERT_TRUE(colorize(cov, rgb, out).ok());
  for (size_t i = 0; i < cov.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(out.data[i * 4 + c], i == 1 ? (c < 3 ? rgb[c] : 1.f) : 0.f);
  // Mismatched sizes and factors outside [0, 1] are errors, not garbage.
  EXPECT_FALSE(over(rgba(2, 2, 1, 0), bg, out).ok());
  EXPECT_FALSE(mix(a, bg, 1.5f, out).ok());
  EXPECT_FALSE(mix(a, bg, kNaN, out).ok());
}

void graph_on_hard_gbuffer() {
  // Every output finite; masks in [0, 1]; the relit images have alpha 0 (all channels 0) exactly
  // on background pixels and alpha 1 on surface (relight.h); mix factor 1 returns the toon
  // product exactly.
  const gbuffer::GBuffer gb = hard_gbuffer();
  ASSERT_EQ(non_finite(gb), 0u);
  auto res = run_graph(hard_graph("cpu"), gb);
  ASSERT_TRUE(res.ok()) << res.status().message();
  for (const auto& [name, v] : res->outputs) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(v.plane);
    EXPECT_EQ(v.plane->width, gb.width);
    EXPECT_EQ(v.plane->height, gb.height);
    EXPECT_EQ(non_finite(*v.plane), 0u);
    if (v.type == ValueType::Mask) {
      for (float x : v.plane->data) ASSERT_TRUE(x >= 0.f && x <= 1.f) << x;
    }
  }
  for (const char* relit : {"cel", "gooch"}) {
    const PlaneF& p = *res->outputs.at(relit).plane;
    for (size_t i = 0; i < gb.valid.data.size(); ++i) {
      EXPECT_EQ(p.data[i * 4 + 3], gb.valid.data[i] ? 1.f : 0.f) << relit << " " << i;
      if (!gb.valid.data[i]) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p.data[i * 4 + c], 0.f) << relit << " " << i;
      }
    }
  }
  PlaneF toon;
  ASSERT_TRUE(multiply(*res->outputs.at("cel").plane, *res->outputs.at("gooch").plane, toon).ok());
  EXPECT_EQ(res->outputs.at("mixed").plane->data, toon.data);
}

#ifdef INKWELL_STABILITY_HAVE_GL
void ink_node_backends_agree() {
  // ink_lines backend=gl on the same graph: every ink output within kInkCoverageTol of the CPU's.
  const gbuffer::GBuffer gb = hard_gbuffer();
  auto cpu = run_graph(hard_graph("cpu"), gb);
  auto glr = run_graph(hard_graph("gl"), gb);
  ASSERT_TRUE(cpu.ok()) << cpu.status().message();
  ASSERT_TRUE(glr.ok()) << glr.status().message();
  for (const auto& [name, v] : cpu->outputs) {
    SCOPED_TRACE(name);
    const PlaneF& a = *v.plane;
    const PlaneF& b = *glr->outputs.at(name).plane;
    ASSERT_EQ(a.data.size(), b.data.size());
    double worst = 0;
    for (size_t i = 0; i < a.data.size(); ++i) worst = std::max(worst, std::abs(double(a.data[i]) - b.data[i]));
    EXPECT_LE(worst, kInkCoverageTol);
    EXPECT_EQ(non_finite(b), 0u);
  }
}
#endif

}  // namespace inkwell::stability
