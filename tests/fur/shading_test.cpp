// The fur formulas against a double-precision reference written from the formulas in
// fur_shading.h (not from the GLSL), at the hard points.
//
// Tolerances: the code runs in float. Away from the hard points a unit vector, a dot or a
// cross product carries a few 1e-7 of rounding, so terms in [0, 1] agree within kTol = 1e-6.
// With an exponent P the relative error of sin^P grows like P times that of sin^2 (d x^P / x^P =
// P dx / x), so the comparisons scale the tolerance by max(1, P / 2).
#include <inkwell/fur/fur_shading.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace inkwell::fur {
namespace {

constexpr double kTol = 1e-6;
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

struct D3 {
  double x, y, z;
};
D3 d3(const Vec3f& v) { return {v[0], v[1], v[2]}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 unit(D3 a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
// sin^2 of the angle between a and b in double.
double sin2(D3 a, D3 b) {
  const D3 c = cross(unit(a), unit(b));
  return std::min(1.0, dot(c, c));
}
// The header's definitions, in double.
double ref_pow_sin2(double s2, double p) { return p == 0 ? 1.0 : std::pow(std::max(0.0, s2), p / 2); }
double ref_sin_power(double c, double p) { return ref_pow_sin2(1 - c * c, p); }
double ref_fin(D3 v, D3 n) { return std::max(0.0, 2 * std::sqrt(sin2(v, n)) - 1); }
double ref_lighting(D3 n, D3 l, D3 v, const FurLighting& p) {
  const D3 lu = unit(l), vu = unit(v);
  const D3 h{lu.x + vu.x, lu.y + vu.y, lu.z + vu.z};
  const double diffuse = p.kd * ref_pow_sin2(sin2(n, l), p.pd);
  if (dot(h, h) == 0) return diffuse;  // L = -V: no half vector, no specular
  return diffuse + p.ks * ref_pow_sin2(sin2(n, h), p.ps);
}
double tol(double p) { return kTol * std::max(1.0, p / 2); }

TEST(FurSinPower, MatchesTheReferenceOverCosinesAndExponents) {
  for (float p : {0.f, 1.f, 2.f, 7.5f, 64.f})
    for (float c : {-1.f, -0.999f, -0.5f, 0.f, 0.1f, 0.5f, 0.8660254f, 0.99f, 1.f})
      EXPECT_NEAR(sin_power(c, p), ref_sin_power(c, p), tol(p)) << "c " << c << " p " << p;
}

TEST(FurSinPower, HardPointsAreExact) {
  EXPECT_EQ(sin_power(1.f, 2.f), 0.f);   // N.L = +-1: sin = 0
  EXPECT_EQ(sin_power(-1.f, 2.f), 0.f);
  EXPECT_EQ(sin_power(0.f, 64.f), 1.f);  // N.L = 0: sin = 1 for any P
  EXPECT_EQ(sin_power(1.f, 0.f), 1.f);   // P = 0 is 1 even where the base is 0 (no pow(0, 0))
  EXPECT_EQ(sin_power(0.5f, 2.f), 0.75f);
  // A cosine a hair above 1 (rounding of a dot product) is sin = 0, not NaN.
  EXPECT_EQ(sin_power(1.0000001f, 2.f), 0.f);
  EXPECT_EQ(sin_power(-1.0000001f, 0.5f), 0.f);
}

TEST(FurSinPower, NonFiniteInputsGiveDefinedFiniteValues) {
  EXPECT_EQ(sin_power(kNaN, 2.f), 0.f);
  EXPECT_EQ(sin_power(kInf, 2.f), 0.f);
  EXPECT_EQ(sin_power(0.5f, kNaN), 0.f);
  EXPECT_EQ(sin_power(0.5f, kInf), 0.f);
  EXPECT_EQ(sin_power(0.5f, -kInf), 0.f);  // not finite: 0, like NaN
  EXPECT_EQ(sin_power(0.5f, -3.f), 1.f);   // finite exponents <= 0 are 1, as P = 0
  EXPECT_EQ(sin_power(kNaN, 0.f), 1.f);
}

TEST(FurLighting, TheLecturesTrigIdentityIsWrongAndNotWhatWeCompute) {
  // The lecture: K = Kd (1 - N.L)^(Pd/2). At N.L = 0.5, Pd = 2 that is 0.5; sin^2 = 0.75.
  const double n_dot_l = 0.5, pd = 2;
  const double lecture = std::pow(1 - n_dot_l, pd / 2);
  const double correct = std::pow(1 - n_dot_l * n_dot_l, pd / 2);
  ASSERT_NEAR(correct, 0.75, 1e-15);
  ASSERT_NEAR(lecture, 0.5, 1e-15);
  FurLighting p;
  p.kd = 1;
  p.pd = 2;
  p.ks = 0;
  // L at 60 degrees from N (cos 60 = 0.5).
  const float k = fur_lighting({0, 0, 1}, {0.8660254f, 0, 0.5f}, {0, 0, 1}, p);
  EXPECT_NEAR(k, correct, kTol);
  EXPECT_GT(std::fabs(k - lecture), 0.2);
}

TEST(FurLighting, MatchesTheReferenceAtTheHardPoints) {
  const Vec3f n{0, 0, 1};
  struct Case {
    const char* what;
    Vec3f l, v;
  };
  const Case cases[] = {
      {"L || N, V || N", {0, 0, 1}, {0, 0, 1}},
      {"L = -N", {0, 0, -1}, {0, 0, 1}},
      {"L _|_ N", {1, 0, 0}, {0, 0, 1}},
      {"L, V _|_ N", {1, 0, 0}, {0, 1, 0}},
      {"grazing V", {0.3f, 0.2f, 0.9f}, {1, 0, 1e-4f}},
      {"unnormalised", {3, -4, 12}, {-0.01f, 0.02f, 0.03f}},
      {"generic", {0.2f, -0.7f, 0.4f}, {-0.5f, 0.1f, 0.8f}},
  };
  for (float pd : {0.f, 1.f, 2.f, 64.f})
    for (float ps : {0.f, 1.f, 2.f, 64.f})
      for (const Case& c : cases) {
        FurLighting p;
        p.kd = 0.7f;
        p.pd = pd;
        p.ks = 0.3f;
        p.ps = ps;
        const double ref = ref_lighting(d3(n), d3(c.l), d3(c.v), p);
        EXPECT_NEAR(fur_lighting(n, c.l, c.v, p), ref, tol(std::max(pd, ps)))
            << c.what << " pd " << pd << " ps " << ps;
      }
}

TEST(FurLighting, NearlyParallelNAndLKeepTheSmallSine) {
  // N.L rounds to 1 in float here (angle 1e-4 rad: cos = 1 - 5e-9), but sin = 1e-4 is still
  // there: the cross product keeps it, 1 - (N.L)^2 from the float dot would give 0.
  FurLighting p;
  p.kd = 1;
  p.pd = 1;
  p.ks = 0;
  const Vec3f n{0, 0, 1}, l{1e-4f, 0, 1};
  EXPECT_NEAR(fur_lighting(n, l, n, p), std::sqrt(sin2(d3(n), d3(l))), 1e-9);
}

TEST(FurLighting, ZeroAndNonFiniteVectorsGiveNoTerm) {
  const FurLighting p;  // defaults: kd 0.8, pd 2, ks 0.2, ps 32
  const Vec3f n{0, 0, 1}, l{1, 0, 0}, zero{0, 0, 0};
  EXPECT_EQ(fur_lighting(zero, l, n, p), 0.f);
  EXPECT_EQ(fur_lighting(n, zero, n, p), 0.f);
  EXPECT_EQ(fur_lighting(n, {kNaN, 0, 1}, n, p), 0.f);
  EXPECT_EQ(fur_lighting({0, kInf, 1}, l, n, p), 0.f);
  // No eye vector, or L = -V (no half vector): the diffuse term alone (sin(N, L) = 1 here).
  EXPECT_NEAR(fur_lighting(n, l, zero, p), p.kd, kTol);
  EXPECT_NEAR(fur_lighting(n, l, {-1, 0, 0}, p), p.kd, kTol);
  EXPECT_NEAR(fur_lighting(n, l, {-2, 0, 0}, p), p.kd, kTol);
  EXPECT_NEAR(fur_lighting(n, l, {kNaN, 0, 0}, p), p.kd, kTol);
  // Tiny but representable vectors still have a direction: scaling them changes nothing.
  EXPECT_NEAR(fur_lighting({0, 0, 1e-20f}, {1e-20f, 0, 0}, {0, 0, 1e-20f}, p), fur_lighting(n, l, n, p), kTol);
  // NaN weights and exponents: finite.
  FurLighting bad;
  bad.kd = kNaN;
  bad.ps = kNaN;
  EXPECT_TRUE(std::isfinite(fur_lighting(n, l, n, bad)));
}

TEST(FurFinAlpha, MatchesTheReferenceAtTheHardPoints) {
  const Vec3f n{0, 0, 1};
  EXPECT_EQ(fin_alpha({0, 0, 1}, n), 0.f);   // V || N: seen face-on, no fin
  EXPECT_EQ(fin_alpha({0, 0, -1}, n), 0.f);
  EXPECT_NEAR(fin_alpha({1, 0, 0}, n), 1.0, kTol);  // V _|_ N: edge-on, full fin
  EXPECT_NEAR(fin_alpha({0, -5, 0}, n), 1.0, kTol);
  for (float z : {0.f, 0.1f, 0.3f, 0.5f, 0.7f, 0.866f, 0.9f, 1.f}) {
    const Vec3f v{std::sqrt(1 - z * z), 0, z};
    EXPECT_NEAR(fin_alpha(v, n), ref_fin(d3(v), d3(n)), kTol) << "V.N " << z;
  }
  EXPECT_NEAR(fin_alpha({0.3f, -0.2f, 0.1f}, {2, 1, -3}), ref_fin({0.3, -0.2, 0.1}, {2, 1, -3}), kTol);
}

TEST(FurFinAlpha, DotAHairAboveOneGivesZeroNotNaN) {
  // N slightly longer than unit and parallel to V: the unnormalised dot exceeds 1 in float.
  const Vec3f v{0.6f, 0.8f, 0.f};
  const Vec3f n{0.6f * 1.0000002f, 0.8f * 1.0000002f, 0.f};
  ASSERT_GT(v[0] * n[0] + v[1] * n[1], 1.f);
  EXPECT_EQ(fin_alpha(v, n), 0.f);
  // The same pair as N and L: sin(N, L) = 0, so no diffuse light, and no NaN.
  FurLighting p;
  p.ks = 0;
  EXPECT_EQ(fur_lighting(n, v, v, p), 0.f);
  EXPECT_EQ(sin_power(v[0] * n[0] + v[1] * n[1], 1.f), 0.f);
}

TEST(FurFinAlpha, ZeroAndNonFiniteVectorsGiveZero) {
  const Vec3f n{0, 0, 1};
  EXPECT_EQ(fin_alpha({0, 0, 0}, n), 0.f);
  EXPECT_EQ(fin_alpha({1, 0, 0}, {0, 0, 0}), 0.f);
  EXPECT_EQ(fin_alpha({kNaN, 0, 0}, n), 0.f);
  EXPECT_EQ(fin_alpha({1, 0, 0}, {0, 0, kInf}), 0.f);
  EXPECT_EQ(fin_alpha({1e-35f, 0, 0}, n), 0.f);  // below the 1e-30 "zero" threshold
}

TEST(FurShellShadow, RampsFromSMinAtTheSkinToOneAtTheTip) {
  const float s_min = 0.25f, d_max = 2.f;
  EXPECT_FLOAT_EQ(shell_shadow(0.f, d_max, s_min), 0.25f);
  EXPECT_FLOAT_EQ(shell_shadow(1.f, d_max, s_min), 0.625f);  // 0.25 + 0.5 * 0.75
  EXPECT_FLOAT_EQ(shell_shadow(2.f, d_max, s_min), 1.f);
  EXPECT_FLOAT_EQ(shell_shadow(5.f, d_max, s_min), 1.f);      // clamped to D_max
  EXPECT_FLOAT_EQ(shell_shadow(-1.f, d_max, s_min), 0.25f);   // clamped to 0
  EXPECT_FLOAT_EQ(shell_shadow(1.f, 0.f, s_min), 0.25f);      // D_max = 0: S_min
  EXPECT_FLOAT_EQ(shell_shadow(1.f, -3.f, s_min), 0.25f);
}

TEST(FurShellShadow, NonFiniteInputsGiveDefinedValues) {
  EXPECT_FLOAT_EQ(shell_shadow(kNaN, 2.f, 0.25f), 0.25f);
  EXPECT_FLOAT_EQ(shell_shadow(1.f, kNaN, 0.25f), 0.25f);
  EXPECT_FLOAT_EQ(shell_shadow(kInf, 2.f, 0.25f), 1.f);    // +Inf depth: the tip
  EXPECT_FLOAT_EQ(shell_shadow(-kInf, 2.f, 0.25f), 0.25f);  // -Inf: the skin
  EXPECT_FLOAT_EQ(shell_shadow(1.f, kInf, 0.25f), 0.25f);
  EXPECT_FLOAT_EQ(shell_shadow(1e-30f, 1e-38f, 0.25f), 0.25f);  // denormal D_max counts as 0 (GPUs flush it)
  EXPECT_FLOAT_EQ(shell_shadow(1.f, 2.f, kNaN), 0.5f);  // S_min NaN counts as 0
  EXPECT_FLOAT_EQ(shell_shadow(1.f, 2.f, 3.f), 1.f);    // S_min clamped to 1
}

TEST(FurShadingGlsl, EmbedsTheSharedText) {
  const std::string text = fur_shading_glsl();
  for (const char* fn : {"float fur_sin_power(float cos_angle, float p)", "float fur_fin_alpha(vec3 view_dir",
                         "float fur_lighting(vec3 n, vec3 l, vec3 v, float kd, float pd, float ks, float ps)",
                         "float fur_shell_shadow(float d, float d_max, float s_min)"})
    EXPECT_NE(text.find(fn), std::string::npos) << fn;
}

}  // namespace
}  // namespace inkwell::fur
