// Sobel-kin filters on the hard inputs: constants, unit steps, 1x1 / 1xN / Nx1 planes, NaN and
// Inf. CPU (filters::sobel) and, in GL builds, GLSL (gl::sobel_gl) against a double-precision
// correlation written here from the published taps (replicate border).
#include <inkwell/filters/kernels.h>
#include <inkwell/filters/packed_format.h>
#include <inkwell/filters/sobel.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "hard_case.h"
#include "stability_util.h"

#ifdef INKWELL_STABILITY_HAVE_GL
#include <inkwell/gl/sobel_gl.h>
#endif

namespace inkwell::stability {
namespace {

using filters::KernelKind;

struct Taps {
  KernelKind kind;
  std::vector<double> d, s;  // derivative, smoothing, as published
};
// Sobel (1968), Sobel 5x5, Scharr (2000), Prewitt (1970).
const Taps kTaps[] = {{KernelKind::Sobel3, {-1, 0, 1}, {1, 2, 1}},
                      {KernelKind::Sobel5, {-1, -2, 0, 2, 1}, {1, 4, 6, 4, 1}},
                      {KernelKind::Scharr3, {-1, 0, 1}, {3, 10, 3}},
                      {KernelKind::Prewitt3, {-1, 0, 1}, {1, 1, 1}}};

double sum_abs(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += std::abs(x);
  return s;
}
/// sum(smoothing) * sum(positive derivative taps): the response to a unit step (kernels.h).
double step_response(const Taps& t) {
  double pos = 0;
  for (double x : t.d) pos += x > 0 ? x : 0;
  return sum_abs(t.s) * pos;
}

/// gx (along_x = d, along_y = s) or gy of channel c, brute force, replicate border, double.
double correlate(const PlaneF& p, int c, int x, int y, const std::vector<double>& ax, const std::vector<double>& ay) {
  const int r = static_cast<int>(ax.size() / 2);
  double sum = 0;
  for (int j = -r; j <= r; ++j)
    for (int i = -r; i <= r; ++i)
      sum += ay[j + r] * ax[i + r] * p.at(std::clamp(x + i, 0, p.width - 1), std::clamp(y + j, 0, p.height - 1), c);
  return sum;
}

using Filter = std::function<Status(const PlaneF&, PlaneF&, PlaneF&, const filters::SobelParams&)>;

/// The backends this build has: the CPU, and the GLSL twin in GL builds.
std::vector<std::pair<const char*, Filter>> backends() {
  std::vector<std::pair<const char*, Filter>> b;
  b.push_back({"cpu", [](const PlaneF& s, PlaneF& gx, PlaneF& gy, const filters::SobelParams& p) {
                 return filters::sobel(s, gx, gy, p);
               }});
#ifdef INKWELL_STABILITY_HAVE_GL
  b.push_back({"gl", [](const PlaneF& s, PlaneF& gx, PlaneF& gy, const filters::SobelParams& p) {
                 gl::Context* ctx = test::test_context();
                 if (!ctx) return Status::internal_error("no GL context");
                 return gl::sobel_gl(*ctx, s, gx, gy, p);
               }});
#endif
  return b;
}

/// Every backend x kernel x normalize: |g - reference| <= tol(reference, taps) for gx and gy.
void expect_reference(const PlaneF& src, const std::function<double(const Taps&, bool, double)>& tol) {
  for (const auto& [backend, filter] : backends())
    for (const Taps& t : kTaps)
      for (bool normalize : {false, true}) {
        SCOPED_TRACE(std::string(backend) + " " + filters::to_string(t.kind) + (normalize ? " normalized" : ""));
        // The library's weights are the published ones (else every reference below is moot).
        const filters::SeparableKernel k = filters::kernel_weights(t.kind);
        ASSERT_EQ(std::vector<double>(k.derivative.begin(), k.derivative.end()), t.d);
        ASSERT_EQ(std::vector<double>(k.smoothing.begin(), k.smoothing.end()), t.s);
        PlaneF gx, gy;
        const Status st = filter(src, gx, gy, {t.kind, filters::Border::Replicate, normalize});
        ASSERT_TRUE(st.ok()) << st.message();
        ASSERT_TRUE(gx.same_size(src.width, src.height) && gx.channels == src.channels);
        const double div = normalize ? step_response(t) : 1.0;
        for (int c = 0; c < src.channels; ++c)
          for (int y = 0; y < src.height; ++y)
            for (int x = 0; x < src.width; ++x) {
              const double rx = correlate(src, c, x, y, t.d, t.s) / div;
              const double ry = correlate(src, c, x, y, t.s, t.d) / div;
              ASSERT_LE(std::abs(gx.at(x, y, c) - rx), tol(t, normalize, rx)) << "gx at " << x << "," << y;
              ASSERT_LE(std::abs(gy.at(x, y, c) - ry), tol(t, normalize, ry)) << "gy at " << x << "," << y;
            }
      }
}

}  // namespace

void sobel_constant_plane() {
  const float c = 0.7f;
  const PlaneF src(17, 9, 3, c);
  // CPU: exactly 0 (OpenCV pairs the antisymmetric taps, w (v - v) = 0). GLSL sums the taps in
  // order: bounded by the rounding of an n-term sum, 4 n u sum|w v| (Higham), the exact value 0.
  expect_reference(src, [&](const Taps& t, bool normalize, double) {
    return 4.0 * t.d.size() * kU * sum_abs(t.d) * sum_abs(t.s) * c / (normalize ? step_response(t) : 1);
  });
  PlaneF gx, gy;
  for (const Taps& t : kTaps) {
    ASSERT_TRUE(filters::sobel(src, gx, gy, {t.kind, filters::Border::Replicate, false}).ok());
    for (size_t i = 0; i < gx.data.size(); ++i) ASSERT_TRUE(gx.data[i] == 0.f && gy.data[i] == 0.f) << "cpu " << i;
  }
}

void sobel_unit_step() {
  // 0 left of column 8, 1 from it on: every product and partial sum is a small integer, exact in
  // float in any order, so unnormalized results must equal the reference exactly.
  const int w = 17, h = 9;
  PlaneF src(w, h, 1, 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 8; x < w; ++x) src.at(x, y) = 1.f;
  expect_reference(src,
                   [](const Taps&, bool normalize, double ref) { return normalize ? 2 * kU * std::abs(ref) : 0.0; });
  // The largest normalized response, on the pixels next to the step, is 1 (kernels.h).
  for (const Taps& t : kTaps) {
    PlaneF gx, gy;
    ASSERT_TRUE(filters::sobel(src, gx, gy, {t.kind, filters::Border::Replicate, true}).ok());
    EXPECT_NEAR(gx.at(7, 4), 1.f, 2 * kU) << filters::to_string(t.kind);
    EXPECT_NEAR(gx.at(8, 4), 1.f, 2 * kU) << filters::to_string(t.kind);
    EXPECT_EQ(*std::max_element(gx.data.begin(), gx.data.end()), gx.at(7, 4));
  }
}

void sobel_tiny_sizes() {
  // A ramp 0.25 i along the long side: dyadic values, exact sums, reference equality is exact.
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 23}, std::pair{23, 1}, std::pair{2, 1}, std::pair{1, 2}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    PlaneF src(w, h, 1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) src.at(x, y) = 0.25f * (x + y);
    expect_reference(src,
                     [](const Taps&, bool normalize, double ref) { return normalize ? 2 * kU * std::abs(ref) : 0.0; });
  }
}

