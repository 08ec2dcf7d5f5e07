// The AVX2 build of the ink filters' hot loops against the baseline (inkwell/filters/vector_isa.h):
// the same masks bit for bit and the same errors, on scenes whose widths leave every vector loop a
// remainder, for every kernel and spans that take both crease paths (one-tap halves, Sobel 5's).
// This guards the lanes, tails and strides. It would not see a one-ulp change in a filter sum
// (the classifiers' margins keep such a change from flipping a pixel, by design): that the sums
// round alike rests on the build (-ffp-contract=off, no reassociation).
#include <inkwell/test/filters_test_util.h>

#include <inkwell/filters/vector_isa.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace {

using inkwell::PlaneF;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::filters::KernelKind;
using inkwell::filters::VectorIsa;

// The wide instruction sets this CPU and build have, restoring the one in use when a test ends.
class VectorIsaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    before_ = inkwell::filters::vector_isa();
    if (inkwell::filters::set_vector_isa(VectorIsa::Avx2) == VectorIsa::Avx2) wide_.push_back(VectorIsa::Avx2);
    inkwell::filters::set_vector_isa(before_);
    if (wide_.empty()) GTEST_SKIP() << "this CPU (or this build) has no AVX2: only the baseline loops run here";
  }
  void TearDown() override { inkwell::filters::set_vector_isa(before_); }
  VectorIsa before_ = VectorIsa::Baseline;
  std::vector<VectorIsa> wide_;
};

bool same_bits(const PlaneF& a, const PlaneF& b) {
  // memcmp, not ==: NaN and the sign of zero count. An empty plane's data() may be null, which
  // memcmp must not see.
  return a.width == b.width && a.height == b.height && a.channels == b.channels && a.data.size() == b.data.size() &&
         (a.data.empty() || std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0);
}

// Random facets: depth steps and normals turning by up to ~90 deg, with background holes, so that
// every classifier fires and the crease test meets angles on both sides of the threshold.
inkwell::gbuffer::GBuffer random_scene(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  PlaneF depth(w, h, 1), normal(w, h, 3);
  inkwell::Mask valid(w, h, 1, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int cell = (x / 5) * 7 + (y / 4) * 13;  // blocks of constant facet
      std::mt19937 facet(seed ^ static_cast<unsigned>(cell));
      std::uniform_real_distribution<float> f(-1.f, 1.f);
      const float nx = f(facet) * 0.8f, ny = f(facet) * 0.8f;
      const float nz = std::sqrt(std::max(0.05f, 1 - nx * nx - ny * ny));
      normal.at(x, y, 0) = nx + 1e-3f * u(rng);  // float noise on top of each facet
      normal.at(x, y, 1) = ny;
      normal.at(x, y, 2) = nz;
      depth.at(x, y) = 3.f + f(facet) + 0.01f * static_cast<float>(x);
      if ((cell % 11) == 0) valid.at(x, y) = 0;
    }
  return inkwell::test::make_gbuffer(w, h, std::move(depth), std::move(normal), std::move(valid));
}

InkMasks run_with(VectorIsa isa, const inkwell::gbuffer::GBuffer& gb, const InkParams& p, std::string& message) {
  EXPECT_EQ(inkwell::filters::set_vector_isa(isa), isa);
  InkMasks m;
  message = inkwell::filters::detect_ink(gb, m, p).message();
  return m;
}

void expect_same_ink(const std::vector<VectorIsa>& wide, const inkwell::gbuffer::GBuffer& gb, const InkParams& p) {
  std::string base_msg, wide_msg;
  const InkMasks base = run_with(VectorIsa::Baseline, gb, p, base_msg);
  for (VectorIsa isa : wide) {
    SCOPED_TRACE(inkwell::filters::to_string(isa));
    const InkMasks m = run_with(isa, gb, p, wide_msg);
    EXPECT_EQ(base_msg, wide_msg);
    for (int t = 0; t < inkwell::filters::kEdgeTypeCount; ++t) {
      EXPECT_TRUE(same_bits(base.lines[t], m.lines[t])) << "lines of type " << t;
      EXPECT_TRUE(same_bits(base.styled[t], m.styled[t])) << "styled type " << t;
    }
    EXPECT_TRUE(same_bits(base.coverage, m.coverage));
  }
}

