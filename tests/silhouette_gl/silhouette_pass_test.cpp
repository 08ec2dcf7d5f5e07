// render_silhouettes on shapes whose outline is known in closed form: a sphere on the optical
// axis (outline = circle of radius f R / sqrt(D^2 - R^2) px around the principal point) and a
// cube seen from a corner (edges projected in double here, independent of the pass).
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/gl/toon_pass.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sil_test_util.h"

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
using namespace inkwell::test;
using M = gl::SilhouetteMethod;

namespace {

constexpr double kD = 5, kR = 1.4, kF = 120;
const double kPi = 3.14159265358979323846;

scene::Scene sphere_scene() { return scene_of({uv_sphere({0, 0, -kD}, kR, 64, 32, true)}); }
gbuffer::Camera sphere_camera() { return simple_camera(160, 120, kF); }
double outline_px() { return kF * kR / std::sqrt(kD * kD - kR * kR); }

// Share of 360 points of the analytic circle (radius r + shift) with ink within `tol` px, and
// ink pixels whose centre is nearer the centre than r - inner.
struct Ring {
  double hit_share = 0;
  size_t interior = 0;
};
Ring ring(const inkwell::PlaneF& p, const gbuffer::Camera& cam, double r, double tol, double inner) {
  Ring out;
  int hits = 0;
  for (int k = 0; k < 360; ++k) {
    const double a = 2 * kPi * k / 360, x = cam.cx + r * std::cos(a), y = cam.cy + r * std::sin(a);
    bool hit = false;
    for (int yy = int(y - tol) - 1; yy <= int(y + tol) + 1 && !hit; ++yy)
      for (int xx = int(x - tol) - 1; xx <= int(x + tol) + 1 && !hit; ++xx)
        if (xx >= 0 && yy >= 0 && xx < p.width && yy < p.height && p.at(xx, yy) > 0.5f &&
            std::hypot(xx + 0.5 - x, yy + 0.5 - y) <= tol)
          hit = true;
    hits += hit;
  }
  out.hit_share = hits / 360.0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (p.at(x, y) > 0.5f && std::hypot(x + 0.5 - cam.cx, y + 0.5 - cam.cy) < r - inner) ++out.interior;
  return out;
}

}  // namespace

TEST(SilhouettePass, ExplicitEdgesMarkSphereOutline) {
  const gl::SilhouetteResult r = render(sphere_scene(), sphere_camera(), method(M::ExplicitEdges));
  const Ring g = ring(r.lines, sphere_camera(), outline_px(), 1.5, 3);
  EXPECT_EQ(g.hit_share, 1.0);
  EXPECT_EQ(g.interior, 0u);
  EXPECT_EQ(inked(r.creases), 0u) << "64x32 sphere: neighbouring faces differ by < 12 deg";
}

TEST(SilhouettePass, EveryOtherMethodMarksSphereOutline) {
  for (M m : {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace}) {
    const gl::SilhouetteResult r = render(sphere_scene(), sphere_camera(), method(m));
    // The shell's and the hull's ink lie outside the outline (pushed out by width_px): allow
    // their 2 px. The surface-angle band lies inside it: |V.N| < 0.25 is the outer ~1 px.
    const bool pushed = m == M::Shell || m == M::EdgeExpansion;
    const Ring g = ring(r.lines, sphere_camera(), outline_px(), pushed ? 2.5 : 1.5, 3);
    // 2a's line is as wide as the back face's slope allows: a few rim points (measured: 4 of
    // 360 at width 2) see it thinner than a pixel and the point falls between pixel centres.
    EXPECT_GE(g.hit_share, 0.97) << gl::to_string(m);
    EXPECT_EQ(g.interior, 0u) << gl::to_string(m);
    EXPECT_GT(inked(r.lines), 100u) << gl::to_string(m);
    EXPECT_EQ(non_finite(r.lines), 0u);
  }
}

// Ink area = summed coverage (image_space is anti-aliased: at 1 and 2 px the same pixels pass
// 0.5, the coverage differs; the geometric methods give 0/1, where it is the pixel count).
TEST(SilhouettePass, WidthScalesInkedAreaMonotonically) {
  for (M m : {M::ExplicitEdges, M::Shell, M::BackfaceBias, M::EdgeExpansion, M::ImageSpace}) {
    double last = 0;
    for (float w : {1.f, 2.f, 4.f, 8.f}) {
      gl::SilhouetteParams p = method(m, w);
      p.offset_factor = w;  // 2a: the width comes from the slope factor
      double n = 0;
      for (float c : render(sphere_scene(), sphere_camera(), p).lines.data) n += c;
      EXPECT_GT(n, last) << gl::to_string(m) << " width " << w;
      last = n;
    }
  }
}

