// Packed G-buffer formats: background and validity, absent planes, hard sizes,
// extreme ranges, and the errors (packed_format.h).
#include <inkwell/filters/packed_format.h>

#include <inkwell/test/filters_test_util.h>
#include "packed_format_test_util.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace inkwell::test {
namespace {

using filters::DepthRange;
using filters::GBufferFormat;
using filters::PackedGBuffer;
using filters::UnpackParams;

void expect_all_finite(const gbuffer::GBuffer& gb, const std::string& what) {
  for (const auto& [name, plane] : gb.planes)
    for (float v : plane.data) ASSERT_TRUE(std::isfinite(v)) << what << ": " << name;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// --- background and validity -------------------------------------------------

TEST(PackedFormat, BackgroundSurvivesPacking) {
  // 4x2: background pixels (0, 3, 6) carry Blender's 1e10 depth and a zero or partial normal;
  // pixel 5 is valid with normal (-1, -1, -1) at far, so its texel is all zeros;
  // pixel 7 is valid with a zero normal; the mask holds a 7 to show the copy is bit-exact.
  const int w = 4, h = 2;
  PlaneF depth = row_plane({1e10, 2.0, 3.0, 1e10, 4.0, 8.0, 1e10, 5.0});
  depth.width = w;
  depth.height = h;
  PlaneF normal = constant_normals(w, h, 0, 0, 1);
  for (size_t c = 0; c < 3; ++c) {
    normal.data[0 * 3 + c] = 0;
    normal.data[3 * 3 + c] = 0.1f;  // partial AA normal on a background pixel
    normal.data[5 * 3 + c] = -1;
    normal.data[7 * 3 + c] = 0;
  }
  Mask valid(w, h, 1, 1);
  valid.data = {0, 1, 7, 0, 1, 1, 0, 1};
  const gbuffer::GBuffer gb = make_gbuffer(w, h, depth, normal, valid);

  for (GBufferFormat f : rgba_formats()) {
    const double N = max_code(f);
    PackedGBuffer p;
    ASSERT_TRUE(filters::pack_gbuffer(gb, f, p).ok());
    EXPECT_EQ(p.range.near_depth, 2.f) << "background depth must not enter the range";
    EXPECT_EQ(p.range.far_depth, 8.f);
    EXPECT_EQ(p.valid.data, valid.data);
    for (size_t px : {size_t{0}, size_t{3}, size_t{6}, size_t{5}})
      for (size_t c = 0; c < 4; ++c) EXPECT_EQ(p.texels[px * 4 + c], 0) << "pixel " << px;
    gbuffer::GBuffer back;
    ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
    EXPECT_EQ(back.valid.data, valid.data);
    const PlaneF& n = *back.find(gbuffer::kNormal);
    const PlaneF& z = *back.find(gbuffer::kDepth);
    for (size_t px : {size_t{0}, size_t{3}, size_t{6}}) {
      EXPECT_EQ(z.data[px], 0.f);
      for (size_t c = 0; c < 3; ++c) EXPECT_EQ(n.data[px * 3 + c], 0.f) << "background normal, pixel " << px;
    }
    // The all-zero texel is a valid surface: normal (-1, -1, -1) renormalised, depth = far.
    for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(n.data[5 * 3 + c], -1 / std::sqrt(3.0), 1e-6);
    EXPECT_EQ(z.data[5], 8.f);
    // A valid zero normal decodes to (1, 1, 1)/N (code N/2 + 1/2) and is not given a direction.
    for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(n.data[7 * 3 + c], 1 / N, kFloatSlack);
  }
}

TEST(PackedFormat, AllBackgroundPacksToClearedTexels) {
  const int w = 3, h = 2;
  const gbuffer::GBuffer gb =
      make_gbuffer(w, h, PlaneF(w, h, 1, 1e10f), constant_normals(w, h, 0, 0, 0), Mask(w, h, 1, 0));
  for (GBufferFormat f : all_formats()) {
    PackedGBuffer p;
    ASSERT_TRUE(filters::pack_gbuffer(gb, f, p).ok()) << filters::to_string(f);
    gbuffer::GBuffer back;
    ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok()) << filters::to_string(f);
    EXPECT_EQ(back.valid.data, gb.valid.data);
    expect_all_finite(back, filters::to_string(f));
    if (f == GBufferFormat::Float32) continue;
    EXPECT_EQ(p.range.near_depth, 0.f);  // nothing was encoded
    EXPECT_EQ(p.range.far_depth, 0.f);
    for (std::uint16_t t : p.texels) EXPECT_EQ(t, 0);
    for (float v : back.find(gbuffer::kDepth)->data) EXPECT_EQ(v, 0.f);
    for (float v : back.find(gbuffer::kNormal)->data) EXPECT_EQ(v, 0.f);
  }
}

TEST(PackedFormat, AbsentPlanesPackAsZerosAndStayAbsent) {
  const int w = 3, h = 1;
  const gbuffer::GBuffer depth_only = make_gbuffer(w, h, row_plane({1, 2, 3}), {});
  const gbuffer::GBuffer normal_only = make_gbuffer(w, h, {}, constant_normals(w, h, 1, 0, 0));
  for (GBufferFormat f : all_formats()) {
    PackedGBuffer p;
    ASSERT_TRUE(filters::pack_gbuffer(depth_only, f, p).ok());
    EXPECT_TRUE(p.has_depth);
    EXPECT_FALSE(p.has_normal);
    for (size_t px = 0; px < 3; ++px)
      for (size_t c = 0; c < 3; ++c) {
        if (f == GBufferFormat::Float32) {
          EXPECT_EQ(p.texels_f32[px * 4 + c], 0.f);
        } else {
          EXPECT_EQ(p.texels[px * 4 + c], 0);
        }
      }
    gbuffer::GBuffer back;
    ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
    EXPECT_TRUE(back.has(gbuffer::kDepth));
    EXPECT_FALSE(back.has(gbuffer::kNormal));

    ASSERT_TRUE(filters::pack_gbuffer(normal_only, f, p, DepthRange{1, 2}).ok());
    EXPECT_FALSE(p.has_depth);
    EXPECT_TRUE(p.has_normal);
    for (size_t px = 0; px < 3; ++px) {
      if (f == GBufferFormat::Float32) {
        EXPECT_EQ(p.texels_f32[px * 4 + 3], 0.f);
      } else {
        EXPECT_EQ(p.texels[px * 4 + 3], 0);
      }
    }
    ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
    EXPECT_FALSE(back.has(gbuffer::kDepth));
    ASSERT_TRUE(back.has(gbuffer::kNormal));
    const double N = f == GBufferFormat::Float32 ? std::numeric_limits<double>::infinity() : max_code(f);
    EXPECT_NEAR(back.find(gbuffer::kNormal)->data[0], 1 / std::sqrt(1 + 2 / (N * N)), kFloatSlack);
  }
}

TEST(PackedFormat, QuantizeThroughKeepsOtherPlanesAndFields) {
  const int w = 2, h = 2;
  gbuffer::GBuffer gb = make_gbuffer(w, h, row_plane({1, 2, 3, 4}), constant_normals(w, h, 0, 1, 0));
  gb.planes[gbuffer::kDepth].width = w;
  gb.planes[gbuffer::kDepth].height = h;
  gb.planes[gbuffer::kColor] = PlaneF(w, h, 4, 0.3f);
  gb.planes[gbuffer::kObjectId] = PlaneF(w, h, 1, 2.f);
  gb.normal_space = gbuffer::NormalSpace::World;
  gb.notes = {"a note"};
  for (GBufferFormat f : rgba_formats()) {
    gbuffer::GBuffer seen;
    ASSERT_TRUE(filters::quantize_through(gb, f, seen).ok());
    EXPECT_EQ(seen.find(gbuffer::kColor)->data, gb.find(gbuffer::kColor)->data);
    EXPECT_EQ(seen.find(gbuffer::kObjectId)->data, gb.find(gbuffer::kObjectId)->data);
    EXPECT_EQ(seen.normal_space, gbuffer::NormalSpace::World);
    EXPECT_EQ(seen.notes, gb.notes);
    EXPECT_EQ(seen.valid.data, gb.valid.data);
    // (0, 1, 0) decodes to (1/N, 1, 1/N); renormalised, y = 1 / sqrt(1 + 2/N^2) ~ 1 - 1/N^2.
    const double N = max_code(f);
    EXPECT_NEAR(seen.find(gbuffer::kNormal)->data[1], 1 / std::sqrt(1 + 2 / (N * N)), kFloatSlack);
  }
}

// --- hard sizes and ranges ---------------------------------------------------------

TEST(PackedFormat, TinyAndThinImagesRoundTrip) {
  struct Size {
    int w, h;
  };
  for (const Size s : {Size{1, 1}, Size{1, 7}, Size{7, 1}, Size{0, 0}}) {
    PlaneF depth(s.w, s.h, 1);
    for (size_t p = 0; p < depth.pixel_count(); ++p) depth.data[p] = 2.f + static_cast<float>(p);
    const gbuffer::GBuffer gb = make_gbuffer(s.w, s.h, depth, constant_normals(s.w, s.h, 0.6, 0.8, 0));
    for (GBufferFormat f : all_formats()) {
      const std::string what = std::string(filters::to_string(f)) + " " + std::to_string(s.w) + "x" +
                               std::to_string(s.h);
      gbuffer::GBuffer back;
      ASSERT_TRUE(filters::quantize_through(gb, f, back).ok()) << what;
      expect_all_finite(back, what);
      EXPECT_EQ(back.valid.data, gb.valid.data) << what;
      if (s.w * s.h == 0) continue;
      const PlaneF& z = *back.find(gbuffer::kDepth);
      EXPECT_EQ(z.data.front(), depth.data.front()) << what << ": near is exact";
      EXPECT_EQ(z.data.back(), depth.data.back()) << what << ": far is exact";
    }
  }
}

TEST(PackedFormat, SingleDepthDecodesExactly) {
  // near == far (from the data, and given): every valid pixel decodes to that depth.
  const gbuffer::GBuffer gb = make_gbuffer(4, 1, row_plane({5, 5, 5, 5}), {});
  for (GBufferFormat f : rgba_formats()) {
    for (const DepthRange r : {DepthRange{}, DepthRange{5, 5}}) {
      PackedGBuffer p;
      ASSERT_TRUE(filters::pack_gbuffer(gb, f, p, r).ok());
      EXPECT_EQ(p.range.near_depth, 5.f);
      EXPECT_EQ(p.range.far_depth, 5.f);
      gbuffer::GBuffer back;
      ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
      for (float v : back.find(gbuffer::kDepth)->data) EXPECT_EQ(v, 5.f);
    }
  }
}

TEST(PackedFormat, ExtremeRangesStayFiniteAndInside) {
  struct Case {
    DepthRange range;
    std::vector<double> depths;
  };
  const std::vector<Case> cases = {
      {{1e-3f, 1e5f}, {1e-6, 1e-3, 2e-3, 0.5, 1, 77, 2000, 60099, 99999, 1e5, 1e9}},  // first and last clamp
      {{}, {2000, 2000.5, 30000, 60099}},  // the `far` scene's valid depths
      {{1e-30f, 1e30f}, {1e-30, 1e-10, 1, 1e10, 1e30}},
      {{FLT_MIN, FLT_MAX}, {FLT_MIN, 1, 1e20, FLT_MAX}},
      {{}, {FLT_MIN, FLT_MAX}},
  };
  for (const Case& c : cases) {
    const gbuffer::GBuffer gb = make_gbuffer(static_cast<int>(c.depths.size()), 1, row_plane(c.depths), {});
    for (GBufferFormat f : rgba_formats()) {
      PackedGBuffer p;
      ASSERT_TRUE(filters::pack_gbuffer(gb, f, p, c.range).ok());
      gbuffer::GBuffer back;
      ASSERT_TRUE(filters::unpack_gbuffer(p, back).ok());
      const PlaneF& z = *back.find(gbuffer::kDepth);
      for (size_t i = 0; i < z.data.size(); ++i) {
        ASSERT_TRUE(std::isfinite(z.data[i])) << i;
        EXPECT_GE(z.data[i], p.range.near_depth) << i;
        EXPECT_LE(z.data[i], p.range.far_depth) << i;
        if (i > 0) {
          EXPECT_LE(z.data[i - 1], z.data[i]) << "order, " << i;
        }
      }
    }
  }
}

// --- errors ----------------------------------------------------------------------

TEST(PackedFormatError, BadDepthOnAValidPixelIsNamed) {
  for (const float bad : {0.f, -1.f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    PlaneF depth = row_plane({1, 2});
    depth.data[1] = bad;
    const gbuffer::GBuffer gb = make_gbuffer(2, 1, depth, {});
    PackedGBuffer p;
    p.width = 99;  // must stay untouched
    const Status s = filters::pack_gbuffer(gb, GBufferFormat::Rgba8, p);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_EQ(s.kind(), ErrorKind::Input);
    EXPECT_TRUE(starts_with(s.message(), "pack: depth at (1, 0) = ")) << s.message();
    EXPECT_NE(s.message().find("on a valid pixel"), std::string::npos) << s.message();
    EXPECT_EQ(p.width, 99);
    // The same value on background is nobody's business; float32 copies it.
    Mask valid(2, 1, 1, 1);
    valid.data[1] = 0;
    EXPECT_TRUE(filters::pack_gbuffer(make_gbuffer(2, 1, depth, {}, valid), GBufferFormat::Rgba8, p).ok());
    EXPECT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Float32, p).ok());
  }
}

