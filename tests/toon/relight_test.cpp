// relight_cel / relight_gooch on a hand-built sphere G-buffer, against an independent
// double-precision evaluation of the same formulas.
#include <inkwell/toon/relight.h>

#include <gtest/gtest.h>

#include <cmath>

namespace inkwell::toon {
namespace {

// A unit sphere seen orthographically: view-space normal (u, v, sqrt(1 - u^2 - v^2)) inside
// the disc, background outside; material 1 on the left half, 2 on the right.
gbuffer::GBuffer sphere(int n) {
  gbuffer::GBuffer gb;
  gb.width = gb.height = n;
  PlaneF normal(n, n, 3, 0.f), material(n, n, 1, 0.f);
  gb.valid = Mask(n, n, 1, 0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double u = (x + 0.5) / n * 2 - 1, v = 1 - (y + 0.5) / n * 2, r2 = u * u + v * v;
      if (r2 >= 1) continue;
      normal.at(x, y, 0) = float(u), normal.at(x, y, 1) = float(v), normal.at(x, y, 2) = float(std::sqrt(1 - r2));
      material.at(x, y) = x < n / 2 ? 1.f : 2.f;
      gb.valid.at(x, y) = 1;
    }
  gb.planes[gbuffer::kNormal] = normal;
  gb.planes[gbuffer::kMaterialId] = material;
  gb.normal_space = gbuffer::NormalSpace::View;
  return gb;
}

TEST(RelightCel, BandsFollowTheLightOnASphere) {
  const gbuffer::GBuffer gb = sphere(64);
  CelParams cel;
  cel.tones = 2;
  cel.dark_below = 0.5f;
  RelightParams p;
  p.to_light = {0, 0, 2};  // normalised to the view axis: N.L = n_z
  p.base_color = {1, 1, 1};
  PlaneF out;
  ASSERT_TRUE(relight_cel(gb, cel, p, out).ok());
  int mismatches = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (!gb.valid.at(x, y)) {
        EXPECT_EQ(out.at(x, y, 3), 0.f);
        continue;
      }
      const double nz = gb.planes.at(gbuffer::kNormal).at(x, y, 2);
      const float expect = nz >= 0.5 ? 1.f : 0.4f;  // light 1 * kd, dark 0.4 * kd
      mismatches += std::fabs(out.at(x, y, 0) - expect) > 1e-6f;
      EXPECT_EQ(out.at(x, y, 3), 1.f);
    }
  EXPECT_EQ(mismatches, 0);
}

TEST(RelightCel, DarkAreaGrowsMonotonicallyWithTheThreshold) {
  const gbuffer::GBuffer gb = sphere(48);
  RelightParams p;
  p.to_light = {-1, 1, 1};
  int previous = -1;
  for (int t = -10; t <= 10; t += 2) {
    CelParams cel;
    cel.dark_below = t / 10.f;
    cel.highlight_at = 1;
    PlaneF out;
    ASSERT_TRUE(relight_cel(gb, cel, p, out).ok());
    int dark = 0;
    for (int i = 0; i < 48 * 48; ++i) dark += gb.valid.data[i] && out.data[i * 4] < 0.5f;  // dark = 0.4 * 0.8
    EXPECT_GE(dark, previous);
    previous = dark;
  }
}

TEST(RelightGooch, MaterialColoursAndIndependentFormula) {
  const gbuffer::GBuffer gb = sphere(32);
  RelightParams p;
  p.to_light = {1, 0, 0};
  p.material_colors[1] = {1, 0, 0};
  p.material_colors[2] = {0, 0, 1};
  PlaneF out;
  ASSERT_TRUE(relight_gooch(gb, GoochParams{}, p, out).ok());
  double worst = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      if (!gb.valid.at(x, y)) continue;
      const double nx = gb.planes.at(gbuffer::kNormal).at(x, y, 0);
      const double t = (1 + nx) / 2;
      const double kd[3] = {x < 16 ? 1.0 : 0.0, 0.0, x < 16 ? 0.0 : 1.0};
      const double tint[3] = {0.4 * t, 0.4 * t, 0.4 * (1 - t)};
      const double w = 0.2 * (1 - t) + 0.6 * t;
      for (int c = 0; c < 3; ++c) worst = std::fmax(worst, std::fabs(out.at(x, y, c) - (tint[c] + w * kd[c])));
    }
  EXPECT_LT(worst, 1e-5);
}

TEST(RelightGooch, HighlightNeedsACameraAndSaysSo) {
  gbuffer::GBuffer gb = sphere(16);
  GoochParams g;
  g.highlight = true;
  std::vector<std::string> notes;
  PlaneF out;
  ASSERT_TRUE(relight_gooch(gb, g, RelightParams{}, out, &notes).ok());
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("highlight off"), std::string::npos);
}

TEST(Relight, ZeroAndNanNormalsGiveFiniteColours) {
  gbuffer::GBuffer gb = sphere(8);
  PlaneF& n = gb.planes[gbuffer::kNormal];
  n.at(3, 3, 0) = n.at(3, 3, 1) = n.at(3, 3, 2) = 0.f;
  n.at(4, 4, 0) = std::nanf("");
  PlaneF out;
  ASSERT_TRUE(relight_gooch(gb, GoochParams{}, RelightParams{}, out).ok());
  for (float v : out.data) ASSERT_TRUE(std::isfinite(v));
  ASSERT_TRUE(relight_cel(gb, CelParams{}, RelightParams{}, out).ok());
  for (float v : out.data) ASSERT_TRUE(std::isfinite(v));
}

TEST(Relight, ErrorsNameWhatIsMissing) {
  gbuffer::GBuffer gb;
  gb.width = gb.height = 4;
  PlaneF out;
  Status s = relight_cel(gb, CelParams{}, RelightParams{}, out);
  EXPECT_NE(s.message().find("cel: needs the normal plane"), std::string::npos);
  RelightParams p;
  p.to_light = {0, 0, 0};
  s = relight_gooch(sphere(4), GoochParams{}, p, out);
  EXPECT_NE(s.message().find("to_light"), std::string::npos);
}

}  // namespace
}  // namespace inkwell::toon
