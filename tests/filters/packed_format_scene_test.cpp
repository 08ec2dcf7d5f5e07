// Packed G-buffer formats on real Blender G-buffers (../shared/data/scenes): the
// measured round-trip errors meet the bounds derived in packed_format_test_util.h
// and are printed (and recorded as test properties) for the report. Skipped
// without shared data (a failure under CI=true).
#include <inkwell/filters/packed_format.h>

#include <inkwell/test/exr_test_read.h>
#include "packed_format_test_util.h"
#include <inkwell/test/shared_data.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace inkwell::test {
namespace {

using filters::GBufferFormat;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  return v[mid];
}

struct Measured {
  double normal_raw_max = 0;     // max |n' - clamp(n)|, raw decode, valid pixels
  double normal_unit_max = 0;    // max |n' - n/|n||, renormalised, pixels with ||n| - 1| <= 1e-5
  double normal_unit_bound = 0;  // the largest per-pixel bound among those pixels
  size_t unit_pixels = 0, valid_pixels = 0;
  double depth_rel_median = 0, depth_rel_max = 0, depth_bound_median = 0;
  double worst_depth_ratio = 0;  // max over valid pixels of error / per-pixel bound
};

Measured measure(const gbuffer::GBuffer& gb, GBufferFormat f, double near_d, double far_d) {
  const double N = max_code(f), h = 1 / N;
  Measured m;
  gbuffer::GBuffer raw, unit;
  filters::UnpackParams no_renorm;
  no_renorm.renormalize = false;
  EXPECT_TRUE(filters::quantize_through(gb, f, raw, {}, no_renorm).ok());
  EXPECT_TRUE(filters::quantize_through(gb, f, unit).ok());
  const PlaneF& n = *gb.find(gbuffer::kNormal);
  const PlaneF& z = *gb.find(gbuffer::kDepth);
  const PlaneF& n_raw = *raw.find(gbuffer::kNormal);
  const PlaneF& n_unit = *unit.find(gbuffer::kNormal);
  const PlaneF& z_out = *raw.find(gbuffer::kDepth);
  std::vector<double> rel, bounds;
  for (size_t p = 0; p < z.pixel_count(); ++p) {
    if (!gb.valid.data[p]) continue;
    double len2 = 0;
    for (size_t c = 0; c < 3; ++c) {
      const double v = n.data[p * 3 + c];
      m.normal_raw_max = std::max(m.normal_raw_max, std::abs(n_raw.data[p * 3 + c] - std::clamp(v, -1.0, 1.0)));
      len2 += v * v;
    }
    const double len = std::sqrt(len2);
    if (std::abs(len - 1) <= 1e-5) {
      ++m.unit_pixels;
      const double bound = renormalised_bound(h + std::abs(len - 1)) + kFloatSlack;
      for (size_t c = 0; c < 3; ++c) {
        const double err = std::abs(n_unit.data[p * 3 + c] - n.data[p * 3 + c] / len);
        m.normal_unit_max = std::max(m.normal_unit_max, err);
      }
      m.normal_unit_bound = std::max(m.normal_unit_bound, bound);
      EXPECT_LE(m.normal_unit_max, m.normal_unit_bound);
    }
    ++m.valid_pixels;
    const double e = std::abs(z_out.data[p] - double(z.data[p])) / z.data[p];
    const double b = depth_bound(z.data[p], near_d, far_d, N) * (1 + 1e-9) + kFloatSlack;
    rel.push_back(e);
    bounds.push_back(b);
    m.depth_rel_max = std::max(m.depth_rel_max, e);
    m.worst_depth_ratio = std::max(m.worst_depth_ratio, e / b);
  }
  m.depth_rel_median = median(rel);
  m.depth_bound_median = median(bounds);
  return m;
}

void check_scene(const std::string& scene) {
  INKWELL_REQUIRE_SHARED(path, "scenes/" + scene + "/gbuffer.exr");
  gbuffer::GBuffer gb;
  std::string error;
  ASSERT_TRUE(read_blender_gbuffer(path, gb, error)) << error;
  double near_d = 0, far_d = 0;
  bool any = false;
  for (size_t p = 0; p < gb.valid.data.size(); ++p) {
    if (!gb.valid.data[p]) continue;
    const double z = gb.find(gbuffer::kDepth)->data[p];
    near_d = any ? std::min(near_d, z) : z;
    far_d = any ? std::max(far_d, z) : z;
    any = true;
  }
  ASSERT_TRUE(any);
  for (GBufferFormat f : rgba_formats()) {
    const std::string tag = scene + "_" + filters::to_string(f);
    filters::PackedGBuffer packed;
    ASSERT_TRUE(filters::pack_gbuffer(gb, f, packed).ok());
    EXPECT_EQ(packed.range.near_depth, static_cast<float>(near_d));
    EXPECT_EQ(packed.range.far_depth, static_cast<float>(far_d));
    EXPECT_EQ(packed.valid.data, gb.valid.data);

    const double N = max_code(f);
    const Measured m = measure(gb, f, near_d, far_d);
    EXPECT_LE(m.normal_raw_max, 1 / N + kFloatSlack) << tag;
    EXPECT_LE(m.worst_depth_ratio, 1.0) << tag << ": a depth error exceeds its per-pixel bound";
    EXPECT_LE(m.depth_rel_median, m.depth_bound_median) << tag;
    EXPECT_LE(m.depth_rel_max, global_depth_bound(near_d, far_d, N) + kFloatSlack) << tag;

    std::cout << "[packed] " << tag << ": range " << near_d << ".." << far_d << "; normal max err raw "
              << m.normal_raw_max << " (bound " << 1 / N << "), renormalised (" << m.unit_pixels << " of " << m.valid_pixels
              << " valid pixels are unit length) " << m.normal_unit_max
              << " (bound " << m.normal_unit_bound << "); depth rel err median " << m.depth_rel_median
              << " max " << m.depth_rel_max << " (bound at far " << global_depth_bound(near_d, far_d, N)
              << ", median of per-pixel bounds " << m.depth_bound_median << ")\n";
    ::testing::Test::RecordProperty(tag + "_normal_raw_max", std::to_string(m.normal_raw_max));
    ::testing::Test::RecordProperty(tag + "_normal_unit_max", std::to_string(m.normal_unit_max));
    ::testing::Test::RecordProperty(tag + "_depth_rel_median", std::to_string(m.depth_rel_median));
    ::testing::Test::RecordProperty(tag + "_depth_rel_max", std::to_string(m.depth_rel_max));
  }
}

TEST(PackedFormatScene, BunnyRoundTripMeetsDerivedBounds) { check_scene("bunny"); }

// 98 % background and a 30:1 depth range: a 1/z code's weak case, where the log code holds.
TEST(PackedFormatScene, FarRoundTripMeetsDerivedBounds) { check_scene("far"); }

}  // namespace
}  // namespace inkwell::test
