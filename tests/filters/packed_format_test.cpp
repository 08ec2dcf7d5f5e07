// Packed G-buffer formats (packed_format.h): names, float32 identity, and the
// normal and depth codecs against the bounds of packed_format_test_util.h.
#include <inkwell/filters/ink.h>
#include <inkwell/filters/packed_format.h>

#include <inkwell/test/filters_test_util.h>
#include "packed_format_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace inkwell::test {
namespace {

using filters::DepthRange;
using filters::GBufferFormat;
using filters::PackedGBuffer;
using filters::UnpackParams;

// --- names -----------------------------------------------------------------

TEST(PackedFormat, NamesRoundTripAndUnknownNamesAreRejected) {
  for (GBufferFormat f : {GBufferFormat::Float32, GBufferFormat::Rgba16, GBufferFormat::Rgba8}) {
    GBufferFormat parsed = GBufferFormat::Float32;
    ASSERT_TRUE(filters::parse_gbuffer_format(filters::to_string(f), parsed)) << filters::to_string(f);
    EXPECT_EQ(parsed, f);
  }
  EXPECT_STREQ(filters::to_string(GBufferFormat::Float32), "float32");
  EXPECT_STREQ(filters::to_string(GBufferFormat::Rgba16), "rgba16");
  EXPECT_STREQ(filters::to_string(GBufferFormat::Rgba8), "rgba8");
  EXPECT_STREQ(filters::to_string(static_cast<GBufferFormat>(9)), "unknown");
  for (const char* bad : {"", "RGBA8", "rgba32", "float", "rgba8 ", "unknown"}) {
    GBufferFormat out = GBufferFormat::Rgba16;
    EXPECT_FALSE(filters::parse_gbuffer_format(bad, out)) << bad;
    EXPECT_EQ(out, GBufferFormat::Rgba16) << "out must stay untouched for " << bad;
  }
}

// --- float32 ---------------------------------------------------------------

TEST(PackedFormat, Float32IsExactIdentity) {
  const int w = 5, h = 3;
  PlaneF depth(w, h, 1), normal(w, h, 3), color(w, h, 4, 0.25f);
  Mask valid(w, h, 1, 1);
  for (size_t p = 0; p < depth.pixel_count(); ++p) {
    depth.data[p] = 0.1f + 7.3f * static_cast<float>(p);
    for (size_t c = 0; c < 3; ++c) normal.data[p * 3 + c] = std::sin(1.7f * static_cast<float>(p * 3 + c));
  }
  valid.data[4] = 0;
  depth.data[4] = 1e10f;  // Blender background, kept as is
  gbuffer::GBuffer gb = make_gbuffer(w, h, depth, normal, valid);
  gb.planes[gbuffer::kColor] = color;

  PackedGBuffer packed;
  ASSERT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Float32, packed).ok());
  EXPECT_TRUE(packed.texels.empty());
  gbuffer::GBuffer back;
  ASSERT_TRUE(filters::unpack_gbuffer(packed, back).ok());
  ASSERT_TRUE(back.has(gbuffer::kDepth) && back.has(gbuffer::kNormal));
  EXPECT_EQ(std::memcmp(back.find(gbuffer::kDepth)->data.data(), depth.data.data(), depth.bytes()), 0);
  EXPECT_EQ(std::memcmp(back.find(gbuffer::kNormal)->data.data(), normal.data.data(), normal.bytes()), 0);
  EXPECT_EQ(back.valid.data, valid.data);

  gbuffer::GBuffer seen;
  ASSERT_TRUE(filters::quantize_through(gb, GBufferFormat::Float32, seen).ok());
  EXPECT_EQ(seen.planes.size(), gb.planes.size());
  for (const auto& [name, plane] : gb.planes) {
    ASSERT_TRUE(seen.has(name)) << name;
    EXPECT_EQ(std::memcmp(seen.find(name)->data.data(), plane.data.data(), plane.bytes()), 0) << name;
  }
  EXPECT_EQ(seen.valid.data, valid.data);
}

