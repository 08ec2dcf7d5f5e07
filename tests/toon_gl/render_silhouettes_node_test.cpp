// The render_silhouettes node: the geometric (and surface-angle, image-space) lines of a mesh
// scene as a graph source, selected by `method`, composited over the toon pass; its masks equal
// gl::render_silhouettes' for the same scene and camera; bad methods are named.
#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/evaluate.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <inkwell/test/cli_run.h>
#include <inkwell/test/scratch_dir.h>
#include <inkwell/test/shared_data.h>

namespace compositor = inkwell::compositor;
namespace gl = inkwell::gl;

namespace {

std::string sample(const std::string& relative) { return inkwell::test::source_dir() + "/" + relative; }

inkwell::Expected<compositor::Results> run_sample(const std::vector<std::string>& sets,
                                                       const std::vector<std::string>& outputs) {
  compositor::CompositeRequest r;
  r.input = sample("samples/scenes/trio.json");
  r.graph_file = sample("samples/graphs/gooch_lines_scene.json");
  r.sets = sets;
  auto g = compositor::request_graph(r);
  if (!g) return g.status();
  auto plan = compositor::compile(*g, outputs);
  if (!plan) return plan.status();
  return compositor::run(*plan, {});
}

// The Gooch convention in the composited image: silhouette pixels black, crease pixels white.
TEST(RenderSilhouettesNode, GoochSampleHasBlackSilhouettesAndWhiteCreases) {
  auto res = run_sample({"gooch.width=480", "gooch.height=270", "lines.width=480", "lines.height=270"},
                        {"image", "lines", "creases"});
  ASSERT_TRUE(res.ok()) << res.status().message();
  const inkwell::PlaneF& img = *res->outputs.at("image").plane;
  const inkwell::PlaneF& lines = *res->outputs.at("lines").plane;
  const inkwell::PlaneF& creases = *res->outputs.at("creases").plane;
  ASSERT_EQ(img.width, 480);
  size_t sil = 0, crease = 0, both = 0, nonfinite = 0;
  for (size_t i = 0; i < img.pixel_count(); ++i) {
    for (int c = 0; c < 4; ++c) nonfinite += !std::isfinite(img.data[i * 4 + c]);
    if (lines.data[i] == 1.f) {
      ++sil;
      EXPECT_EQ(img.data[i * 4], 0.f);
      EXPECT_EQ(img.data[i * 4 + 3], 1.f);
    }
    if (creases.data[i] == 1.f) {
      ++crease;
      EXPECT_EQ(img.data[i * 4], 1.f);
    }
    both += lines.data[i] > 0 && creases.data[i] > 0;
  }
  EXPECT_EQ(nonfinite, 0u);
  EXPECT_GT(sil, 500u);     // the outlines of Suzanne and the bunny at 480x270
  EXPECT_GT(crease, 20u);   // Suzanne's eyes and ears have edges sharper than 60 deg
  EXPECT_EQ(both, 0u);      // an edge that is both is a silhouette
}

// The node adds nothing to the pass: its masks are the library call's, bit for bit.
TEST(RenderSilhouettesNode, MasksEqualTheLibraryCallForEveryMethod) {
  auto loaded = inkwell::scene::load_scene(sample("samples/scenes/trio.json"));
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ASSERT_TRUE(loaded->camera.has_value());
  const inkwell::gbuffer::Camera cam = inkwell::gbuffer::resized(*loaded->camera, 320, 180);
  auto ctx = gl::create_offscreen_context();
  ASSERT_TRUE(ctx.ok()) << ctx.status().message();
  for (const char* m : {"surface_angle", "backface_bias", "shell", "edge_expansion", "image_space", "explicit_edges"}) {
    auto res = run_sample({"lines.width=320", "lines.height=180", std::string("lines.method=") + m},
                          {"lines", "creases", "materials"});
    ASSERT_TRUE(res.ok()) << m << ": " << res.status().message();
    gl::SilhouetteParams p;
    ASSERT_TRUE(gl::parse_silhouette_method(m, p.method).ok());
    gl::SilhouetteResult direct;
    ASSERT_TRUE(gl::render_silhouettes(**ctx, *loaded, cam, p, direct).ok()) << m;
    EXPECT_EQ(res->outputs.at("lines").plane->data, direct.lines.data) << m;
    EXPECT_EQ(res->outputs.at("creases").plane->data, direct.creases.data) << m;
    EXPECT_EQ(res->outputs.at("materials").plane->data, direct.materials.data) << m;
  }
}

// mechanical's painted panel (steel and paint on one mesh, coplanar): its boundary comes out
// in `materials` and in the image in material_color; `materials=false` takes it out of both.
TEST(RenderSilhouettesNode, MaterialBoundariesHaveTheirOwnOutputAndColour) {
  INKWELL_REQUIRE_SHARED(scene_file, "scenes/mechanical/scene.json");
  inkwell::test::ScratchDir dir;
  const std::string graph = dir.write("g.json", R"({
      "nodes": {"lines": {"type": "render_silhouettes", "params": {"width": 480, "height": 270}}},
      "outputs": {"image": "lines.image", "coverage": "lines.coverage", "lines": "lines.lines",
                  "creases": "lines.creases", "materials": "lines.materials"}})");
  const std::vector<double> colour = {0.25, 0.5, 0.75};
  for (const bool on : {true, false}) {
    compositor::CompositeRequest r;
    r.input = scene_file;
    r.graph_file = graph;
    r.sets = {"lines.material_color=0.25,0.5,0.75", std::string("lines.materials=") + (on ? "true" : "false")};
    auto g = compositor::request_graph(r);
    ASSERT_TRUE(g.ok()) << g.status().message();
    auto plan = compositor::compile(*g, {});
    ASSERT_TRUE(plan.ok()) << plan.status().message();
    auto res = compositor::run(*plan, {});
    ASSERT_TRUE(res.ok()) << res.status().message();
    const auto& out = res->outputs;
    const inkwell::PlaneF &img = *out.at("image").plane, &cov = *out.at("coverage").plane;
    const inkwell::PlaneF &lines = *out.at("lines").plane, &creases = *out.at("creases").plane,
                          &mats = *out.at("materials").plane;
    size_t material_px = 0, coloured_px = 0;
    for (size_t i = 0; i < img.pixel_count(); ++i) {
      const float l = lines.data[i], c = creases.data[i], m = mats.data[i];
      EXPECT_EQ(cov.data[i], l + c + m);
      EXPECT_LE(l + c + m, 1.f);
      bool coloured = img.data[i * 4 + 3] == 1.f;
      for (int k = 0; k < 3; ++k) coloured = coloured && img.data[i * 4 + k] == static_cast<float>(colour[k]);
      coloured_px += coloured;
      if (m == 1.f) {
        ++material_px;
        EXPECT_TRUE(coloured) << "pixel " << i;
      }
    }
    if (on) {
      EXPECT_GT(material_px, 200u);  // the panel's outline at 480x270
      EXPECT_EQ(coloured_px, material_px);
    } else {
      EXPECT_EQ(material_px, 0u);
      EXPECT_EQ(coloured_px, 0u);
    }
  }
}