void sobel_rejects_non_finite() {
  for (float bad : {kNaN, kInf, -kInf}) {
    PlaneF src(9, 5, 2, 1.f);
    src.at(3, 2, 1) = bad;
    for (const auto& [backend, filter] : backends()) {
      SCOPED_TRACE(std::string(backend) + " " + std::to_string(bad));
      PlaneF gx(1, 1, 1, 42.f), gy(1, 1, 1, 42.f);
      const Status st = filter(src, gx, gy, {});
      ASSERT_FALSE(st.ok());
      EXPECT_EQ(st.kind(), ErrorKind::Input) << st.message();
      EXPECT_NE(st.message().find("(3, 2)"), std::string::npos) << st.message();
      EXPECT_EQ(gx.data, std::vector<float>{42.f}) << "outputs unchanged on error";
    }
  }
}

void sobel_cancellation_parity() {
  // 1000 + u, u in [-1, 1) from a fixed LCG: the gradients are ~1 while each term is ~1e3, the
  // case where float rounding shows. CPU and GLSL must both lie within Higham's bound of the
  // double correlation: |g - exact| <= 4 n u sum|w v| (n taps per pass), here with |v| <= 1001.
  PlaneF src(17, 9, 4);
  std::uint32_t state = 12345;
  for (float& v : src.data) {
    state = state * 1664525u + 1013904223u;
    v = 1000.f + float(state >> 8) / float(1u << 23) - 1.f;
  }
  expect_reference(src, [](const Taps& t, bool normalize, double) {
    return 4.0 * t.d.size() * kU * sum_abs(t.d) * sum_abs(t.s) * 1001.0 / (normalize ? step_response(t) : 1);
  });
}

