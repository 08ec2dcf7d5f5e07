// Fur hard cases: the shared formulas (fur_shading.glsl) at the points where they break if written
// naively (V || N, V perpendicular to N, V.N = 1 + 1e-7, N.L = +-1, P = 0, zero and NaN vectors,
// shadow beyond its ends) on the CPU and, in GL builds, as GLSL evaluates them; and the fur pass on
// an empty scene, a mesh without edges and degenerate triangles.
#include <inkwell/fur/fur_shading.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "hard_case.h"
#include "stability_util.h"

#ifdef INKWELL_STABILITY_HAVE_GL
#include <inkwell/gl/fur_pass.h>

#include <inkwell/test/render_test_util.h>
#endif

namespace inkwell::stability {
namespace {

using fur::Vec3f;

struct FurRow {
  const char* what;
  Vec3f n, l, v;
  float p;               // both exponents
  double lighting, fin;  // expected K (kd 0.8, ks 0.2) and fin alpha, by hand
};

// K = 0.8 sin(N,L)^P + 0.2 sin(N,H)^P, H = unit(L + V); fin = max(0, 2|sin(V,N)| - 1).
// sin^0 = 1 whatever the angle (P = 0 explicitly, no pow(0, 0)); zero vectors give no term.
// "N.L=-1, P=64": L = -N, so sin(N,L) = 0; L + V = (0.6, 0, -0.2), |L + V| = sqrt(0.4), N.H =
// -0.2/sqrt(0.4), cos^2 = 0.1, sin^64 = 0.9^32 = 0.0343368382029251 (Python); fin: |sin(V,N)| = 0.6
// gives 2 * 0.6 - 1 = 0.2.
constexpr double kNLMinus1 = 0.2 * 0.034336838202925124;
const FurRow kRows[] = {
    {"N=L=V, P=2", {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, 2, 0, 0},                        // sin = 0 both terms; V || N
    {"N=L=V, P=0", {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, 0, 1.0, 0},                      // 0.8 + 0.2
    {"L=V perp N, P=2", {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, 2, 1.0, 1},                 // sin = 1 both; V perp N: 1
    {"L perp N, V=N, P=2", {0, 0, 1}, {1, 0, 0}, {0, 0, 1}, 2, 0.8 + 0.2 * 0.5, 0},  // H at 45 deg: sin^2 = 1/2
    {"N.L=-1, P=64", {0, 0, 1}, {0, 0, -1}, {0.6f, 0, 0.8f}, 64, kNLMinus1, 2 * 0.6 - 1},
    {"V.N=1+1e-7", {0, 0, 1.0000001f}, {0, 0, 1}, {0, 0, 1}, 1, 0, 0},  // |N| > 1: sin must not be NaN
    {"zero N", {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, 2, 0, 0},
    {"zero L", {0, 0, 1}, {0, 0, 0}, {0, 0, 1}, 2, 0, 0},
    {"zero V (no H), fin 0", {0, 0, 1}, {1, 0, 0}, {0, 0, 0}, 2, 0.8, 0},
    {"L = -V (no H)", {1, 0, 0}, {0, 0, 1}, {0, 0, -1}, 2, 0.8, 1},
    {"NaN N", {kNaN, 0, 1}, {0, 0, 1}, {0, 0, 1}, 2, 0, 0},
    {"Inf L", {0, 0, 1}, {kInf, 0, 0}, {0, 0, 1}, 2, 0, 0},
};

struct ShadowRow {
  float d, d_max, s_min;
  double want;  // S = clamp(D, 0, Dmax) (1 - Smin) / Dmax + Smin; Smin when Dmax <= 0
};
const ShadowRow kShadow[] = {{0, 0.25f, 0.3f, 0.3},    {0.25f, 0.25f, 0.3f, 1.0}, {0.125f, 0.25f, 0.3f, 0.65},
                             {-1, 0.25f, 0.3f, 0.3},   {2, 0.25f, 0.3f, 1.0},     {0.1f, 0, 0.4f, 0.4},
                             {kInf, 0.25f, 0.3f, 1.0}, {kNaN, 0.25f, 0.3f, 0.3}};

}  // namespace

void fur_formulas_hard_points() {
  const double tol = 1e-6;  // float evaluation of values <= 1: a few ulps; the lecture's wrong form is off by 0.25
  for (const FurRow& r : kRows) {
    const fur::FurLighting k{0.8f, r.p, 0.2f, r.p};
    EXPECT_NEAR(fur::fur_lighting(r.n, r.l, r.v, k), r.lighting, tol) << "cpu " << r.what;
    EXPECT_NEAR(fur::fin_alpha(r.v, r.n), r.fin, tol) << "cpu " << r.what;
  }
  // sin^P of a cosine: base 1 - c^2 clamped to [0, 1], so c = +-1 and |c| a hair above 1 give 0
  // (P > 0) and P = 0 gives 1; NaN/Inf c counts as sin = 0.
  const std::pair<float, float> sp[] = {{1.f, 2.f}, {-1.f, 2.f}, {1.0000001f, 2.f}, {0.f, 2.f},
                                        {1.f, 0.f}, {0.5f, 2.f}, {kNaN, 2.f}};
  const double sp_want[] = {0, 0, 0, 1, 1, 0.75, 0};
  for (size_t i = 0; i < std::size(sp); ++i)
    EXPECT_NEAR(fur::sin_power(sp[i].first, sp[i].second), sp_want[i], tol) << "sin_power " << i;
  for (const ShadowRow& s : kShadow)
    EXPECT_NEAR(fur::shell_shadow(s.d, s.d_max, s.s_min), s.want, tol) << "shadow " << s.d << " " << s.d_max;
#ifdef INKWELL_STABILITY_HAVE_GL
  gl::Context* ctx = test::test_context();
  ASSERT_NE(ctx, nullptr);
  std::vector<gl::FurFormulaCase> cs;
  for (const FurRow& r : kRows) {
    gl::FurFormulaCase c;
    c.n = r.n, c.l = r.l, c.v = r.v;
    c.lighting = {0.8f, r.p, 0.2f, r.p};
    cs.push_back(c);
  }
  for (const auto& [c0, p] : sp) {
    gl::FurFormulaCase c;
    c.cos_angle = c0, c.p = p;
    cs.push_back(c);
  }
  for (const ShadowRow& s : kShadow) {
    gl::FurFormulaCase c;
    c.d = s.d, c.d_max = s.d_max, c.s_min = s.s_min;
    cs.push_back(c);
  }
  std::vector<std::array<float, 4>> got;
  const Status st = gl::evaluate_fur_formulas(*ctx, cs, got);
  ASSERT_TRUE(st.ok()) << st.message();
  ASSERT_EQ(got.size(), cs.size());
  for (const auto& g : got)
    for (float v : g) ASSERT_TRUE(std::isfinite(v));
  size_t i = 0;
  for (; i < std::size(kRows); ++i) {
    EXPECT_NEAR(got[i][0], kRows[i].lighting, tol) << "glsl " << kRows[i].what;
    EXPECT_NEAR(got[i][1], kRows[i].fin, tol) << "glsl " << kRows[i].what;
  }
  for (size_t j = 0; j < std::size(sp); ++j, ++i) EXPECT_NEAR(got[i][2], sp_want[j], tol) << "glsl sin_power " << j;
  for (const ShadowRow& s : kShadow) EXPECT_NEAR(got[i++][3], s.want, tol) << "glsl shadow " << s.d << " " << s.d_max;
#endif
}

#ifdef INKWELL_STABILITY_HAVE_GL
void fur_pass_hard_meshes() {
  gl::Context* ctx = test::test_context();
  ASSERT_NE(ctx, nullptr);
  const gbuffer::Camera cam = test::simple_camera(64, 48, 50);
  gl::FurPassParams p;
  p.shells = 8;
  p.length = 0.15f;
  p.texture_scale = 1.5f;
  // A quad plus zero-area triangles: finite, some fur. An empty scene and a mesh without
  // triangles: nothing drawn (coverage 0), no fins, no error.
  scene::TriangleMesh deg = test::quad(-1, 1, -1, 1, -5);
  for (float v : {0.f, 0.f, -5.f, 0.5f, 0.f, -5.f, 1.f, 0.f, -5.f, 0.3f, 0.3f, -5.f}) deg.positions.push_back(v);
  for (std::uint32_t i : {4u, 5u, 6u, 7u, 7u, 7u}) deg.indices.push_back(i);
  for (int k = 0; k < 2; ++k) deg.object_id.push_back(1), deg.material_id.push_back(1);
  scene::TriangleMesh zero_n = test::quad(-1, 1, -1, 1, -5);
  zero_n.corner_normals.assign(18, 0.f);
  const std::vector<std::tuple<const char*, scene::Scene, bool>> cases = {
      {"degenerate", test::scene_of({deg}), true},
      {"zero corner normals", test::scene_of({zero_n}), true},
      {"empty scene", scene::Scene{}, false},
      {"mesh without triangles", test::scene_of({scene::TriangleMesh{}}), false}};
  for (const auto& [what, s, drawn] : cases) {
    SCOPED_TRACE(what);
    gl::FurResult r;
    const Status st = gl::render_fur(*ctx, s, cam, p, r);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(non_finite(r.color) + non_finite(r.coverage) + non_finite(r.gbuffer), 0u);
    double sum = 0;
    for (float v : r.coverage.data) {
      EXPECT_TRUE(v >= 0.f && v <= 1.f) << v;
      sum += v;
    }
    if (drawn) {
      EXPECT_GT(sum, 0.0);
    } else {
      EXPECT_EQ(sum, 0.0);
      EXPECT_EQ(r.fin_edges, 0u);
    }
  }
}
#endif

}  // namespace inkwell::stability
