// GBuffer invariants: finalize_gbuffer on hand-filled buffers.
#include <inkwell/gbuffer/gbuffer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace inkwell;
using namespace inkwell::gbuffer;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A w x h G-buffer with only a depth plane, every pixel at `fill`.
GBuffer depth_only(int w, int h, float fill) {
  GBuffer gb;
  gb.width = w;
  gb.height = h;
  gb.planes[kDepth] = PlaneF(w, h, 1, fill);
  return gb;
}
}  // namespace

TEST(GBuffer, SemanticChannelCounts) {
  EXPECT_EQ(semantic_channels(kColor), 4);
  EXPECT_EQ(semantic_channels(kNormal), 3);
  EXPECT_EQ(semantic_channels(kDepth), 1);
  EXPECT_EQ(semantic_channels("other:mask"), 1);
  EXPECT_EQ(semantic_names(), (std::vector<std::string>{"color", "normal", "depth", "object_id", "material_id"}));
  EXPECT_STREQ(to_string(NormalSpace::View), "view");
  EXPECT_STREQ(to_string(NormalSpace::World), "world");
}

TEST(GBuffer, FinalizeDepthDecidesValidityAndCountsNonFinite) {
  GBuffer gb = depth_only(3, 2, 2.0f);
  PlaneF& d = gb.planes[kDepth];
  d.at(0, 0) = kNaN;
  d.at(1, 0) = kInf;
  d.at(2, 0) = 1e10f;  // at or above the cutoff: background, value kept
  d.at(0, 1) = -kInf;
  ASSERT_TRUE(finalize_gbuffer(gb).ok());
  const std::vector<std::uint8_t> expected_valid = {0, 0, 0, 0, 1, 1};
  EXPECT_EQ(gb.valid.data, expected_valid);
  EXPECT_EQ(d.at(0, 0), 0.0f);
  EXPECT_EQ(d.at(1, 0), 0.0f);
  EXPECT_EQ(d.at(2, 0), 1e10f);
  ASSERT_EQ(gb.notes.size(), 1u);
  EXPECT_EQ(gb.notes[0], "depth: 1 NaN, 2 Inf replaced by 0");
  EXPECT_EQ(gb.bytes(), 6 * sizeof(float) + 6);
}

// A depth at or below 0 or below kMinSurfaceDepth (a denormal 3e-39 was read as a surface whose
// 1/z is Inf, failing the ink with "input value inf") is background, counted in a note; 1e-30
// itself is a surface.
TEST(GBuffer, FinalizeDepthAtOrBelowZeroOrDenormalIsBackground) {
  GBuffer gb = depth_only(3, 2, 2.0f);
  PlaneF& d = gb.planes[kDepth];
  d.at(0, 0) = 0.0f;
  d.at(1, 0) = -1.0f;
  d.at(2, 0) = 3e-39f;
  d.at(0, 1) = 9e-31f;
  d.at(1, 1) = kMinSurfaceDepth;
  ASSERT_TRUE(finalize_gbuffer(gb).ok());
  EXPECT_EQ(gb.valid.data, (std::vector<std::uint8_t>{0, 0, 0, 0, 1, 1}));
  EXPECT_EQ(d.at(2, 0), 3e-39f);  // the value stays, as 1e10's does
  ASSERT_EQ(gb.notes.size(), 1u);
  EXPECT_EQ(gb.notes[0], "depth: 4 px at or below 0, or below 1e-30 (where 1/z overflows the filters' floats): background");
}

TEST(GBuffer, FinalizeNormalNaNBecomesZeroVectorAndInvalid) {
  GBuffer gb;
  gb.planes[kNormal] = PlaneF(2, 1, 3, 0.0f);
  PlaneF& n = gb.planes[kNormal];
  n.at(0, 0, 0) = 0.6f;
  n.at(0, 0, 1) = kNaN;
  n.at(0, 0, 2) = 0.8f;
  n.at(1, 0, 2) = 1.0f;
  ASSERT_TRUE(finalize_gbuffer(gb).ok());
  EXPECT_EQ(gb.width, 2);
  EXPECT_EQ(n.at(0, 0, 0), 0.0f);
  EXPECT_EQ(n.at(0, 0, 2), 0.0f);
  EXPECT_EQ(gb.valid.data, (std::vector<std::uint8_t>{0, 1}));
  ASSERT_EQ(gb.notes.size(), 1u);
  EXPECT_NE(gb.notes[0].find("normal: 1 NaN, 0 Inf replaced by 0"), std::string::npos);
}

TEST(GBuffer, FinalizeFallsBackToAlphaThenAllValid) {
  GBuffer gb;
  gb.planes[kColor] = PlaneF(2, 1, 4, 0.5f);
  gb.planes[kColor].at(1, 0, 3) = 0.0f;
  ASSERT_TRUE(finalize_gbuffer(gb).ok());
  EXPECT_EQ(gb.valid.data, (std::vector<std::uint8_t>{1, 0}));

  GBuffer ids;
  ids.planes[kObjectId] = PlaneF(2, 2, 1, 0.0f);
  ASSERT_TRUE(finalize_gbuffer(ids).ok());
  EXPECT_EQ(ids.valid.data, (std::vector<std::uint8_t>{1, 1, 1, 1}));
}

TEST(GBufferError, FinalizeRejectsWrongSizeAndChannels) {
  GBuffer gb;
  gb.width = 4;
  gb.height = 4;
  gb.planes[kDepth] = PlaneF(4, 3, 1);
  Status st = finalize_gbuffer(gb);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("plane depth is 4x3, the G-buffer is 4x4"), std::string::npos) << st.message();

  GBuffer gb2;
  gb2.planes[kNormal] = PlaneF(2, 2, 4);
  st = finalize_gbuffer(gb2);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("normal has 4 channels, expected 3"), std::string::npos) << st.message();

  GBuffer empty;
  EXPECT_FALSE(finalize_gbuffer(empty).ok());
}

TEST(GBufferError, ValidateBackgroundNamesTheField) {
  BackgroundParams p;
  p.depth_cutoff = -1;
  Status st = validate(p);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("depth_cutoff"), std::string::npos);
  p.depth_cutoff = std::nan("");
  EXPECT_FALSE(validate(p).ok());
  EXPECT_TRUE(validate(BackgroundParams{}).ok());
}
