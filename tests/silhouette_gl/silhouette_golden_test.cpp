// Golden: every public scene (../shared/data/scenes/*/scene.json with freestyle.png) through each
// method, scored against Blender Freestyle with filters::score_lines (ink_score.py's F1, 2 px).
// Every method is scored on lines + creases + materials (what Freestyle draws by default); only
// explicit_edges and image_space draw creases and materials. Floors: see kMeasured.
#include <inkwell/filters/line_score.h>
#include <inkwell/gbuffer/image_read.h>
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <inkwell/test/shared_data.h>
#include "sil_test_util.h"

namespace gl = inkwell::gl;
namespace scene = inkwell::scene;
using M = gl::SilhouetteMethod;

namespace {

constexpr M kMethods[] = {M::SurfaceAngle, M::BackfaceBias, M::Shell,
                          M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges};

// F1 per scene, in kMethods' order, measured on llvmpipe (LLVM 15.0.6, Mesa 22.3.6) with the
// default params (width 2 px); softpipe (Mesa 22.3.6) measured every entry within 0.001 of
// these. A floor sits kMargin under each: another rasteriser moves a few pixels, while a lost
// line type (explicit_edges on mechanical without its material boundaries: 0.858) or a broken
// facing, depth test or y flip drops F1 by more. The lows are the methods' own flaws, not bugs:
// surface_angle inks bands of varying width and whole grazing faces (open 0.085);
// backface_bias, shell and edge_expansion ink every visible inner back face of an uncapped
// cylinder (open 0.36) and draw no creases (mechanical 0.64-0.67).
struct Measured {
  const char* scene;
  double f1[std::size(kMethods)];
};
constexpr Measured kMeasured[] = {
    {"bunny", {0.304, 0.968, 0.977, 0.973, 0.976, 0.999}},
    {"far", {0.724, 0.914, 0.933, 0.935, 0.969, 0.982}},
    {"mechanical", {0.142, 0.654, 0.673, 0.641, 1.000, 1.000}},
    {"open", {0.085, 0.364, 0.363, 0.362, 0.998, 0.999}},
    {"suzanne_trio", {0.448, 0.910, 0.895, 0.895, 0.979, 0.988}},
    {"suzanne_trio_1080p", {0.405, 0.892, 0.898, 0.900, 0.971, 0.990}},
};
constexpr double kMargin = 0.03;

// The scene's floors, or nullptr for a scene nobody measured (the test then fails naming it).
const Measured* measured(const std::string& scene) {
  for (const Measured& m : kMeasured)
    if (scene == m.scene) return &m;
  return nullptr;
}

double score(const inkwell::PlaneF& ink, const inkwell::PlaneF& ref) {
  inkwell::filters::LineScore sc;
  EXPECT_TRUE(inkwell::filters::score_lines(ink, ref, sc).ok());
  return sc.f1;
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
    const std::string name = std::filesystem::path(d).filename().string();
    const Measured* floors = measured(name);
    EXPECT_NE(floors, nullptr) << name << ": no measured F1 in kMeasured";
    auto s = scene::load_scene(d + "/scene.json");
    ASSERT_TRUE(s.ok()) << s.status().message();
    ASSERT_TRUE(s->camera.has_value()) << d;
    auto ref = inkwell::gbuffer::read_line_image(d + "/freestyle.png");
    ASSERT_TRUE(ref.ok()) << ref.status().message();
    for (size_t k = 0; k < std::size(kMethods); ++k) {
      gl::SilhouetteParams p;
      p.method = kMethods[k];
      gl::SilhouetteResult r;
      const inkwell::Status st = gl::render_silhouettes(*ctx, *s, *s->camera, p, r);
      ASSERT_TRUE(st.ok()) << st.message();
      inkwell::filters::LineScore sc;
      ASSERT_TRUE(inkwell::filters::score_lines(inkwell::test::all_ink(r), *ref, sc).ok());
      std::printf("[golden] %-20s %-15s F1 %.3f  P %.3f  R %.3f\n", name.c_str(), gl::to_string(p.method), sc.f1,
                  sc.precision, sc.recall);
      if (floors) {
        EXPECT_GE(sc.f1, floors->f1[k] - kMargin) << name << " " << gl::to_string(p.method);
      }
    }
  }
}