TEST(PackedFormatError, NaNNormalOnAValidPixelIsNamed) {
  PlaneF normal = constant_normals(2, 2, 0, 0, 1);
  normal.at(1, 1, 2) = std::numeric_limits<float>::quiet_NaN();
  PackedGBuffer p;
  const Status s = filters::pack_gbuffer(make_gbuffer(2, 2, {}, normal), GBufferFormat::Rgba16, p);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "pack: normal at (1, 1) channel 2 = nan on a valid pixel is not finite");
}

TEST(PackedFormatError, BadRangesAreUsageErrorsNamingTheField) {
  const gbuffer::GBuffer gb = make_gbuffer(2, 1, row_plane({1, 2}), {});
  struct Bad {
    DepthRange r;
    const char* message;
  };
  const std::vector<Bad> bad = {
      {{5, 2}, "pack: depth range near=5 far=2 is empty"},
      {{0, 5}, "pack: depth range near=0 far=5: near_depth must be > 0 and finite"},
      {{-1, 5}, "pack: depth range near=-1 far=5: near_depth must be > 0 and finite"},
      {{1, std::numeric_limits<float>::infinity()}, "pack: depth range near=1 far=inf: far_depth must be finite"},
      {{std::numeric_limits<float>::quiet_NaN(), 5}, "pack: depth range near=nan far=5: near_depth must be > 0 and finite"},
  };
  for (const Bad& b : bad) {
    PackedGBuffer p;
    const Status s = filters::pack_gbuffer(gb, GBufferFormat::Rgba8, p, b.r);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.kind(), ErrorKind::Usage);
    EXPECT_EQ(s.message(), b.message);
  }
}