namespace {

// Unit cube (half size 1) at the origin seen from a corner: faces +x, +y, +z visible.
struct CubeView {
  scene::Scene s = scene_of({cube({0, 0, 0}, 1)});
  gbuffer::Camera cam = *gbuffer::look_at_camera({4.0, 3.0, 5.0}, {0, 0, 0}, {0, 1, 0}, 40, 200, 160, 0.1, 100);
  std::array<double, 2> px(const Vec3d& w) const {
    const Vec3d v = mul_point(cam.view, w);
    return {cam.cx + cam.fx * v[0] / -v[2], cam.cy - cam.fy * v[1] / -v[2]};
  }
};

double seg_dist(std::array<double, 2> p, std::array<double, 2> a, std::array<double, 2> b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double t = std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

Vec3d corner(int i) { return {(i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0}; }

}  // namespace

TEST(SilhouettePass, CubeEdgesAreCreasesOutlineIsSilhouette) {
  CubeView v;
  const gl::SilhouetteResult r = render(v.s, v.cam, method(M::ExplicitEdges));
  const int front = 7;  // corner (1, 1, 1)
  // Inner edges between two visible faces: creases only.
  for (int nb : {6, 5, 3}) {
    const auto a = v.px(corner(front)), b = v.px(corner(nb));
    const int x = int((a[0] + b[0]) / 2), y = int((a[1] + b[1]) / 2);
    EXPECT_TRUE(ink_near(r.creases, x, y, 1)) << "inner edge 7-" << nb;
    EXPECT_FALSE(ink_near(r.lines, x, y, 1)) << "inner edge 7-" << nb << " is no silhouette";
  }
  // Outline: edges between a visible and a hidden face; 90 deg creases too, drawn as silhouettes.
  const int outline[6][2] = {{6, 4}, {4, 5}, {5, 1}, {1, 3}, {3, 2}, {2, 6}};
  for (const auto& e : outline) {
    const auto a = v.px(corner(e[0])), b = v.px(corner(e[1]));
    const int x = int((a[0] + b[0]) / 2), y = int((a[1] + b[1]) / 2);
    EXPECT_TRUE(ink_near(r.lines, x, y, 1)) << "outline edge " << e[0] << "-" << e[1];
    EXPECT_EQ(r.creases.at(x, y), 0.f) << "silhouette wins over crease at " << e[0] << "-" << e[1];
  }
}

TEST(SilhouettePass, HiddenCubeEdgesAreNotDrawn) {
  CubeView v;
  const gl::SilhouetteResult r = render(v.s, v.cam, method(M::ExplicitEdges));
  // Visible edges: the 9 around corner 7 and the outline; hidden: the 3 at corner 0.
  const int visible[9][2] = {{7, 6}, {7, 5}, {7, 3}, {6, 4}, {4, 5}, {5, 1}, {1, 3}, {3, 2}, {2, 6}};
  int checked = 0;
  for (int nb : {1, 2, 4}) {
    for (double t : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      const Vec3d a = corner(0), b = corner(nb);
      const auto p = v.px({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
      double d = 1e9;
      for (const auto& e : visible) d = std::min(d, seg_dist(p, v.px(corner(e[0])), v.px(corner(e[1]))));
      if (d < 4) continue;  // too close to a visible edge to tell
      ++checked;
      EXPECT_FALSE(ink_near(r.lines, int(p[0]), int(p[1]), 1) || ink_near(r.creases, int(p[0]), int(p[1]), 1))
          << "hidden edge 0-" << nb << " at t=" << t;
    }
  }
  EXPECT_GE(checked, 6);
}

// Edge expansion keeps a hard-edged cube's shape: the outline is inked (pushed out by up to
// width_px), the three inner edges between visible faces are not (front faces win there),
// and neither is the middle of any visible face.
TEST(SilhouettePass, EdgeExpansionOutlinesCubeNotItsInnerEdges) {
  CubeView v;
  const gl::SilhouetteResult r = render(v.s, v.cam, method(M::EdgeExpansion));
  const int outline[6][2] = {{6, 4}, {4, 5}, {5, 1}, {1, 3}, {3, 2}, {2, 6}};
  for (const auto& e : outline) {
    const auto a = v.px(corner(e[0])), b = v.px(corner(e[1]));
    EXPECT_TRUE(ink_near(r.lines, int((a[0] + b[0]) / 2), int((a[1] + b[1]) / 2), 2))
        << "outline edge " << e[0] << "-" << e[1];
  }
  for (int nb : {6, 5, 3}) {
    const auto a = v.px(corner(7)), b = v.px(corner(nb));
    EXPECT_FALSE(ink_near(r.lines, int((a[0] + b[0]) / 2), int((a[1] + b[1]) / 2), 2)) << "inner edge 7-" << nb;
  }
  // Face centres of +x, +y, +z.
  for (const Vec3d& c : {Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}}) {
    const auto p = v.px(c);
    EXPECT_FALSE(ink_near(r.lines, int(p[0]), int(p[1]), 3)) << "face centre";
  }
  EXPECT_EQ(inked(r.creases), 0u);
}

TEST(SilhouettePass, MethodNamesRoundTrip) {
  for (M m : {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges}) {
    M back = M::SurfaceAngle;
    ASSERT_TRUE(gl::parse_silhouette_method(gl::to_string(m), back).ok());
    EXPECT_EQ(back, m);
  }
  M out = M::Shell;
  const inkwell::Status st = gl::parse_silhouette_method("edges", out);
  EXPECT_NE(st.message().find("explicit_edges"), std::string::npos) << st.message();
  EXPECT_EQ(out, M::Shell);
}

TEST(SilhouettePass, BadParamsNameTheField) {
  gl::SilhouetteParams p;
  p.width_px = 0;
  EXPECT_NE(gl::validate(p).message().find("SilhouetteParams.width_px = 0"), std::string::npos);
  p = {};
  p.crease_deg = 180;
  EXPECT_NE(gl::validate(p).message().find("crease_deg"), std::string::npos);
  p = {};
  p.line_depth_bias = -1;
  EXPECT_FALSE(gl::validate(p).ok());
  p = {};
  p.surface_angle = 1;
  EXPECT_NE(gl::validate(p).message().find("surface_angle"), std::string::npos);
  p = {};
  p.method = M::ImageSpace;
  p.width_px = 0.25f;  // fine for the geometric methods, below the ink's 0.5
  EXPECT_NE(gl::validate(p).message().find("image_space"), std::string::npos) << gl::validate(p).message();
}

// surface_angle is toon.frag's per-fragment test drawn alone: the same pixels as render_toon
// with the test on, one black tone and white silhouettes (its normals come in world space and
// are rotated in the shader, ours in view space from the CPU: float rounding may flip a pixel
// whose |V.N| is the threshold to 1e-6, none on this sphere and cube).
TEST(SilhouettePass, SurfaceAngleEqualsTheToonPassTest) {
  gl::Context* ctx = test_context();
  if (!ctx) GTEST_SKIP() << "no OpenGL context";
  scene::Scene s = scene_of({uv_sphere({-0.8, 0, -kD}, kR, 64, 32, true), cube({1.2, 0.3, -kD - 1}, 0.7)});
  const gbuffer::Camera cam = sphere_camera();
  gl::SilhouetteParams sp = method(M::SurfaceAngle);
  const gl::SilhouetteResult r = render(s, cam, sp);
  gl::ToonPassParams tp;
  tp.cel.tones = 1;
  tp.cel.light = {0.f, 0.f, 0.f};
  tp.silhouette_color = {1.f, 1.f, 1.f};
  tp.surface_angle = sp.surface_angle;
  gl::ToonResult toon;
  ASSERT_TRUE(gl::render_toon(*ctx, s, cam, tp, toon).ok());
  size_t differ = 0, toon_lines = 0;
  for (size_t i = 0; i < r.lines.data.size(); ++i) {
    const bool t = toon.color.data[i * 4] > 0.5f;
    toon_lines += t;
    differ += t != (r.lines.data[i] > 0.5f);
  }
  EXPECT_GT(toon_lines, 200u) << "the rims are there to compare";
  EXPECT_EQ(differ, 0u);
}