TEST(PackedFormat, QuantizeThroughKeepsCameraAndNormalSpace) {
  // Packing drops nothing a view-dependent edge type needs: the intrinsics and the normal
  // space travel with the decoded planes (borders need both).
  const int w = 4, h = 2;
  PlaneF depth(w, h, 1, 2.f), normal(w, h, 3, 0.f);
  for (size_t p = 0; p < normal.pixel_count(); ++p) normal.data[p * 3 + 2] = 1.f;
  gbuffer::GBuffer gb = make_gbuffer(w, h, depth, normal, Mask(w, h, 1, 1));
  gb.intrinsics = {100, 110, 2, 1};
  gb.normal_space = gbuffer::NormalSpace::View;
  for (GBufferFormat f : {GBufferFormat::Rgba8, GBufferFormat::Rgba16, GBufferFormat::Float32}) {
    gbuffer::GBuffer seen;
    ASSERT_TRUE(filters::quantize_through(gb, f, seen).ok());
    EXPECT_EQ(seen.intrinsics.fx, 100) << filters::to_string(f);
    EXPECT_EQ(seen.intrinsics.fy, 110) << filters::to_string(f);
    EXPECT_EQ(seen.intrinsics.cx, 2) << filters::to_string(f);
    EXPECT_EQ(seen.intrinsics.cy, 1) << filters::to_string(f);
    EXPECT_EQ(seen.normal_space, gbuffer::NormalSpace::View) << filters::to_string(f);
  }
}

// --- normals ---------------------------------------------------------------

TEST(PackedFormat, NormalCodesAreRoundedHandValues) {
  // n -> round((n + 1) / 2 * N): -1 -> 0, 1 -> N, 0 -> N/2 + 0.5 rounds up, 0.5 -> 0.75 N.
  PlaneF normal(2, 1, 3);
  normal.data = {-1.f, 0.f, 1.f, 0.5f, -2.f, 3.f};  // the last two are clamped to -1, 1
  const gbuffer::GBuffer gb = make_gbuffer(2, 1, {}, normal);
  PackedGBuffer p8, p16;
  ASSERT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Rgba8, p8).ok());
  ASSERT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Rgba16, p16).ok());
  const std::vector<std::uint16_t> want8 = {0, 128, 255, 0, 191, 0, 255, 0};  // 0.75 * 255 = 191.25
  const std::vector<std::uint16_t> want16 = {0, 32768, 65535, 0, 49151, 0, 65535, 0};  // 0.75 * 65535 = 49151.25
  EXPECT_EQ(p8.texels, want8);
  EXPECT_EQ(p16.texels, want16);
}

TEST(PackedFormat, RawNormalErrorIsAtMostHalfAStep) {
  // Components on a fine grid over [-1.25, 1.25] (clamping included).
  const int n = 4001;
  PlaneF normal(n, 1, 3);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      normal.at(i, 0, c) = static_cast<float>(-1.25 + 2.5 * ((i * (c + 1) * 7) % n) / double(n - 1));
  const gbuffer::GBuffer gb = make_gbuffer(n, 1, {}, normal);
  for (GBufferFormat f : rgba_formats()) {
    gbuffer::GBuffer back;
    UnpackParams raw;
    raw.renormalize = false;
    ASSERT_TRUE(filters::quantize_through(gb, f, back, {}, raw).ok());
    double worst = 0;
    for (size_t k = 0; k < normal.data.size(); ++k) {
      const double want = std::clamp(static_cast<double>(normal.data[k]), -1.0, 1.0);
      worst = std::max(worst, std::abs(back.find(gbuffer::kNormal)->data[k] - want));
    }
    EXPECT_LE(worst, normal_half_step(f) + kFloatSlack) << filters::to_string(f);
    EXPECT_GT(worst, 0.9 * normal_half_step(f)) << "the grid should reach the bound";
  }
}

TEST(PackedFormat, RenormalisedUnitNormalsMeetTheDerivedBound) {
  // Unit normals over the sphere (latitude-longitude grid, normalised in double).
  const int nt = 91, np = 180;
  PlaneF normal(np, nt, 3);
  for (int t = 0; t < nt; ++t)
    for (int p = 0; p < np; ++p) {
      const double th = M_PI * t / (nt - 1), ph = 2 * M_PI * p / np;
      normal.at(p, t, 0) = static_cast<float>(std::sin(th) * std::cos(ph));
      normal.at(p, t, 1) = static_cast<float>(std::sin(th) * std::sin(ph));
      normal.at(p, t, 2) = static_cast<float>(std::cos(th));
    }
  const gbuffer::GBuffer gb = make_gbuffer(np, nt, {}, normal);
  for (GBufferFormat f : rgba_formats()) {
    gbuffer::GBuffer back;
    ASSERT_TRUE(filters::quantize_through(gb, f, back).ok());
    const PlaneF& n = *back.find(gbuffer::kNormal);
    double worst = 0;
    for (size_t p = 0; p < n.pixel_count(); ++p) {
      double len2 = 0;
      for (size_t c = 0; c < 3; ++c) {
        worst = std::max(worst, std::abs(double(n.data[p * 3 + c]) - normal.data[p * 3 + c]));
        len2 += double(n.data[p * 3 + c]) * n.data[p * 3 + c];
      }
      EXPECT_NEAR(std::sqrt(len2), 1.0, 1e-6);
    }
    EXPECT_LE(worst, renormalised_bound(normal_half_step(f) + 1e-7) + kFloatSlack) << filters::to_string(f);
  }
}