TEST(PackedFormatError, MisSizedInputsAndUnknownFormat) {
  PackedGBuffer p;
  gbuffer::GBuffer gb = make_gbuffer(2, 2, {}, PlaneF(2, 2, 1));
  Status s = filters::pack_gbuffer(gb, GBufferFormat::Rgba8, p);
  EXPECT_EQ(s.message(), "pack: the normal plane is 2x2x1, expected 2x2x3");
  gb = make_gbuffer(2, 2, PlaneF(2, 2, 1, 1.f), {}, Mask(3, 2, 1, 1));
  s = filters::pack_gbuffer(gb, GBufferFormat::Rgba8, p);
  EXPECT_EQ(s.message(), "pack: the valid mask is 3x2x1, expected 2x2x1");
  gb = make_gbuffer(2, 2, PlaneF(2, 2, 1, 1.f), {});
  s = filters::pack_gbuffer(gb, static_cast<GBufferFormat>(7), p);
  EXPECT_EQ(s.kind(), ErrorKind::Usage);
  EXPECT_EQ(s.message(), "pack: format 7 is not one of float32, rgba16, rgba8");
  gbuffer::GBuffer out;
  s = filters::quantize_through(gb, static_cast<GBufferFormat>(7), out);
  EXPECT_EQ(s.message(), "quantize_through: pack: format 7 is not one of float32, rgba16, rgba8");
}

