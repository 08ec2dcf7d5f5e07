// Golden: every public scene (../shared/data/scenes/*/scene.json with freestyle.png) through each
// method, scored against Blender Freestyle with filters::score_lines (ink_score.py's F1, 2 px).
// Every method is scored on lines + creases (what Freestyle draws by default); only
// explicit_edges and image_space draw creases. Floors: see floor_of.
#include <inkwell/filters/line_score.h>
#include <inkwell/gbuffer/image_read.h>
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <inkwell/test/shared_data.h>
#include "sil_test_util.h"

namespace gl = inkwell::gl;
namespace scene = inkwell::scene;
using M = gl::SilhouetteMethod;

namespace {

// Loose floor on every scene's F1, per method. Measured on llvmpipe (Mesa 22.3, width 2 px):
// explicit_edges 0.86 (mechanical: Freestyle also draws material boundaries and the chamfers'
// 135 deg edges, which are no creases at 60 deg) to 0.999; image_space 0.969-1.000;
// backface_bias 0.28, shell and edge_expansion 0.36 on `open` (the methods ink every visible
// inner back face of an uncapped cylinder: their known flaw), 0.64-0.98 elsewhere;
// surface_angle 0.085 (open) to 0.72 (far): it inks bands of varying width and whole grazing
// faces, the lecture's warning. The floors sit under the lowest so that another driver's
// rasterisation does not trip them, while a broken facing test, depth test or y flip (F1 near
// 0) does; surface_angle's 0.04 only catches "no ink at all" or ink in the wrong place.
double floor_of(M m) {
  switch (m) {
    case M::ExplicitEdges: return 0.75;
    case M::ImageSpace: return 0.85;
    case M::SurfaceAngle: return 0.04;
    default: return 0.18;
  }
}

}  // namespace

TEST(SilhouetteGolden, PublicScenesVsFreestyle) {
  INKWELL_REQUIRE_SHARED(root, "scenes");
  std::vector<std::string> dirs;
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (std::filesystem::exists(e.path() / "scene.json") && std::filesystem::exists(e.path() / "freestyle.png"))
      dirs.push_back(e.path().string());
  std::sort(dirs.begin(), dirs.end());
  ASSERT_FALSE(dirs.empty());
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  for (const std::string& d : dirs) {
    auto s = scene::load_scene(d + "/scene.json");
    ASSERT_TRUE(s.ok()) << s.status().message();
    ASSERT_TRUE(s->camera.has_value()) << d;
    auto ref = inkwell::gbuffer::read_line_image(d + "/freestyle.png");
    ASSERT_TRUE(ref.ok()) << ref.status().message();
    for (M m : {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges}) {
      gl::SilhouetteParams p;
      p.method = m;
      gl::SilhouetteResult r;
      const inkwell::Status st = gl::render_silhouettes(*ctx, *s, *s->camera, p, r);
      ASSERT_TRUE(st.ok()) << st.message();
      inkwell::PlaneF ink = r.lines;
      for (size_t i = 0; i < ink.data.size(); ++i) ink.data[i] = std::max(ink.data[i], r.creases.data[i]);
      inkwell::filters::LineScore sc;
      ASSERT_TRUE(inkwell::filters::score_lines(ink, *ref, sc).ok());
      const std::string name = std::filesystem::path(d).filename().string();
      std::printf("[golden] %-20s %-15s F1 %.3f  P %.3f  R %.3f\n", name.c_str(), gl::to_string(m), sc.f1,
                  sc.precision, sc.recall);
      EXPECT_GE(sc.f1, floor_of(m)) << name << " " << gl::to_string(m);
    }
  }
}

// Sweep of the explicit edges' depth bias on suzanne_trio and mechanical: printed (the report's
// measurement of the bias), asserting only that the default is no worse than no bias at all.
TEST(SilhouetteGolden, LineDepthBiasSweep) {
  INKWELL_REQUIRE_SHARED(root, "scenes");
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  for (const char* name : {"suzanne_trio", "mechanical"}) {
    const std::string d = root + "/" + name;
    auto s = scene::load_scene(d + "/scene.json");
    auto ref = inkwell::gbuffer::read_line_image(d + "/freestyle.png");
    ASSERT_TRUE(s.ok() && ref.ok() && s->camera.has_value()) << d;
    double f1_none = 0, f1_default = 0;
    for (float bias : {0.f, 1e-4f, 1e-3f, 1e-2f, 5e-2f}) {
      for (float width : {2.f}) {
        gl::SilhouetteParams p;
        p.line_depth_bias = bias;
        p.width_px = width;
        gl::SilhouetteResult r;
        ASSERT_TRUE(gl::render_silhouettes(*ctx, *s, *s->camera, p, r).ok());
        inkwell::PlaneF ink = r.lines;
        for (size_t i = 0; i < ink.data.size(); ++i) ink.data[i] = std::max(ink.data[i], r.creases.data[i]);
        inkwell::filters::LineScore sc;
        ASSERT_TRUE(inkwell::filters::score_lines(ink, *ref, sc).ok());
        std::printf("[bias] %-14s bias %-7g F1 %.3f  P %.3f  R %.3f  ink %zu px\n", name, bias, sc.f1, sc.precision,
                    sc.recall, inkwell::test::inked(ink));
        if (bias == 0.f) f1_none = sc.f1;
        if (bias == gl::SilhouetteParams{}.line_depth_bias) f1_default = sc.f1;
      }
    }
    EXPECT_GE(f1_default, f1_none - 0.01) << name;
  }
}