TEST(RenderSilhouettesNode, UnknownMethodIsNamedWithTheChoices) {
  auto res = run_sample({"lines.method=outline"}, {"lines"});
  ASSERT_FALSE(res.ok());
  EXPECT_NE(res.status().message().find("method"), std::string::npos) << res.status().message();
  EXPECT_NE(res.status().message().find("edge_expansion"), std::string::npos) << res.status().message();
}

// Only what the outputs need runs: asking for the Gooch image alone draws no lines.
TEST(RenderSilhouettesNode, NotRunWhenNoRequestedOutputNeedsIt) {
  inkwell::test::ScratchDir dir;
  const auto r = inkwell::test::run_cli("composite '" + sample("samples/scenes/trio.json") + "' --graph '" +
                                            sample("samples/graphs/gooch_lines_scene.json") +
                                            "' -o g.png --output gooch --set gooch.width=160 --set gooch.height=90 "
                                            "--trace",
                                        dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("g.png")));
  EXPECT_EQ(r.err.find("render_silhouettes:"), std::string::npos) << r.err;
}

// `inkwell render SCENE --graph G`: the scene file goes to every scene node of the graph.
TEST(RenderSilhouettesNode, RenderVerbFeedsTheSceneToBothSourceNodes) {
  inkwell::test::ScratchDir dir;
  std::filesystem::copy_file(sample("samples/graphs/gooch_lines_scene.json"), dir.file("g.json"));
  const auto r = inkwell::test::run_cli(
      "render '" + sample("samples/scenes/trio.json") + "' --graph g.json -o out.png --trace " +
          "--set gooch.width=160 --set gooch.height=90 --set lines.width=160 --set lines.height=90",
      dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out.png")));
  EXPECT_NE(r.err.find("render_silhouettes: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("render_toon: "), std::string::npos) << r.err;
}

}  // namespace
