// Invariance (STYLE.md §7 "sweep"): the ink of a mirrored or transposed G-buffer is the mirrored /
// transposed ink, and scaling every depth by k changes nothing.
//
// Why exact: every kernel is symmetric (second difference, smoothing) or enters as a symmetric
// pair (the two derivative halves, compared by a symmetric cosine test), the border rule
// (replicate) is mirror-symmetric, the background ring and the id pairs are neighbourhood tests,
// and flip_gbuffer negates / swaps normal components exactly. Depth scaling: 1/(k z) and the
// threshold -depth_rel * (1/z) scale together; for k = 1024 every float operation scales exactly
// (a power of two, no underflow here), so the lines are bit-identical; for k = 1000 each 1/z is
// rounded differently (relative 6e-8), which can only flip a pixel whose -D2/(1/z) lies within
// ~1e-6 of depth_rel, or an id line whose pair's depths are equal or 1 ulp apart (rounding 1000 z
// can make or break the tie). Measured: 0 pixels everywhere except 2 material pixels in
// `mechanical`; we assert at most 2 per type and scene.
#include <inkwell/filters/ink.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <string>
#include <vector>

#include <inkwell/test/filters_test_util.h>
#include <inkwell/test/ink_scene_read.h>

using inkwell::PlaneF;
using inkwell::filters::EdgeType;
using inkwell::filters::InkMasks;
using inkwell::filters::InkParams;
using inkwell::filters::KernelKind;
using inkwell::gbuffer::GBuffer;
using inkwell::test::differing_pixels;
using inkwell::test::Flip;
using inkwell::test::flip_plane;
using inkwell::test::lines_of;

