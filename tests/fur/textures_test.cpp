// Shell and fin textures: reproducibility, ranges, monotonicity in h, analytic coverage of a
// hand-placed strand, toroidal wrap, agreement with a brute-force reference, the counters.
#include "fur_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace inkwell::fur {
namespace {

using test::hand_strands;
using test::same_bits;

Strands seeded(std::uint64_t seed, int size = 32) {
  StrandParams p;
  p.seed = seed;
  p.texture_size = size;
  p.density = 0.3f;
  p.thickness_texels = 1.7f;
  Strands s;
  EXPECT_TRUE(make_strands(p, s).ok());
  return s;
}

TEST(ShellStack, SameSeedIsBitIdenticalAcrossRunsAndEqualsSerialShellTextures) {
  const int shells = 7;
  std::vector<PlaneF> a, b;
  ASSERT_TRUE(shell_stack(seeded(9), shells, 0.4f, a).ok());
  ASSERT_TRUE(shell_stack(seeded(9), shells, 0.4f, b).ok());
  ASSERT_EQ(a.size(), static_cast<size_t>(shells + 1));
  ASSERT_EQ(b.size(), a.size());
  const Strands s = seeded(9);
  for (int i = 0; i <= shells; ++i) {
    EXPECT_TRUE(same_bits(a[i], b[i])) << "level " << i;
    PlaneF serial;
    ASSERT_TRUE(shell_texture(s, static_cast<float>(i) / static_cast<float>(shells), 0.4f, serial).ok());
    EXPECT_TRUE(same_bits(a[i], serial)) << "level " << i;
  }
}

TEST(ShellStack, TheLevelsOfNShellsAreAmongThoseOf2NAndTheLastIsEmpty) {
  const Strands s = seeded(21);
  std::vector<PlaneF> n, n2;
  ASSERT_TRUE(shell_stack(s, 5, 0.4f, n).ok());
  ASSERT_TRUE(shell_stack(s, 10, 0.4f, n2).ok());
  ASSERT_EQ(n.size(), 6u);
  ASSERT_EQ(n2.size(), 11u);
  for (int i = 0; i <= 5; ++i) EXPECT_TRUE(same_bits(n[i], n2[2 * i])) << "level " << i;
  EXPECT_FALSE(same_bits(n[1], n2[1]));
  // h = 1: every strand has ended (lengths <= 1).
  for (size_t p = 0; p < n.back().pixel_count(); ++p) ASSERT_EQ(n.back().data[p * 4 + 3], 0.f);
  double below_tip = 0;
  for (size_t p = 0; p < n[4].pixel_count(); ++p) below_tip += n[4].data[p * 4 + 3];
  EXPECT_GT(below_tip, 0);  // h = 0.8: the longer strands still show
}

TEST(ShellStack, DifferentSeedsGiveDifferentShells) {
  std::vector<PlaneF> a, b;
  ASSERT_TRUE(shell_stack(seeded(1), 3, 0.4f, a).ok());
  ASSERT_TRUE(shell_stack(seeded(2), 3, 0.4f, b).ok());
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(same_bits(a[i], b[i])) << "level " << i;  // level 3, h = 1, is empty in both
}

TEST(ShellStack, AlphaIsFiniteInRangeAndTheSkinIsOpaque) {
  std::vector<PlaneF> stack;
  const float skin = 0.35f;
  ASSERT_TRUE(shell_stack(seeded(5), 6, skin, stack).ok());
  int bare_skin = 0;
  for (size_t l = 0; l < stack.size(); ++l) {
    const PlaneF& t = stack[l];
    ASSERT_EQ(t.width, 32);
    ASSERT_EQ(t.height, 32);
    ASSERT_EQ(t.channels, 4);
    for (size_t p = 0; p < t.pixel_count(); ++p) {
      const float* px = &t.data[p * 4];
      for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(px[c]) && px[c] >= 0 && px[c] <= 1) << l << " " << p;
      EXPECT_EQ(px[0], px[1]);
      EXPECT_EQ(px[1], px[2]);
      if (l == 0) {
        EXPECT_EQ(px[3], 1.f);
        bare_skin += px[0] == skin;
      }
    }
  }
  EXPECT_GT(bare_skin, 0);     // density 0.3, radius 1.7: some skin stays bare...
  EXPECT_LT(bare_skin, 1024);  // ...and some roots show
}