// --- depth -----------------------------------------------------------------

TEST(PackedFormat, DepthCodesMatchHandValues) {
  // Range [1, 2]: z = 1 -> d = 1, z = 2 -> d = 0, z = 1.6 -> d = ln(2 / 1.6) / ln 2 = 0.3219281
  // -> 82.0917 -> code 82, decoded 2 * 2^(-82/255) = 1.6003987.
  const PlaneF depth = row_plane({1.0, 2.0, 1.6});
  const gbuffer::GBuffer gb = make_gbuffer(3, 1, depth, {});
  PackedGBuffer p;
  ASSERT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Rgba8, p).ok());
  EXPECT_EQ(p.range.near_depth, 1.f);
  EXPECT_EQ(p.range.far_depth, 2.f);
  EXPECT_EQ(p.texels[3], 255);
  EXPECT_EQ(p.texels[7], 0);
  EXPECT_EQ(p.texels[11], 82);
  gbuffer::GBuffer back;
  ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
  const PlaneF& z = *back.find(gbuffer::kDepth);
  EXPECT_EQ(z.data[0], 1.f);  // the ends of the range are exact
  EXPECT_EQ(z.data[1], 2.f);
  EXPECT_NEAR(z.data[2], 2.0 * std::pow(2.0, -82.0 / 255.0), 1e-6);  // 1.6003987
}

struct RangeCase {
  double near_d, far_d;
};

TEST(PackedFormat, DepthRampRelativeErrorMeetsTheDerivedBound) {
  for (const RangeCase rc : {RangeCase{0.5, 200}, RangeCase{1e-3, 1e5}, RangeCase{2000, 60099}, RangeCase{3, 3.5}}) {
    const std::vector<double> ramp = geometric_ramp(rc.near_d, rc.far_d, 20001);
    const gbuffer::GBuffer gb = make_gbuffer(static_cast<int>(ramp.size()), 1, row_plane(ramp), {});
    for (GBufferFormat f : rgba_formats()) {
      const double N = max_code(f);
      gbuffer::GBuffer back;
      ASSERT_TRUE(filters::quantize_through(gb, f, back).ok());
      const PlaneF& z = *back.find(gbuffer::kDepth);
      double worst_ratio = 0, worst_rel = 0;
      for (size_t i = 0; i < ramp.size(); ++i) {
        ASSERT_TRUE(std::isfinite(z.data[i]));
        const double rel = std::abs(z.data[i] - ramp[i]) / ramp[i];
        const double bound = depth_bound(ramp[i], ramp.front(), ramp.back(), N) * (1 + 1e-9) + kFloatSlack;
        worst_ratio = std::max(worst_ratio, rel / bound);
        worst_rel = std::max(worst_rel, rel);
      }
      EXPECT_LE(worst_ratio, 1.0) << filters::to_string(f) << " range " << rc.near_d << ".." << rc.far_d;
      EXPECT_LE(worst_rel, global_depth_bound(ramp.front(), ramp.back(), N) + kFloatSlack);
      EXPECT_EQ(z.data.front(), static_cast<float>(ramp.front()));
      EXPECT_EQ(z.data.back(), static_cast<float>(ramp.back()));
    }
  }
}

TEST(PackedFormat, DepthOrderIsKept) {
  // Shuffled depths over a wide range: sorting by true depth must sort the decoded ones.
  std::vector<double> z = geometric_ramp(0.01, 5000, 7919);
  for (size_t i = 0; i < z.size(); ++i) std::swap(z[i], z[(i * 4567) % z.size()]);
  const gbuffer::GBuffer gb = make_gbuffer(static_cast<int>(z.size()), 1, row_plane(z), {});
  std::vector<size_t> order(z.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return z[a] < z[b]; });
  for (GBufferFormat f : rgba_formats()) {
    gbuffer::GBuffer back;
    ASSERT_TRUE(filters::quantize_through(gb, f, back).ok());
    const PlaneF& d = *back.find(gbuffer::kDepth);
    for (size_t k = 1; k < order.size(); ++k)
      ASSERT_LE(d.data[order[k - 1]], d.data[order[k]]) << filters::to_string(f) << " at rank " << k;
  }
}

