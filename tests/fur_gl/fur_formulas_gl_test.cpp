// The fur formulas of fur/shaders/fur_shading.glsl as GLSL evaluates them on this context
// (gl::evaluate_fur_formulas), against a double-precision reference written here from the
// formulas, and against the CPU's float build of the same text, at the hard points: V || N,
// V perpendicular to N, V.N = 1 + 1e-7, N.L = +-1 and 0, P = 0, 1, 2, 64, zero vectors. Runs
// on llvmpipe and again on softpipe (ctest fur_gl_softpipe), whose pow(0, 0) differs.
#include <inkwell/fur/fur_shading.h>
#include <inkwell/gl/fur_pass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <inkwell/test/gl_test_context.h>

namespace gl = inkwell::gl;
namespace fur = inkwell::fur;

namespace {

using V3 = fur::Vec3f;

// Reference in double, from the formulas (fur_shading.h): unit vectors, |sin| from the cross
// product, sin^P = (1 - c^2)^(P/2) with the base clamped, P = 0 -> 1, zero vectors -> 0.
double len(const V3& a) { return std::sqrt(double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]); }
double cosine(const V3& a, const V3& b) {
  const double la = len(a), lb = len(b);
  if (!(la > 0) || !(lb > 0)) return 2;  // marker: undefined
  return (double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2]) / (la * lb);
}
double ref_sin_power(double c, double p) {
  if (p <= 0) return 1;
  return std::pow(std::clamp(1 - c * c, 0.0, 1.0), 0.5 * p);
}
double ref_fin_alpha(const V3& v, const V3& n) {
  const double c = cosine(v, n);
  if (c > 1.5) return 0;
  const double s = std::sqrt(std::clamp(1 - c * c, 0.0, 1.0));
  return std::max(0.0, 2 * s - 1);
}
double ref_lighting(const V3& n, const V3& l, const V3& v, const fur::FurLighting& k) {
  double out = 0;
  const double cl = cosine(n, l);
  if (cl <= 1.5) out += k.kd * ref_sin_power(cl, k.pd);
  const double lv = len(v), ll = len(l);
  if (lv > 0 && ll > 0) {
    const V3 h{float(l[0] / ll + v[0] / lv), float(l[1] / ll + v[1] / lv), float(l[2] / ll + v[2] / lv)};
    const double ch = cosine(n, h);
    if (ch <= 1.5) out += k.ks * ref_sin_power(ch, k.ps);
  }
  return out;
}
double ref_shadow(double d, double dmax, double smin) {
  if (!(dmax > 0)) return smin;
  return std::clamp(d, 0.0, dmax) * (1 - smin) / dmax + smin;
}

std::vector<gl::FurFormulaCase> hard_cases() {
  std::vector<gl::FurFormulaCase> cs;
  const float tiny = 1e-7f;
  const V3 z{0, 0, 1}, x{1, 0, 0}, zero{0, 0, 0};
  // V.N = 1 + 1e-7 in float: N a hair longer than unit along V.
  const V3 z_long{0, 0, 1.f + tiny};
  const V3 diag{0.6f, 0, 0.8f};
  const struct {
    V3 n, l, v;
  } geo[] = {{z, z, z}, {z, x, x}, {z, x, z}, {z_long, z, z}, {z, {0, 0, -1}, diag}, {diag, z, x},
             {zero, z, z}, {z, zero, z}, {z, z, zero}, {z, {0, 0, -1}, z}};
  const float powers[] = {0, 1, 2, 64};
  for (const auto& g : geo) {
    for (float p : powers) {
      gl::FurFormulaCase c;
      c.n = g.n, c.l = g.l, c.v = g.v;
      c.lighting = {0.8f, p, 0.2f, p};
      c.cos_angle = static_cast<float>(std::min(cosine(g.n, g.l), 1.0));
      c.p = p;
      c.d = 0.25f * p / 64.f;
      c.d_max = 0.25f;
      c.s_min = 0.3f;
      cs.push_back(c);
    }
  }
  // sin_power exactly at the ends and above 1 (base clamped): c = -1, 0, 1, 1 + 1e-7.
  for (float c0 : {-1.f, 0.f, 1.f, 1.f + tiny, -1.f - tiny}) {
    for (float p : powers) {
      gl::FurFormulaCase c;
      c.cos_angle = c0;
      c.p = p;
      cs.push_back(c);
    }
  }
  // Shadow beyond both ends and with D_max = 0.
  for (float d : {-1.f, 0.f, 0.125f, 0.25f, 2.f}) {
    gl::FurFormulaCase c;
    c.d = d, c.d_max = 0.25f, c.s_min = 0.3f;
    cs.push_back(c);
  }
  gl::FurFormulaCase c0;
  c0.d = 0.1f, c0.d_max = 0, c0.s_min = 0.4f;
  cs.push_back(c0);
  return cs;
}