TEST(ShellTexture, CoverageNeverGrowsWithHeight) {
  const Strands s = seeded(3);
  PlaneF prev;
  ASSERT_TRUE(shell_texture(s, 0.001f, 0, prev).ok());
  double prev_sum = 1e300;
  for (float h = 0.05f; h < 0.97f; h += 0.05f) {
    PlaneF t;
    ASSERT_TRUE(shell_texture(s, h, 0, t).ok());
    double sum = 0;
    for (size_t p = 0; p < t.pixel_count(); ++p) {
      EXPECT_LE(t.data[p * 4 + 3], prev.data[p * 4 + 3]) << "h " << h << " texel " << p;
      sum += t.data[p * 4 + 3];
    }
    EXPECT_LT(sum, prev_sum) << "h " << h;  // strictly: every strand thins
    prev_sum = sum;
    prev = std::move(t);
  }
}

TEST(ShellTexture, OneStrandGivesTheAnalyticDisc) {
  // Thickness 4 at h = 0.5 len: radius 2. Within 2 - 0.5 of the root alpha is 1, beyond 2 + 0.5
  // it is 0, in between the ramp 2.5 - d.
  const Strands s = hand_strands(16, 4, {{8.3f, 7.6f, 0.8f, 0.6f}});
  PlaneF t;
  ASSERT_TRUE(shell_texture(s, 0.4f, 1, t).ok());
  const double r = 4 * (1 - 0.4f / 0.8f);
  double sum = 0;
  int full = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const double d = std::hypot(x + 0.5 - 8.3f, y + 0.5 - 7.6f);
      const float a = t.at(x, y, 3);
      sum += a;
      if (d <= r - 0.5) {
        EXPECT_EQ(a, 1.f) << x << "," << y;
        EXPECT_EQ(t.at(x, y, 0), 0.6f);
        ++full;
      } else if (d >= r + 0.5) {
        EXPECT_EQ(a, 0.f) << x << "," << y;
      } else {
        EXPECT_NEAR(a, r + 0.5 - d, 1e-6) << x << "," << y;
      }
    }
  EXPECT_GE(full, 4);
  // Sum of the linear ramp over the plane: pi (r^2 + 1/12); the texel grid samples it within 0.15.
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(sum, pi * (r * r + 1.0 / 12), 0.15);
  // Above its length the strand is gone.
  ASSERT_TRUE(shell_texture(s, 0.8f, 1, t).ok());
  for (size_t p = 0; p < t.pixel_count(); ++p) EXPECT_EQ(t.data[p * 4 + 3], 0.f);
}

TEST(ShellTexture, StrandsWrapAroundTheTile) {
  // Root at x = 0.2, y = 15.9, radius 1 at h = 0.5: the far column's centre 15.5 is 0.7 away
  // through the left edge, row 0's centre 0.5 is 0.6 away through the bottom edge.
  const float x = 0.2f, y = 15.9f;
  const Strands s = hand_strands(16, 2, {{x, y, 1, 1}});
  PlaneF t;
  ASSERT_TRUE(shell_texture(s, 0.5f, 0, t).ok());
  auto ramp = [](double dx, double dy) { return std::min(1.0, 1 - std::hypot(dx, dy) + 0.5); };
  EXPECT_NEAR(t.at(15, 15, 3), ramp(15.5 - (x + 16), 15.5 - y), 1e-6);
  EXPECT_NEAR(t.at(0, 15, 3), ramp(0.5 - x, 15.5 - y), 1e-6);
  EXPECT_NEAR(t.at(15, 0, 3), ramp(15.5 - (x + 16), 16.5 - y), 1e-6);
  EXPECT_NEAR(t.at(0, 0, 3), ramp(0.5 - x, 16.5 - y), 1e-6);
  EXPECT_GT(t.at(15, 0, 3), 0.5f);  // the far corner really is covered
  EXPECT_EQ(t.at(14, 15, 3), 0.f);  // 1.7 away
  EXPECT_EQ(t.at(8, 8, 3), 0.f);
}