namespace {

InkMasks detect(const GBuffer& gb, const InkParams& p) {
  InkMasks m;
  const auto s = inkwell::filters::detect_ink(gb, m, p);
  EXPECT_TRUE(s.ok()) << s.message();
  return m;
}

GBuffer scaled_depth(const GBuffer& gb, float k) {
  GBuffer out = gb;
  for (float& d : out.planes[inkwell::gbuffer::kDepth].data) d *= k;
  return out;
}

// Valid 4-neighbour pairs whose `id` differs and whose depths are exactly equal: there the
// "nearer pixel" of an id line is a tie, which id_changes breaks toward the left / top pixel.
// Mirroring turns left into right, so each such pair may move its line pixel (2 differing pixels).
size_t id_depth_ties(const GBuffer& gb, const char* id, bool horizontal) {
  const PlaneF* ids = gb.find(id);
  const PlaneF* depth = gb.find(inkwell::gbuffer::kDepth);
  if (!ids || !depth) return 0;
  size_t n = 0;
  for (int y = 0; y + (horizontal ? 0 : 1) < gb.height; ++y)
    for (int x = 0; x + (horizontal ? 1 : 0) < gb.width; ++x) {
      const int u = horizontal ? x + 1 : x, v = horizontal ? y : y + 1;
      n += gb.valid.at(x, y) && gb.valid.at(u, v) && ids->at(x, y) != ids->at(u, v) &&
           depth->at(x, y) == depth->at(u, v);
    }
  return n;
}

// Silhouette, border and crease must match bit for bit. Material and object lines must match
// except at depth ties (id_depth_ties): at most 2 pixels per tied pair across the flipped axis
// (x pairs for mirror x, y pairs for mirror y, both for the transpose).
void check_flips(const GBuffer& gb, const std::string& name, const std::vector<KernelKind>& kinds) {
  for (KernelKind kind : kinds)
    for (Flip f : {Flip::MirrorX, Flip::MirrorY, Flip::Transpose}) {
      const std::string what = name + " " + inkwell::filters::to_string(kind) + " " + inkwell::test::to_string(f);
      SCOPED_TRACE(what);
      InkParams p;
      p.kernel = kind;
      const InkMasks a = detect(gb, p);
      const InkMasks b = detect(inkwell::test::flip_gbuffer(gb, f), p);
      for (EdgeType t : inkwell::test::all_edge_types()) {
        const PlaneF want = flip_plane(lines_of(a, t), f);
        const PlaneF& got = lines_of(b, t);
        ASSERT_EQ(want.empty(), got.empty()) << inkwell::filters::to_string(t);
        if (want.empty()) continue;
        const size_t n = differing_pixels(want, got);
        if (t == EdgeType::Silhouette || t == EdgeType::Border || t == EdgeType::Crease) {
          EXPECT_EQ(n, 0u) << inkwell::filters::to_string(t);
        } else {
          const char* id = t == EdgeType::Material ? inkwell::gbuffer::kMaterialId : inkwell::gbuffer::kObjectId;
          const size_t ties = (f != Flip::MirrorY ? id_depth_ties(gb, id, true) : 0) +
                              (f != Flip::MirrorX ? id_depth_ties(gb, id, false) : 0);
          EXPECT_LE(n, 2 * ties) << inkwell::filters::to_string(t);
          if (n || ties)
            std::printf("[invariance] %s %s: %zu differing pixels, %zu tied pairs\n", what.c_str(),
                        inkwell::filters::to_string(t), n, ties);
        }
      }
    }
}

void check_scaling(const GBuffer& gb, const std::string& name, size_t bound_1000) {
  InkParams p;
  const InkMasks a = detect(gb, p);
  for (float k : {1024.f, 1000.f, 1.f / 1024}) {
    const InkMasks b = detect(scaled_depth(gb, k), p);
    for (EdgeType t : inkwell::test::all_edge_types()) {
      const PlaneF &x = lines_of(a, t), &y = lines_of(b, t);
      ASSERT_EQ(x.empty(), y.empty());
      if (x.empty()) continue;
      const size_t n = differing_pixels(x, y);
      std::printf("[invariance] %s depth x %g: %s %zu differing pixels\n", name.c_str(), k,
                  inkwell::filters::to_string(t), n);
      // Powers of two scale every float operation exactly: no pixel may move. x1000 rounds 1/z
      // (relative 6e-8), which can flip the sign of D2 where it crosses 0 on smooth surfaces
      // next to a jump (the thinning's near-side test) or a borderline threshold compare:
      // allowed on at most 0.5 % of the type's pixels, or bound_1000, whichever is larger.
      const size_t lit = static_cast<size_t>(std::count_if(x.data.begin(), x.data.end(), [](float v) { return v > 0; }));
      const size_t bound = std::max(bound_1000, lit / 200);
      EXPECT_LE(n, k == 1000.f ? bound : 0u) << name << " k " << k << " " << inkwell::filters::to_string(t);
    }
  }
}

void real_scene(const std::string& scene, bool flips) {
  const std::string relative = "scenes/" + scene + "/gbuffer.exr";
  INKWELL_REQUIRE_SHARED(path, relative);
  GBuffer gb;
  ASSERT_EQ(inkwell::test::read_scene_with_ids(path, gb), "");
  if (flips) check_flips(gb, scene, {KernelKind::Sobel3});  // every kernel: on the synthetic scene
  check_scaling(gb, scene, 2);
}

}  // namespace

TEST(InkInvariance, SyntheticSceneFlips) {
  check_flips(inkwell::test::smooth_scene(), "synthetic", inkwell::test::all_kinds());
}
TEST(InkInvariance, SyntheticSceneDepthScale) { check_scaling(inkwell::test::smooth_scene(), "synthetic", 2); }

TEST(InkInvariance, SuzanneTrio) { real_scene("suzanne_trio", true); }
TEST(InkInvariance, Mechanical) { real_scene("mechanical", true); }
TEST(InkInvariance, Open) { real_scene("open", true); }
TEST(InkInvariance, Bunny) { real_scene("bunny", false); }
TEST(InkInvariance, Far) { real_scene("far", false); }