TEST(PackedFormat, GivenRangeClampsAndCounts) {
  const PlaneF depth = row_plane({0.5, 1.0, 3.0, 100.0});
  const gbuffer::GBuffer gb = make_gbuffer(4, 1, depth, {});
  PackedGBuffer p;
  ASSERT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Rgba16, p, DepthRange{1, 10}).ok());
  EXPECT_EQ(p.range.near_depth, 1.f);
  EXPECT_EQ(p.range.far_depth, 10.f);
  EXPECT_EQ(p.clamped_depths, 2u);
  gbuffer::GBuffer back;
  ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
  const PlaneF& z = *back.find(gbuffer::kDepth);
  EXPECT_EQ(z.data[0], 1.f);
  EXPECT_EQ(z.data[1], 1.f);
  EXPECT_LE(std::abs(z.data[2] - 3.0) / 3.0, depth_bound(3.0, 1, 10, 65535) + kFloatSlack);
  EXPECT_EQ(z.data[3], 10.f);
}

// --- what the ink sees -----------------------------------------------------

// A receding ground plane (1/z affine, depth 2 .. 20) with a box in front (1/z 25 % larger, a
// depth jump of 20 %). Packed into rgba8 its codes climb in stairs of depth_step_rel = ln(10)/255
// = 0.9 %: its second differences of 1/z reach 2 steps, above the default depth_rel of 1 %; the
// ink must find the box and nothing on the plane.
gbuffer::GBuffer ground_with_box() {
  const int w = 160, h = 120;
  auto inv = [&](int x, int y) {
    const double ground = 1.0 / 20 + (1.0 / 2 - 1.0 / 20) * (y + 0.37 * x / w) / (h - 1.0 + 0.37);
    const bool box = x >= 60 && x < 100 && y >= 40 && y < 70;
    return box ? ground * 1.25 : ground;
  };
  return make_gbuffer(w, h, depth_from_inverse(w, h, inv), constant_normals(w, h, 0, 0.6, 0.8));
}

// Silhouette pixels farther than 2 px from the box's outline.
size_t stair_pixels(const PlaneF& lines) {
  size_t n = 0;
  for (int y = 0; y < lines.height; ++y)
    for (int x = 0; x < lines.width; ++x) {
      const bool near_box = x >= 57 && x < 103 && y >= 37 && y < 73 && !(x >= 63 && x < 97 && y >= 43 && y < 67);
      n += lines.at(x, y) > 0 && !near_box ? 1 : 0;
    }
  return n;
}

TEST(PackedFormat, InkOnQuantizedDepthFindsTheJumpAndNoStairs) {
  const gbuffer::GBuffer gb = ground_with_box();
  const filters::InkParams ip = ink_only({EdgeType::Silhouette});
  gbuffer::GBuffer q;
  ASSERT_TRUE(filters::quantize_through(gb, GBufferFormat::Rgba8, q).ok());
  EXPECT_NEAR(q.depth_step_rel, std::log(10.0) / 255, 1e-6);

  filters::InkMasks m;
  ASSERT_TRUE(filters::detect_ink(q, m, ip).ok());
  const PlaneF& sil = lines_of(m, EdgeType::Silhouette);
  EXPECT_EQ(stair_pixels(sil), 0u);
  EXPECT_GE(count_ones(sil), 2u * (40 + 30) - 8) << "the box's outline (near side of the jump)";
  bool noted = false;
  for (const std::string& n : m.notes) noted = noted || n.rfind("depth_rel: 0.019 used for 0.01", 0) == 0;
  EXPECT_TRUE(noted) << "the raised threshold is in the notes";

  // Without the step (the threshold left at depth_rel) the same codes draw stairs on the plane.
  gbuffer::GBuffer unaware = q;
  unaware.depth_step_rel = 0;
  filters::InkMasks stairs;
  ASSERT_TRUE(filters::detect_ink(unaware, stairs, ip).ok());
  EXPECT_GT(stair_pixels(lines_of(stairs, EdgeType::Silhouette)), 20u);
}

}  // namespace
}  // namespace inkwell::test