TEST(ShellTexture, MatchesABruteForceReference) {
  // Thick strands on a small tile: reaches wider than the tile, overlaps, ties at alpha 1.
  for (float thickness : {1.2f, 5.f, 16.f}) {
    StrandParams p;
    p.seed = 77;
    p.texture_size = 12;
    p.density = 0.2f;
    p.thickness_texels = thickness;
    Strands s;
    ASSERT_TRUE(make_strands(p, s).ok());
    for (float h : {0.1f, 0.5f, 0.9f}) {
      PlaneF t;
      ASSERT_TRUE(shell_texture(s, h, 0, t).ok());
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) {
          const test::RefTexel ref = test::ref_shell_texel(s, h, x, y);
          ASSERT_NEAR(t.at(x, y, 3), ref.alpha, 1e-6) << thickness << " " << h << " " << x << "," << y;
          // Exact ties (alpha 1) follow the same rule; near-ties (< 1e-5) may round to one float.
          const double gap = ref.alpha - ref.runner_up;
          if (ref.alpha > 0 && (gap == 0 || gap > 1e-5)) {
            EXPECT_EQ(t.at(x, y, 0), static_cast<float>(ref.tint));
          }
          if (ref.alpha == 0) {  // no strand: rgb 0
            EXPECT_EQ(t.at(x, y, 0), 0.f);
          }
        }
    }
  }
}

TEST(ShellTexture, OverlapTakesTheLargerCoverageThenTheBrighterTint) {
  // Two strands on the same root: same coverage everywhere, the brighter wins.
  Strands s = hand_strands(16, 3, {{8, 8, 1, 0.3f}, {8, 8, 1, 0.7f}});
  PlaneF t;
  ASSERT_TRUE(shell_texture(s, 0.2f, 0, t).ok());
  EXPECT_EQ(t.at(8, 8, 0), 0.7f);
  // A short bright strand beside a long dark one, h = 0.5: radii 1.5 and 0.5. Texel (8, 7) is
  // covered 1 by the dark one and 0.5 by the bright one: the larger coverage wins.
  s = hand_strands(16, 3, {{8, 8, 1, 0.3f}, {8.5f, 8, 0.6f, 0.9f}});
  ASSERT_TRUE(shell_texture(s, 0.5f, 0, t).ok());
  EXPECT_EQ(t.at(8, 7, 3), 1.f);
  EXPECT_EQ(t.at(8, 7, 0), 0.3f);
}

TEST(ShellTexture, SkinLevelBlendsRootsOverTheSkinTint) {
  const Strands s = hand_strands(16, 2, {{8, 8, 1, 0.2f}});
  PlaneF t;
  ASSERT_TRUE(shell_texture(s, 0, 0.9f, t).ok());
  EXPECT_EQ(t.at(7, 7, 3), 1.f);
  EXPECT_FLOAT_EQ(t.at(7, 7, 0), 0.2f);   // on the root (d = 0.71, coverage 1)
  EXPECT_FLOAT_EQ(t.at(0, 0, 0), 0.9f);   // bare skin
  // Rim texel (9, 8), centre (9.5, 8.5): d = 1.58, coverage 0.92 of the strand over the skin.
  const double a = 2 - std::hypot(1.5, 0.5) + 0.5;
  EXPECT_NEAR(t.at(9, 8, 0), a * 0.2 + (1 - a) * 0.9, 1e-6);
  EXPECT_EQ(t.at(9, 8, 3), 1.f);
}

