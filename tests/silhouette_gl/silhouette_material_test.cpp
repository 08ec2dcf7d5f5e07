// Material boundaries: a flat quad seen head-on, split down its middle into two materials. The
// boundary is no crease and no silhouette (coplanar faces), so only the material id can put a
// line there: x = 0 in view space, which the pinhole maps to the pixel column edge x = cx.
#include <inkwell/gl/silhouette_pass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "sil_test_util.h"

// Inside inkwell::test, so that gl::, scene:: and the helpers need no aliases.
namespace inkwell::test {
namespace {

using M = gl::SilhouetteMethod;

constexpr double kZ = -5, kF = 200;  // the quad spans +-1 at depth 5: +-40 px around the centre

// Quad [-1, 1]^2 at z = kZ, counter-clockwise seen from the camera, the left half (x < 0)
// material `left`, the right half material `right`; the middle column of vertices is shared.
scene::TriangleMesh split_quad(int left, int right) {
  scene::TriangleMesh m;
  for (double y : {-1.0, 1.0})
    for (double x : {-1.0, 0.0, 1.0}) m.positions.insert(m.positions.end(), {float(x), float(y), float(kZ)});
  // Vertices: 0 1 2 along y = -1, 3 4 5 along y = +1.
  m.indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
  m.object_id = {1, 1, 1, 1};
  m.material_id = {left, left, right, right};
  return m;
}

gbuffer::Camera camera() { return simple_camera(160, 120, kF); }

// Pixel of view-space (x, y) on the quad's plane.
double col(double x) { return camera().cx + kF * x / -kZ; }
double row(double y) { return camera().cy - kF * y / -kZ; }

// Inked pixels of row y within [x0, x1).
int run_in_row(const PlaneF& p, int y, int x0, int x1) {
  int n = 0;
  for (int x = x0; x < x1; ++x) n += p.at(x, y) > 0.5f ? 1 : 0;
  return n;
}

}  // namespace

TEST(SilhouetteMaterial, BoundaryIsDrawnThereOnlyAsWideAsABorder) {
  const gl::SilhouetteResult r = render(scene_of({split_quad(1, 2)}), camera(), method(M::ExplicitEdges));
  const int mid = static_cast<int>(col(0)), top = static_cast<int>(row(1)), bottom = static_cast<int>(row(-1));
  // Along the boundary, away from the borders' ends: a material line, not a silhouette.
  for (int y = top + 4; y < bottom - 4; ++y) {
    EXPECT_TRUE(ink_near(r.materials, mid, y, 1)) << "row " << y;
    EXPECT_FALSE(ink_near(r.lines, mid, y, 1)) << "row " << y;
  }
  // Nowhere else: every material pixel's centre within the half width (1 px) of x = cx.
  size_t stray = 0;
  for (int y = 0; y < r.materials.height; ++y)
    for (int x = 0; x < r.materials.width; ++x)
      if (r.materials.at(x, y) > 0.5f && (std::abs(x + 0.5 - col(0)) > 1.0 || y < top - 1 || y > bottom + 1)) ++stray;
  EXPECT_EQ(stray, 0u);
  EXPECT_EQ(inked(r.creases), 0u) << "coplanar faces: no crease";
  // As wide as the border: the left border (x = -1) and the boundary (x = 0) both lie on a pixel
  // column edge, so the same quad half width gives the same run in the middle row.
  const int y = static_cast<int>(row(0)), left = static_cast<int>(col(-1));
  EXPECT_EQ(run_in_row(r.materials, y, mid - 5, mid + 5), run_in_row(r.lines, y, left - 5, left + 5));
  EXPECT_EQ(run_in_row(r.materials, y, mid - 5, mid + 5), 2);
}

TEST(SilhouetteMaterial, OneMaterialOrSwitchedOffDrawsNone) {
  const gl::SilhouetteResult one = render(scene_of({split_quad(3, 3)}), camera(), method(M::ExplicitEdges));
  EXPECT_EQ(inked(one.materials), 0u);
  gl::SilhouetteParams p = method(M::ExplicitEdges);
  p.materials = false;
  const gl::SilhouetteResult off = render(scene_of({split_quad(1, 2)}), camera(), p);
  EXPECT_EQ(inked(off.materials), 0u);
  EXPECT_GT(inked(off.lines), 300u) << "the border stays";
  EXPECT_EQ(off.lines.data, one.lines.data) << "the switch takes only the material line";
}

// Depth-tested like a border: a quad in front of the upper half hides that half of the line.
TEST(SilhouetteMaterial, HiddenBoundaryIsNotDrawn) {
  const scene::Scene s = scene_of({split_quad(1, 2), quad(-0.5, 0.5, 0.1, 2, -4)});
  const gl::SilhouetteResult r = render(s, camera(), method(M::ExplicitEdges));
  const int mid = static_cast<int>(col(0));
  const int cover_bottom = static_cast<int>(camera().cy - kF * 0.1 / 4);  // the occluder's lower edge
  for (int y = static_cast<int>(row(1)); y < cover_bottom - 3; ++y)
    EXPECT_FALSE(ink_near(r.materials, mid, y, 2)) << "row " << y << " is behind the occluder";
  for (int y = static_cast<int>(row(0)) + 4; y < static_cast<int>(row(-1)) - 4; ++y)
    EXPECT_TRUE(ink_near(r.materials, mid, y, 1)) << "row " << y;
}

// The image-space method finds the same boundary from the id plane; the others draw no materials.
TEST(SilhouetteMaterial, ImageSpaceFindsItTheOthersDrawNone) {
  const scene::Scene s = scene_of({split_quad(1, 2)});
  const gl::SilhouetteResult img = render(s, camera(), method(M::ImageSpace));
  const int mid = static_cast<int>(col(0));
  for (int y = static_cast<int>(row(1)) + 4; y < static_cast<int>(row(-1)) - 4; ++y)
    EXPECT_TRUE(ink_near(img.materials, mid, y, 1)) << "row " << y;
  for (M m : {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion}) {
    const gl::SilhouetteResult r = render(s, camera(), method(m));
    EXPECT_EQ(r.materials.width, 160) << gl::to_string(m);
    EXPECT_EQ(inked(r.materials), 0u) << gl::to_string(m);
  }
}

}  // namespace inkwell::test
