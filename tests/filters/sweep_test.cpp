// Parameter sweeps with asserted properties: a stricter threshold never adds ink.
//   depth_threshold up -> silhouette and coverage shrink (pixel-wise subset);
//   crease_deg up      -> crease and coverage shrink, silhouette does not change.
// (crease alone is not monotone in depth_threshold: a pixel that stops being a
// silhouette may become a crease; coverage is.)
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <cmath>

#include "exr_test_read.h"
#include "filters_test_util.h"
#include "shared_data.h"

using inkwell::Mask;
using inkwell::PlaneF;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;

namespace {

const std::vector<float> kDepthThresholds = {0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.3f, 1.f, 5.f};
const std::vector<float> kCreaseDegs = {5.f, 15.f, 30.f, 45.f, 60.f, 90.f, 120.f, 170.f};

// Number of pixels where `later` has ink and `earlier` has none (must be 0).
size_t added_pixels(const PlaneF& earlier, const PlaneF& later) {
  size_t n = 0;
  for (size_t i = 0; i < later.data.size(); ++i) n += later.data[i] > 0 && earlier.data[i] == 0;
  return n;
}

void sweep(const inkwell::gbuffer::GBuffer& gb, const std::string& name) {
  InkMasks previous;
  for (size_t k = 0; k < kDepthThresholds.size(); ++k) {
    InkParams p;
    p.depth_threshold = kDepthThresholds[k];
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
    ASSERT_TRUE(inkwell::test::is_binary(m.coverage));
    if (k > 0) {
      EXPECT_EQ(added_pixels(previous.silhouette, m.silhouette), 0u) << name << " depth_threshold " << p.depth_threshold;
      EXPECT_EQ(added_pixels(previous.coverage, m.coverage), 0u) << name << " depth_threshold " << p.depth_threshold;
    }
    std::printf("[sweep] %s depth_threshold %g: %zu silhouette, %zu crease\n", name.c_str(), p.depth_threshold,
                inkwell::test::count_ones(m.silhouette), inkwell::test::count_ones(m.crease));
    previous = std::move(m);
  }
  for (size_t k = 0; k < kCreaseDegs.size(); ++k) {
    InkParams p;
    p.crease_deg = kCreaseDegs[k];
    InkMasks m;
    ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
    if (k > 0) {
      EXPECT_EQ(added_pixels(previous.crease, m.crease), 0u) << name << " crease_deg " << p.crease_deg;
      EXPECT_EQ(added_pixels(previous.coverage, m.coverage), 0u) << name << " crease_deg " << p.crease_deg;
      EXPECT_EQ(previous.silhouette.data, m.silhouette.data) << name << " crease_deg " << p.crease_deg;
    }
    std::printf("[sweep] %s crease_deg %g: %zu silhouette, %zu crease\n", name.c_str(), p.crease_deg,
                inkwell::test::count_ones(m.silhouette), inkwell::test::count_ones(m.crease));
    previous = std::move(m);
  }
}

// Two spheres (one in front of the other) over a tilted floor, some background:
// depth jumps of every size, smoothly turning normals, a background boundary.
inkwell::gbuffer::GBuffer synthetic_scene() {
  const int w = 160, h = 120;
  PlaneF depth(w, h, 1, 1e10f), normal(w, h, 3, 0.f);
  Mask valid(w, h, 1, 0);
  struct Sphere {
    double cx, cy, r, z;
  };
  const Sphere spheres[] = {{60, 60, 35, 10}, {100, 70, 30, 12}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double best = 1e30, nx = 0, ny = 0, nz = 0;
      if (y > 30) best = 5 + 200.0 / (y - 30), nz = 1;  // floor receding to the top
      for (const Sphere& s : spheres) {
        const double dx = (x - s.cx) / s.r, dy = (y - s.cy) / s.r, q = 1 - dx * dx - dy * dy;
        if (q <= 0) continue;
        const double z = s.z - s.r * 0.05 * std::sqrt(q);
        if (z < best) best = z, nx = dx, ny = -dy, nz = std::sqrt(q);
      }
      if (best >= 1e29) continue;
      depth.at(x, y) = static_cast<float>(best);
      valid.at(x, y) = 1;
      normal.at(x, y, 0) = static_cast<float>(nx);
      normal.at(x, y, 1) = static_cast<float>(ny);
      normal.at(x, y, 2) = static_cast<float>(nz);
    }
  return inkwell::test::make_gbuffer(w, h, depth, normal, valid);
}

}  // namespace

TEST(InkSweep, StricterThresholdsNeverAddInkOnASyntheticScene) { sweep(synthetic_scene(), "synthetic"); }

TEST(InkSweep, StricterThresholdsNeverAddInkOnSuzanneTrio) {
  INKWELL_REQUIRE_SHARED(path, "scenes/suzanne_trio/gbuffer.exr");
  inkwell::gbuffer::GBuffer gb;
  std::string error;
  ASSERT_TRUE(inkwell::test::read_blender_gbuffer(path, gb, error)) << error;
  sweep(gb, "suzanne_trio");
}

TEST(InkSweep, StricterThresholdsNeverAddInkOnMechanical) {
  INKWELL_REQUIRE_SHARED(path, "scenes/mechanical/gbuffer.exr");
  inkwell::gbuffer::GBuffer gb;
  std::string error;
  ASSERT_TRUE(inkwell::test::read_blender_gbuffer(path, gb, error)) << error;
  sweep(gb, "mechanical");
}