TEST(FinTexture, StrandShowsBelowItsLengthAndTapers) {
  // Length 0.5, thickness 3, 20 rows: row y is at h = (19.5 - y) / 20, so rows 10..19 (h < 0.5)
  // show the strand and rows 0..9 are empty.
  const Strands s = hand_strands(16, 3, {{8, 4, 0.5f, 0.8f}});
  PlaneF f;
  ASSERT_TRUE(fin_texture(s, 20, f).ok());
  ASSERT_EQ(f.width, 16);
  ASSERT_EQ(f.height, 20);
  ASSERT_EQ(f.channels, 4);
  for (int y = 0; y < 20; ++y) {
    const double h = (19.5 - y) / 20;
    const double r = h < 0.5 ? 3 * (1 - h / 0.5) : 0;
    double row = 0;
    for (int x = 0; x < 16; ++x) {
      const double du = std::fabs(x + 0.5 - 8);
      const double want = r > 0 ? std::clamp(r - du + 0.5, 0.0, 1.0) : 0.0;
      EXPECT_NEAR(f.at(x, y, 3), want, 1e-6) << x << "," << y;
      if (want > 0) {
        EXPECT_EQ(f.at(x, y, 1), 0.8f);
      }
      row += f.at(x, y, 3);
    }
    if (y <= 9) {
      EXPECT_EQ(row, 0) << "row " << y;
    }
    if (y >= 10) {
      EXPECT_GT(row, 0) << "row " << y;
    }
  }
  EXPECT_EQ(f.at(8, 19, 3), 1.f);  // at the skin
}

TEST(FinTexture, WrapsAlongTheEdgeAndIsReproducible) {
  const float x = 15.8f;
  const Strands s = hand_strands(16, 2, {{x, 3, 1, 1}});
  PlaneF f;
  ASSERT_TRUE(fin_texture(s, 8, f).ok());
  // Bottom row h = 1/16: radius 1.875; texel 1 (centre 1.5) is 1.7 away through the edge.
  EXPECT_EQ(f.at(0, 7, 3), 1.f);
  EXPECT_NEAR(f.at(1, 7, 3), 1.875 - (1.5 + 16 - x) + 0.5, 1e-6);
  EXPECT_EQ(f.at(2, 7, 3), 0.f);
  PlaneF a, b;
  ASSERT_TRUE(fin_texture(seeded(4), 32, a).ok());
  ASSERT_TRUE(fin_texture(seeded(4), 32, b).ok());
  EXPECT_TRUE(same_bits(a, b));
}

TEST(FinTexture, ShowsOnlyTheStrandsOfItsSlab) {
  // Two strands, at y = 1 and y = 9 of a 16-texel tile, at different x: a slab of 4 texels
  // shows the first alone, 0 (the whole tile) and 16 show both.
  const Strands s = hand_strands(16, 1.5f, {{3, 1, 1, 1}, {11, 9, 1, 1}});
  PlaneF slab4, whole, sixteen;
  ASSERT_TRUE(fin_texture(s, 8, slab4, 4).ok());
  ASSERT_TRUE(fin_texture(s, 8, whole).ok());
  ASSERT_TRUE(fin_texture(s, 8, sixteen, 16).ok());
  EXPECT_EQ(slab4.at(3, 7, 3), 1.f);
  EXPECT_EQ(slab4.at(11, 7, 3), 0.f);
  EXPECT_EQ(whole.at(11, 7, 3), 1.f);
  EXPECT_TRUE(same_bits(whole, sixteen));
  PlaneF untouched;
  EXPECT_EQ(fin_texture(s, 8, untouched, -1).kind(), ErrorKind::Usage);
  EXPECT_TRUE(untouched.data.empty());
}

TEST(TextureStats, CountsEveryGeneratedLevelAndFin) {
  const Strands s = seeded(11, 16);
  const TextureStats before = texture_stats();
  std::vector<PlaneF> stack;
  ASSERT_TRUE(shell_stack(s, 5, 0.5f, stack).ok());
  TextureStats now = texture_stats();
  EXPECT_EQ(now.shell_levels - before.shell_levels, 6u);  // the skin + 5 shells
  EXPECT_EQ(now.fin_textures, before.fin_textures);
  PlaneF t;
  ASSERT_TRUE(shell_texture(s, 0.3f, 0.5f, t).ok());
  ASSERT_TRUE(fin_texture(s, 8, t).ok());
  ASSERT_TRUE(fin_texture(s, 8, t).ok());
  EXPECT_FALSE(shell_stack(s, 0, 0.5f, stack).ok());  // failures count nothing
  EXPECT_FALSE(fin_texture(s, 0, t).ok());
  now = texture_stats();
  EXPECT_EQ(now.shell_levels - before.shell_levels, 7u);
  EXPECT_EQ(now.fin_textures - before.fin_textures, 2u);
}

}  // namespace
}  // namespace inkwell::fur
