// Kernel weights: published taps, names, and step_response against a brute-force step.
#include <inkwell/filters/kernels.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <inkwell/test/filters_test_util.h>

using inkwell::PlaneF;
using inkwell::filters::KernelKind;
using inkwell::filters::kernel_weights;

TEST(KernelWeights, MatchPublishedTaps) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    const auto k = kernel_weights(kind);
    const auto t = inkwell::test::published_taps(kind);
    ASSERT_EQ(k.derivative.size(), t.derivative.size());
    ASSERT_EQ(k.smoothing.size(), t.smoothing.size());
    for (size_t i = 0; i < t.derivative.size(); ++i) {
      EXPECT_EQ(k.derivative[i], t.derivative[i]);
      EXPECT_EQ(k.smoothing[i], t.smoothing[i]);
    }
    EXPECT_EQ(k.radius(), static_cast<int>(t.derivative.size() / 2));
  }
}

// By hand: sum(smoothing) * (sum of positive derivative taps).
TEST(KernelWeights, StepResponseHasTheHandDerivedValue) {
  EXPECT_EQ(kernel_weights(KernelKind::Sobel3).step_response, 4.f * 1.f);
  EXPECT_EQ(kernel_weights(KernelKind::Sobel5).step_response, 16.f * 3.f);
  EXPECT_EQ(kernel_weights(KernelKind::Scharr3).step_response, 16.f * 1.f);
  EXPECT_EQ(kernel_weights(KernelKind::Prewitt3).step_response, 3.f * 1.f);
}

// Filter a unit step (0 | 1) with the published taps in double precision, along x and
// along y; every pixel sees the step at another offset, and the largest |response|
// over all of them is step_response.
TEST(KernelWeights, StepResponseIsTheLargestResponseToAUnitStep) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    SCOPED_TRACE(inkwell::filters::to_string(kind));
    const auto t = inkwell::test::published_taps(kind);
    const int n = 12;
    for (bool along_x : {true, false}) {
      PlaneF step(n, n, 1, 0.f);
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) step.at(x, y) = (along_x ? x : y) >= n / 2 ? 1.f : 0.f;
      const auto g = along_x ? inkwell::test::correlate_ref(step, 0, t.derivative, t.smoothing)
                             : inkwell::test::correlate_ref(step, 0, t.smoothing, t.derivative);
      double largest = 0;
      for (double v : g) largest = std::max(largest, std::abs(v));
      EXPECT_EQ(largest, kernel_weights(kind).step_response);
    }
  }
}

TEST(KernelKind, NamesRoundTrip) {
  for (KernelKind kind : inkwell::test::all_kinds()) {
    KernelKind parsed = KernelKind::Sobel3;
    ASSERT_TRUE(inkwell::filters::parse_kernel_kind(inkwell::filters::to_string(kind), parsed));
    EXPECT_EQ(parsed, kind);
  }
  EXPECT_STREQ(inkwell::filters::to_string(KernelKind::Scharr3), "scharr3");
}

TEST(KernelKind, UnknownNameIsRejected) {
  KernelKind parsed = KernelKind::Sobel5;
  EXPECT_FALSE(inkwell::filters::parse_kernel_kind("sobel", parsed));
  EXPECT_FALSE(inkwell::filters::parse_kernel_kind("Sobel3", parsed));
  EXPECT_EQ(parsed, KernelKind::Sobel5);  // untouched
}