// The material boundaries alone against Freestyle's Material Boundary line set, on the one scene
// that has any (mechanical's painted panel; the other scenes' freestyle_material.png is empty).
// Measured on llvmpipe (LLVM 15.0.6, Mesa 22.3.6): explicit_edges 0.920, image_space 0.919.
TEST(SilhouetteGolden, MechanicalMaterialsVsFreestyleMaterial) {
  INKWELL_REQUIRE_SHARED(root, "scenes");
  const std::string d = root + "/mechanical";
  auto s = scene::load_scene(d + "/scene.json");
  auto ref = inkwell::gbuffer::read_line_image(d + "/freestyle_material.png");
  ASSERT_TRUE(s.ok() && ref.ok() && s->camera.has_value()) << d;
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  for (const auto& [m, floor] : {std::pair{M::ExplicitEdges, 0.89}, std::pair{M::ImageSpace, 0.89}}) {
    gl::SilhouetteParams p;
    p.method = m;
    gl::SilhouetteResult r;
    ASSERT_TRUE(gl::render_silhouettes(*ctx, *s, *s->camera, p, r).ok());
    const double f1 = score(r.materials, *ref);
    std::printf("[materials] mechanical %-15s F1 %.3f  ink %zu px\n", gl::to_string(m), f1,
                inkwell::test::inked(r.materials));
    EXPECT_GE(f1, floor) << gl::to_string(m);
    p.materials = false;
    ASSERT_TRUE(gl::render_silhouettes(*ctx, *s, *s->camera, p, r).ok());
    EXPECT_EQ(inkwell::test::inked(r.materials), 0u) << gl::to_string(m) << " with materials off";
  }
}

// Back-face biasing by the back face's slope only (front_offset_factor 0) and by the front
// face's slope as well, on every public scene: printed (the measurement behind the default),
// asserting only that the default's mean F1 is no worse than the other choices'.
TEST(SilhouetteGolden, BackfaceFrontSlopeSweep) {
  INKWELL_REQUIRE_SHARED(root, "scenes");
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const float factors[] = {0.f, 1.f, 2.f, 4.f};
  double mean[std::size(factors)] = {};
  for (const Measured& sc : kMeasured) {
    const std::string d = root + "/" + sc.scene;
    auto s = scene::load_scene(d + "/scene.json");
    auto ref = inkwell::gbuffer::read_line_image(d + "/freestyle.png");
    ASSERT_TRUE(s.ok() && ref.ok() && s->camera.has_value()) << d;
    for (size_t k = 0; k < std::size(factors); ++k) {
      gl::SilhouetteParams p;
      p.method = M::BackfaceBias;
      p.front_offset_factor = factors[k];
      gl::SilhouetteResult r;
      ASSERT_TRUE(gl::render_silhouettes(*ctx, *s, *s->camera, p, r).ok());
      const double f1 = score(inkwell::test::all_ink(r), *ref);
      std::printf("[front] %-20s front_offset_factor %-3g F1 %.3f  ink %zu px\n", sc.scene, factors[k], f1,
                  inkwell::test::inked(r.lines));
      mean[k] += f1 / std::size(kMeasured);
    }
  }
  for (size_t k = 0; k < std::size(factors); ++k) {
    std::printf("[front] mean front_offset_factor %-3g F1 %.3f\n", factors[k], mean[k]);
    if (factors[k] != gl::SilhouetteParams{}.front_offset_factor) continue;
    for (double other : mean) EXPECT_GE(mean[k], other - 0.005);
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
        const inkwell::PlaneF ink = inkwell::test::all_ink(r);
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