TEST_F(VectorIsaTest, SameInkOnTheSmoothScene) {
  const auto gb = inkwell::test::smooth_scene();
  for (KernelKind k : inkwell::test::all_kinds()) {
    InkParams p;
    p.kernel = k;
    SCOPED_TRACE(inkwell::filters::to_string(k));
    expect_same_ink(wide_, gb, p);
  }
}

TEST_F(VectorIsaTest, SameInkOnRandomFacetsOfOddWidths) {
  size_t lines = 0;
  for (int w : {1, 3, 7, 9, 17, 61})
    for (KernelKind k : inkwell::test::all_kinds())
      for (int span : {1, 2, 3}) {
        const auto gb = random_scene(w, 29, static_cast<unsigned>(w * 31 + span));
        InkParams p;
        p.kernel = k;
        p.crease_span_px = span;
        p.crease_deg = 40;
        SCOPED_TRACE(std::to_string(w) + " px wide, " + inkwell::filters::to_string(k) + ", span " +
                     std::to_string(span));
        expect_same_ink(wide_, gb, p);
        InkMasks m;
        ASSERT_TRUE(inkwell::filters::detect_ink(gb, m, p).ok());
        for (const auto& l : m.lines) lines += inkwell::test::count_ones(l);
      }
  EXPECT_GT(lines, 1000u);  // the scenes do have lines of the types compared above
}

TEST_F(VectorIsaTest, SameErrorsOnNonFiniteInput) {
  auto gb = random_scene(45, 40, 7);
  gb.planes[inkwell::gbuffer::kNormal].at(33, 21, 1) = std::numeric_limits<float>::quiet_NaN();
  gb.planes[inkwell::gbuffer::kNormal].at(12, 30, 2) = 3e38f;  // finite; its smoothing overflows
  gb.planes[inkwell::gbuffer::kDepth].at(40, 9) = 1e-39f;      // 1/z overflows
  const InkParams crease_only = inkwell::test::ink_only({inkwell::filters::EdgeType::Crease});
  for (const InkParams& p : {InkParams{}, crease_only}) {
    std::string base_msg, wide_msg;
    run_with(VectorIsa::Baseline, gb, p, base_msg);
    EXPECT_FALSE(base_msg.empty());
    for (VectorIsa isa : wide_) {
      run_with(isa, gb, p, wide_msg);
      EXPECT_EQ(base_msg, wide_msg) << inkwell::filters::to_string(isa);
    }
  }
  // Creases read depth too (they stay off its jumps): with depth fine, the normal's error shows.
  gb.planes[inkwell::gbuffer::kDepth].at(40, 9) = gb.planes[inkwell::gbuffer::kDepth].at(39, 9);
  std::string crease_msg;
  run_with(VectorIsa::Baseline, gb, crease_only, crease_msg);
  EXPECT_NE(crease_msg.find("normal"), std::string::npos) << crease_msg;
}

TEST(VectorIsa, NamesAndFallback) {
  EXPECT_STREQ(inkwell::filters::to_string(VectorIsa::Baseline), "baseline");
  EXPECT_STREQ(inkwell::filters::to_string(VectorIsa::Avx2), "avx2");
  const VectorIsa before = inkwell::filters::vector_isa();
  EXPECT_EQ(inkwell::filters::set_vector_isa(VectorIsa::Baseline), VectorIsa::Baseline);
  EXPECT_EQ(inkwell::filters::vector_isa(), VectorIsa::Baseline);
  inkwell::filters::set_vector_isa(before);
}

}  // namespace