// Tolerance: float evaluation of a double formula, a few ulps of values <= 1. Measured on
// llvmpipe: lighting 4.3e-8, fin alpha 3.8e-8, sin^P 2.0e-8, shadow 3.0e-8; softpipe printed
// by the same test. 1e-6 leaves ~20x for another driver's pow/sqrt while catching any formula
// slip (the lecture's wrong form is off by 0.25 at N.L = 0.5, P = 2).
constexpr double kTolLighting = 1e-6, kTolOther = 1e-6;

}  // namespace

TEST(FurFormulasGl, GlslAndCpuMatchDoubleReferenceAtHardPoints) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  const std::vector<gl::FurFormulaCase> cs = hard_cases();
  std::vector<std::array<float, 4>> got;
  const inkwell::Status st = gl::evaluate_fur_formulas(*ctx, cs, got);
  ASSERT_TRUE(st.ok()) << st.message();
  ASSERT_EQ(got.size(), cs.size());
  double worst[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < cs.size(); ++i) {
    const gl::FurFormulaCase& c = cs[i];
    const double ref[4] = {ref_lighting(c.n, c.l, c.v, c.lighting), ref_fin_alpha(c.v, c.n),
                           ref_sin_power(c.cos_angle, c.p), ref_shadow(c.d, c.d_max, c.s_min)};
    const double cpu[4] = {fur::fur_lighting(c.n, c.l, c.v, c.lighting), fur::fin_alpha(c.v, c.n),
                           fur::sin_power(c.cos_angle, c.p), fur::shell_shadow(c.d, c.d_max, c.s_min)};
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(std::isfinite(got[i][k])) << "case " << i << " output " << k;
      const double tol = k == 0 ? kTolLighting : kTolOther;
      EXPECT_NEAR(got[i][k], ref[k], tol) << "GLSL, case " << i << " output " << k;
      EXPECT_NEAR(cpu[k], ref[k], tol) << "CPU, case " << i << " output " << k;
      worst[k] = std::max(worst[k], std::abs(got[i][k] - ref[k]));
    }
  }
  std::printf("[fur formulas] %s: %zu cases, max |GLSL - double|: lighting %.2e, fin alpha %.2e, sin^P %.2e, "
              "shadow %.2e\n", ctx->renderer().c_str(), cs.size(), worst[0], worst[1], worst[2], worst[3]);
}

TEST(FurFormulasGl, PowerZeroIsOneOnEveryDriver) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  gl::FurFormulaCase c;
  c.cos_angle = 1;  // base 1 - c^2 = 0: pow(0, 0) would be 0 on llvmpipe and 1 on softpipe
  c.p = 0;
  std::vector<std::array<float, 4>> got;
  ASSERT_TRUE(gl::evaluate_fur_formulas(*ctx, {c}, got).ok());
  EXPECT_EQ(got[0][2], 1.f);
}

TEST(FurFormulasGl, FinAlphaAtGrazingAndHeadOn) {
  gl::Context* ctx = inkwell::test::test_context();
  ASSERT_NE(ctx, nullptr);
  gl::FurFormulaCase head_on, grazing, above_one;
  head_on.v = {0, 0, 1}, head_on.n = {0, 0, 1};      // V || N: the fin is seen edge-on: 0
  grazing.v = {1, 0, 0}, grazing.n = {0, 0, 1};      // V perpendicular to N: silhouette: 1
  above_one.v = {0, 0, 1}, above_one.n = {0, 0, 1.0000001f};
  std::vector<std::array<float, 4>> got;
  ASSERT_TRUE(gl::evaluate_fur_formulas(*ctx, {head_on, grazing, above_one}, got).ok());
  EXPECT_EQ(got[0][1], 0.f);
  EXPECT_NEAR(got[1][1], 1.f, 1e-6);
  EXPECT_EQ(got[2][1], 0.f);
}
