// Intersection curves drawn by explicit edges: a sphere sunk through a wall seen head-on. The
// wall (z = kZ) hides the sphere's outline; what shows of the sphere is the cap in front, and the
// circle where it goes into the wall, of radius sqrt(R^2 - d^2) on the wall plane: a circle of
// kF * that / -kZ pixels around the image centre. A cube resting on the wall makes no curve.
#include <inkwell/gl/silhouette_pass.h>

#include <gtest/gtest.h>

#include <cmath>

#include "sil_test_util.h"

namespace inkwell::test {
namespace {

using M = gl::SilhouetteMethod;

constexpr double kZ = -5, kF = 200, kR = 0.5, kSink = 0.2;  // sphere centre kSink behind the wall
constexpr double kPi = 3.14159265358979323846;

gbuffer::Camera camera() { return simple_camera(160, 120, kF); }

scene::Scene sunk_sphere() {
  return scene_of({quad(-1.5, 1.5, -1.5, 1.5, kZ, 1), uv_sphere({0, 0, kZ - kSink}, kR, 64, 32, true, 2)});
}

// The circle's radius in pixels, and the band a polygonal sphere's section lies in: between the
// circle and its polygon's inscribed circle (64 x 32 segments), plus the line's half width.
double circle_px() { return kF * std::sqrt(kR * kR - kSink * kSink) / -kZ; }

double distance_from_circle(int x, int y) {
  const gbuffer::Camera c = camera();
  return std::hypot(x + 0.5 - c.cx, y + 0.5 - c.cy) - circle_px();
}

}  // namespace

TEST(SilhouetteIntersection, SunkSphereMeetsTheWallOnItsCircle) {
  const gl::SilhouetteResult r = render(sunk_sphere(), camera(), method(M::ExplicitEdges));
  if (r.intersections.data.empty()) GTEST_SKIP() << "no GL context";
  // Every intersection pixel on the circle (within the polygon's sag and the 1 px half width).
  const double sag = circle_px() * (1 - std::cos(kPi / 64) * std::cos(kPi / 32));
  size_t n = 0;
  for (int y = 0; y < r.intersections.height; ++y)
    for (int x = 0; x < r.intersections.width; ++x)
      if (r.intersections.at(x, y) > 0.5f) {
        ++n;
        EXPECT_LE(std::abs(distance_from_circle(x, y)), 1.5 + sag) << "pixel " << x << "," << y;
      }
  // And the whole circle drawn: ink within 1 px of it every 5 degrees.
  const gbuffer::Camera c = camera();
  for (int deg = 0; deg < 360; deg += 5) {
    const double a = deg * kPi / 180;
    const int x = static_cast<int>(std::floor(c.cx + circle_px() * std::cos(a)));
    const int y = static_cast<int>(std::floor(c.cy + circle_px() * std::sin(a)));
    EXPECT_TRUE(ink_near(r.intersections, x, y, 1)) << deg << " deg";
  }
  EXPECT_GT(n, static_cast<size_t>(2 * kPi * circle_px()));
  // No other class there: the curve is no silhouette of either surface and no mesh edge.
  size_t other = 0;
  for (int y = 0; y < r.lines.height; ++y)
    for (int x = 0; x < r.lines.width; ++x)
      if (std::abs(distance_from_circle(x, y)) < 3 && (r.lines.at(x, y) > 0.5f || r.creases.at(x, y) > 0.5f))
        ++other;
  EXPECT_EQ(other, 0u);
}

TEST(SilhouetteIntersection, SwitchedOffOrOtherMethodsDrawNone) {
  gl::SilhouetteParams off = method(M::ExplicitEdges);
  off.intersections = false;
  const gl::SilhouetteResult r = render(sunk_sphere(), camera(), off);
  if (r.intersections.data.empty()) GTEST_SKIP() << "no GL context";
  EXPECT_EQ(inked(r.intersections), 0u);
  EXPECT_FALSE(ink_near(all_ink(r), static_cast<int>(camera().cx + circle_px()), static_cast<int>(camera().cy), 2));
  for (M m : {M::BackfaceBias, M::Shell, M::EdgeExpansion, M::SurfaceAngle, M::ImageSpace}) {
    const gl::SilhouetteResult o = render(sunk_sphere(), camera(), method(m));
    EXPECT_EQ(inked(o.intersections), 0u) << to_string(m);
    EXPECT_EQ(o.intersections.data.size(), o.lines.data.size()) << to_string(m);
  }
}

TEST(SilhouetteIntersection, ACubeRestingOnTheWallMakesNone) {
  // Its back face lies in the wall's plane; its sides end on it: a contact, not a curve. Its
  // left side faces the camera, and its edge on the wall is the cube's own silhouette.
  scene::TriangleMesh wall = quad(-1.5, 1.5, -1.5, 1.5, kZ, 1), box = cube({0.8, 0, kZ + 0.4}, 0.4);
  for (auto& id : box.object_id) id = 2;
  const gl::SilhouetteResult r = render(scene_of({wall, box}), camera(), method(M::ExplicitEdges));
  if (r.intersections.data.empty()) GTEST_SKIP() << "no GL context";
  EXPECT_EQ(inked(r.intersections), 0u);
  EXPECT_GT(inked(r.lines), 0u);
}

}  // namespace inkwell::test