TEST(PackedFormatError, CorruptPackedDataIsRejected) {
  const gbuffer::GBuffer gb = make_gbuffer(2, 1, row_plane({1, 2}), constant_normals(2, 1, 0, 0, 1));
  PackedGBuffer good;
  ASSERT_TRUE(filters::pack_gbuffer(gb, GBufferFormat::Rgba8, good).ok());
  gbuffer::GBuffer out;
  out.width = 42;  // must stay untouched

  PackedGBuffer p = good;
  p.texels[6] = 300;
  Status s = filters::unpack_gbuffer(p, out);
  EXPECT_EQ(s.message(), "unpack: texel (1, 0) channel 2 = 300 exceeds 255 for rgba8");
  p = good;
  p.texels.pop_back();
  s = filters::unpack_gbuffer(p, out);
  EXPECT_EQ(s.message(), "unpack: texels holds 7 values, expected 8 (2x1 RGBA)");
  p = good;
  p.range = {};
  s = filters::unpack_gbuffer(p, out);
  EXPECT_EQ(s.message(), "unpack: depth range near=0 far=0 is missing, but some pixels are valid");
  p = good;
  p.range = {3, 1};
  s = filters::unpack_gbuffer(p, out);
  EXPECT_EQ(s.kind(), ErrorKind::Input);
  EXPECT_EQ(s.message(), "unpack: depth range near=3 far=1 is empty");
  p = good;
  p.valid = Mask(1, 1, 1, 1);
  s = filters::unpack_gbuffer(p, out);
  EXPECT_EQ(s.message(), "unpack: the valid mask is 1x1x1, expected 2x1x1");
  EXPECT_EQ(out.width, 42);
}

}  // namespace
}  // namespace inkwell::test
