// Parameter sweeps with asserted properties (STYLE.md §7 "sweep"), per kernel and per format:
//   depth_rel up  -> silhouette lines shrink (pixel-wise subset): the test is -D2/(1/z) > depth_rel;
//   crease_deg up -> crease lines shrink: A.B < cos(t)|A||B| and cos falls with t; the silhouette
//                    (higher priority) is the same set at every crease_deg, so what it removes is too;
//   width_px up   -> coverage grows pixel-wise: clamp(w/2 + 1/2 - d, 0, 1) grows with w.
// (crease is not monotone in depth_rel: a pixel that stops being a silhouette may become a crease.)
// On the 960x540 public scenes (skipped without ../shared) and a synthetic scene; a few values each
// to stay well under 20 s on 2 cores.
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include <inkwell/test/filters_test_util.h>
#include <inkwell/test/ink_scene_read.h>

using inkwell::PlaneF;
using inkwell::filters::EdgeType;
using inkwell::filters::GBufferFormat;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::filters::KernelKind;
using inkwell::test::added_pixels;
using inkwell::test::count_ones;
using inkwell::test::ink_only;
using inkwell::test::lines_of;

namespace {

const std::vector<float> kDepthRels = {0.004f, 0.01f, 0.05f};
const std::vector<float> kCreaseDegs = {30.f, 60.f, 100.f};
const std::vector<float> kWidths = {1.f, 2.f, 3.f, 4.f};

InkMasks detect(const inkwell::gbuffer::GBuffer& gb, const InkParams& p) {
  InkMasks m;
  const auto s = inkwell::filters::detect_ink(gb, m, p);
  EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(inkwell::test::check_masks(m, gb.width, gb.height), "");
  return m;
}

void sweep(const inkwell::gbuffer::GBuffer& gb, const std::string& name) {
  for (KernelKind kind : inkwell::test::all_kinds())
    for (GBufferFormat format : {GBufferFormat::Float32, GBufferFormat::Rgba16}) {
      const std::string what = name + " " + inkwell::filters::to_string(kind) + " " + inkwell::filters::to_string(format);
      SCOPED_TRACE(what);
      InkParams base = ink_only({EdgeType::Silhouette, EdgeType::Crease});
      base.kernel = kind;
      base.format = format;
      PlaneF previous;
      for (float rel : kDepthRels) {
        InkParams p = base;
        p.depth_rel = rel;
        p.crease = false;
        const InkMasks m = detect(gb, p);
        const PlaneF& sil = lines_of(m, EdgeType::Silhouette);
        if (!previous.empty()) {
          EXPECT_EQ(added_pixels(previous, sil), 0u) << "depth_rel " << rel;
        }
        std::printf("[sweep] %s depth_rel %g: %zu silhouette\n", what.c_str(), rel, count_ones(sil));
        previous = sil;
      }
      previous = {};
      PlaneF silhouette;
      for (float deg : kCreaseDegs) {
        InkParams p = base;
        p.crease_deg = deg;
        const InkMasks m = detect(gb, p);
        const PlaneF& crease = lines_of(m, EdgeType::Crease);
        if (!previous.empty()) {
          EXPECT_EQ(added_pixels(previous, crease), 0u) << "crease_deg " << deg;
          EXPECT_EQ(silhouette.data, lines_of(m, EdgeType::Silhouette).data) << "crease_deg " << deg;
        }
        std::printf("[sweep] %s crease_deg %g: %zu crease\n", what.c_str(), deg, count_ones(crease));
        previous = crease;
        silhouette = lines_of(m, EdgeType::Silhouette);
      }
    }
  // Width: once per scene (the stroke does not depend on kernel or format).
  PlaneF previous;
  for (float w : kWidths) {
    InkParams p = ink_only({EdgeType::Silhouette, EdgeType::Crease, EdgeType::Material, EdgeType::Object});
    p.width_px = w;
    const InkMasks m = detect(gb, p);
    if (!previous.empty()) {
      size_t lower = 0;
      for (size_t i = 0; i < m.coverage.data.size(); ++i) lower += m.coverage.data[i] < previous.data[i];
      EXPECT_EQ(lower, 0u) << name << " width " << w;
    }
    previous = m.coverage;
  }
}

void sweep_scene(const std::string& scene) {
  const std::string relative = "scenes/" + scene + "/gbuffer.exr";
  INKWELL_REQUIRE_SHARED(path, relative);
  inkwell::gbuffer::GBuffer gb;
  const std::string error = inkwell::test::read_scene_with_ids(path, gb);
  ASSERT_EQ(error, "");
  sweep(gb, scene);
}

}  // namespace

TEST(InkSweep, StricterThresholdsNeverAddInkOnASyntheticScene) { sweep(inkwell::test::smooth_scene(), "synthetic"); }
TEST(InkSweep, StricterThresholdsNeverAddInkOnSuzanneTrio) { sweep_scene("suzanne_trio"); }
TEST(InkSweep, StricterThresholdsNeverAddInkOnMechanical) { sweep_scene("mechanical"); }
TEST(InkSweep, StricterThresholdsNeverAddInkOnOpen) { sweep_scene("open"); }