void packed_zero_normal_and_background() {
  // 4x1: a valid pixel with a zero normal (depth 2), +z (depth 4), background (1e10), +x (depth 2).
  // Codec by hand (packed_format.h), N = 255 | 65535: a zero component codes round(N/2) = (N+1)/2,
  // decoding 2 code / N - 1 = 1/N; a vector that short (sqrt3/N) is left as decoded, not
  // renormalised. Depth range from the data: near 2 -> code N -> 1/z = 1/2, far 4 -> code 0 ->
  // 1/4: both ends exact. Background: valid copied, normal (0,0,0), depth 0.
  gbuffer::GBuffer gb;
  gb.width = 4, gb.height = 1;
  PlaneF n(4, 1, 3, 0.f), d(4, 1, 1, 2.f);
  n.at(1, 0, 2) = 1.f, n.at(3, 0, 0) = 1.f;
  d.at(1, 0) = 4.f, d.at(2, 0) = 1e10f;
  gb.planes[gbuffer::kNormal] = n;
  gb.planes[gbuffer::kDepth] = d;
  ASSERT_TRUE(gbuffer::finalize_gbuffer(gb).ok());
  ASSERT_EQ(gb.valid.data, (std::vector<std::uint8_t>{1, 1, 0, 1}));
  for (auto [f, big_n] :
       {std::pair{filters::GBufferFormat::Rgba8, 255.0}, std::pair{filters::GBufferFormat::Rgba16, 65535.0}}) {
    SCOPED_TRACE(filters::to_string(f));
    gbuffer::GBuffer out;
    const Status st = filters::quantize_through(gb, f, out);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(out.valid.data, gb.valid.data);
    const PlaneF& on = out.planes.at(gbuffer::kNormal);
    const PlaneF& od = out.planes.at(gbuffer::kDepth);
    EXPECT_EQ(non_finite(on) + non_finite(od), 0u);
    const double low = 1 / big_n;  // (N + 1) / N - 1
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(on.at(0, 0, k), low, 1e-7) << "zero normal stays short";
      EXPECT_EQ(on.at(2, 0, k), 0.f) << "background normal";
    }
    const double len = std::sqrt(1 + 2 * low * low);  // (1/N, 1/N, 1) renormalised
    EXPECT_NEAR(on.at(1, 0, 0), low / len, 1e-7);
    EXPECT_NEAR(on.at(1, 0, 2), 1 / len, 1e-7);
    EXPECT_NEAR(on.at(3, 0, 0), 1 / len, 1e-7);
    EXPECT_EQ(od.at(0, 0), 2.f);
    EXPECT_EQ(od.at(1, 0), 4.f);
    EXPECT_EQ(od.at(2, 0), 0.f);
    EXPECT_EQ(od.at(3, 0), 2.f);
  }
}

}  // namespace inkwell::stability
