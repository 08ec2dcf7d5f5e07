// Intersection curves on hand-built meshes whose curve follows from the geometry: a UV sphere
// sunk in a plane (a ring polygon in the plane), two boxes through each other (a unit square
// on one box's face), a box resting on the ground (none), one object through itself.
#include <inkwell/toon/intersections.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

namespace inkwell::toon {
namespace {

using scene::MeshInstance;
using scene::Scene;
using scene::TriangleMesh;
constexpr double kPi = 3.14159265358979323846;

void add_triangle(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, int object = 1) {
  m.indices.insert(m.indices.end(), {a, b, c});
  m.object_id.push_back(object);
  m.material_id.push_back(1);
}

std::uint32_t add_vertex(TriangleMesh& m, double x, double y, double z) {
  m.positions.insert(m.positions.end(), {float(x), float(y), float(z)});
  return static_cast<std::uint32_t>(m.vertex_count() - 1);
}

// Axis-aligned box [lo, hi], 12 triangles wound counter-clockwise seen from outside.
void add_box(TriangleMesh& m, std::array<double, 3> lo, std::array<double, 3> hi, int object = 1) {
  std::uint32_t v[8];
  for (int i = 0; i < 8; ++i)
    v[i] = add_vertex(m, i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    add_triangle(m, v[q[0]], v[q[1]], v[q[2]], object);
    add_triangle(m, v[q[0]], v[q[2]], v[q[3]], object);
  }
}

// UV sphere of `segments` x `rings` around `centre`: one vertex per pole, ring k (1 .. rings-1)
// at polar angle pi k / rings.
void add_sphere(TriangleMesh& m, std::array<double, 3> c, double r, int segments, int rings, int object = 1) {
  const std::uint32_t north = add_vertex(m, c[0], c[1], c[2] + r);
  const std::uint32_t base = static_cast<std::uint32_t>(m.vertex_count());
  for (int k = 1; k < rings; ++k)
    for (int s = 0; s < segments; ++s) {
      const double th = kPi * k / rings, ph = 2 * kPi * s / segments;
      add_vertex(m, c[0] + r * std::sin(th) * std::cos(ph), c[1] + r * std::sin(th) * std::sin(ph), c[2] + r * std::cos(th));
    }
  const std::uint32_t south = add_vertex(m, c[0], c[1], c[2] - r);
  auto at = [&](int k, int s) {
    if (k == 0) return north;
    if (k == rings) return south;
    return base + static_cast<std::uint32_t>((k - 1) * segments + (s % segments));
  };
  for (int k = 0; k < rings; ++k)
    for (int s = 0; s < segments; ++s) {
      if (k > 0) add_triangle(m, at(k, s), at(k + 1, s), at(k, s + 1), object);
      if (k < rings - 1) add_triangle(m, at(k, s + 1), at(k + 1, s), at(k + 1, s + 1), object);
    }
}

// The plane z = z0 as a square of half size h, facing +z.
void add_ground(TriangleMesh& m, double h, double z0 = 0, int object = 1) {
  const std::uint32_t a = add_vertex(m, -h, -h, z0), b = add_vertex(m, h, -h, z0), c = add_vertex(m, h, h, z0),
                      d = add_vertex(m, -h, h, z0);
  add_triangle(m, a, b, c, object);
  add_triangle(m, a, c, d, object);
}

Scene scene_of(std::vector<TriangleMesh> meshes) {
  Scene s;
  for (size_t i = 0; i < meshes.size(); ++i) {
    MeshInstance inst;
    inst.name = "mesh" + std::to_string(i);
    inst.mesh = std::move(meshes[i]);
    s.meshes.push_back(std::move(inst));
  }
  return s;
}

double length(const IntersectionSegment& s) {
  return std::hypot(s.b[0] - s.a[0], s.b[1] - s.a[1], s.b[2] - s.a[2]);
}
double total_length(const Intersections& x) {
  double sum = 0;
  for (const auto& s : x.segments) sum += length(s);
  return sum;
}

// Each end is shared by exactly two segments (within 1e-9): a closed curve without gaps.
bool closed(const Intersections& x) {
  std::map<std::array<long long, 3>, int> ends;
  for (const auto& s : x.segments)
    for (const auto& p : {s.a, s.b}) ++ends[{std::llround(p[0] * 1e9), std::llround(p[1] * 1e9), std::llround(p[2] * 1e9)}];
  for (const auto& [key, count] : ends)
    if (count != 2) return false;
  return !ends.empty();
}

TEST(Intersections, SphereSunkInAPlaneMeetsItOnTheRingPolygon) {
  // Centre 0.2 above the plane, radius 0.45: the cut is the sphere mesh's section at z = 0.
  // Its corners lie on the mesh edges that cross z = 0, so within the true circle of radius
  // sqrt(0.45^2 - 0.2^2) and no farther in than its inscribed polygon's circle.
  TriangleMesh ground, ball;
  add_ground(ground, 5, 0, 1);
  add_sphere(ball, {0.3, -0.1, 0.2}, 0.45, 48, 24, 2);
  Intersections x;
  ASSERT_TRUE(find_intersections(scene_of({ground, ball}), x).ok());
  ASSERT_FALSE(x.segments.empty());
  const double rho = std::sqrt(0.45 * 0.45 - 0.2 * 0.2);
  for (const auto& s : x.segments) {
    for (const auto& p : {s.a, s.b}) {
      EXPECT_NEAR(p[2], 0.0, 1e-7);
      const double r = std::hypot(p[0] - 0.3, p[1] + 0.1);
      EXPECT_LE(r, rho + 1e-6);
      EXPECT_GE(r, rho * std::cos(kPi / 24) * std::cos(kPi / 48) - 1e-6);
    }
    EXPECT_NE(s.instance0, s.instance1);
  }
  EXPECT_TRUE(closed(x));
  EXPECT_NEAR(total_length(x), 2 * kPi * rho, 0.02 * 2 * kPi * rho);
}

TEST(Intersections, BoxThroughABoxMeetsItOnAUnitSquare) {
  // B = [1,3] x [0.5,1.5]^2 goes through A = [0,2]^3's face x = 2: the curve is the square
  // x = 2, |y - 1| = |z - 1| <= 0.5 on the boundary, perimeter 4. B's face x = 1 is inside A.
  TriangleMesh a, b;
  add_box(a, {0, 0, 0}, {2, 2, 2}, 1);
  add_box(b, {1, 0.5, 0.5}, {3, 1.5, 1.5}, 2);
  Intersections x;
  ASSERT_TRUE(find_intersections(scene_of({a, b}), x).ok());
  for (const auto& s : x.segments)
    for (const auto& p : {s.a, s.b}) {
      EXPECT_NEAR(p[0], 2.0, 1e-12);
      EXPECT_NEAR(std::max(std::abs(p[1] - 1), std::abs(p[2] - 1)), 0.5, 1e-12);
    }
  EXPECT_NEAR(total_length(x), 4.0, 1e-9);
  EXPECT_TRUE(closed(x));
}

TEST(Intersections, TheSameBoxesInOneMeshAreOneObjectThroughItself) {
  TriangleMesh m;
  add_box(m, {0, 0, 0}, {2, 2, 2}, 1);
  add_box(m, {1, 0.5, 0.5}, {3, 1.5, 1.5}, 1);
  Intersections x;
  ASSERT_TRUE(find_intersections(scene_of({m}), x).ok());
  EXPECT_NEAR(total_length(x), 4.0, 1e-9);
  for (const auto& s : x.segments) EXPECT_EQ(s.object0, s.object1);
  IntersectionParams between;
  between.within_objects = false;
  ASSERT_TRUE(find_intersections(scene_of({m}), x, between).ok());
  EXPECT_TRUE(x.segments.empty());
}

TEST(Intersections, AnythingThatOnlyTouchesMakesNoCurve) {
  // A box resting on the ground (bottom coplanar, sides ending on it), a box standing on
  // another box's top, a box beside another sharing a face, and a closed sphere's own faces.
  TriangleMesh ground, rest, stacked, beside, ball;
  add_ground(ground, 10, 0, 1);
  add_box(rest, {0, 0, 0}, {1, 1, 1}, 2);
  add_box(stacked, {0.25, 0.25, 1}, {0.75, 0.75, 1.5}, 3);
  add_box(beside, {1, 0, 0}, {2, 1, 1}, 4);
  add_sphere(ball, {-3, 0, 1}, 1, 32, 16, 5);
  Intersections x;
  ASSERT_TRUE(find_intersections(scene_of({ground, rest, stacked, beside, ball}), x).ok());
  EXPECT_TRUE(x.segments.empty()) << x.segments.size() << " segments, first at " << x.segments[0].a[0] << ","
                                  << x.segments[0].a[1] << "," << x.segments[0].a[2];
  EXPECT_GT(x.pairs_tested, 0u);
}

TEST(Intersections, ASurfaceThroughThePlaneAlongItsOwnEdgesIsACurve) {
  // A sphere whose equator ring lies exactly in the plane: no face straddles it, every face
  // of the ring only touches it, but the surface passes through along the ring's edges.
  TriangleMesh ground, ball;
  add_ground(ground, 5, 0, 1);
  add_sphere(ball, {0, 0, 0}, 1, 16, 8, 2);  // ring 4 of 8 at z = 0
  Intersections x;
  ASSERT_TRUE(find_intersections(scene_of({ground, ball}), x).ok());
  const double chord = 2 * std::sin(kPi / 16);
  EXPECT_NEAR(total_length(x), 16 * chord, 1e-5);
  EXPECT_TRUE(closed(x));
}

TEST(Intersections, ModelMatricesPlaceTheMeshes) {
  // The sunk-sphere case with the ball moved and scaled by its model matrix (x2, up 0.4).
  TriangleMesh ground, ball;
  add_ground(ground, 5, 0, 1);
  add_sphere(ball, {0, 0, 0}, 0.45, 48, 24, 2);
  Scene s = scene_of({ground, ball});
  s.meshes[1].model = scene::identity();
  for (int i = 0; i < 3; ++i) s.meshes[1].model[i][i] = 2;
  s.meshes[1].model[2][3] = 0.4;
  Intersections x;
  ASSERT_TRUE(find_intersections(s, x).ok());
  const double rho = std::sqrt(0.9 * 0.9 - 0.4 * 0.4);
  EXPECT_NEAR(total_length(x), 2 * kPi * rho, 0.02 * 2 * kPi * rho);
  for (const auto& seg : x.segments) EXPECT_NEAR(seg.a[2], 0.0, 1e-6);
}

TEST(Intersections, TheBroadPhaseMissesNoPairThatABruteForceFinds) {
  // 160 random triangles, sizes from 1/1000 to 10x the unit cube they are scattered in (grid
  // levels from fine to one box over everything), each its own mesh: the segments of the whole
  // scene are those of the 12720 two-triangle scenes, pair by pair.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<TriangleMesh> meshes;
  for (int i = 0; i < 160; ++i) {
    const double size = std::pow(10.0, -3 + 4 * u(rng));
    const double c[3] = {u(rng), u(rng), u(rng)};
    TriangleMesh m;
    for (int k = 0; k < 3; ++k) add_vertex(m, c[0] + size * (u(rng) - 0.5), c[1] + size * (u(rng) - 0.5), c[2] + size * (u(rng) - 0.5));
    add_triangle(m, 0, 1, 2, i + 1);
    meshes.push_back(m);
  }
  Intersections all;
  ASSERT_TRUE(find_intersections(scene_of(meshes), all).ok());
  size_t pairs = 0;
  double length = 0;
  for (size_t i = 0; i < meshes.size(); ++i)
    for (size_t j = i + 1; j < meshes.size(); ++j) {
      Intersections x;
      ASSERT_TRUE(find_intersections(scene_of({meshes[i], meshes[j]}), x).ok());
      pairs += x.segments.size();
      length += total_length(x);
    }
  EXPECT_GT(pairs, 50u);
  EXPECT_EQ(all.segments.size(), pairs);
  EXPECT_NEAR(total_length(all), length, 1e-9 * length);
}

TEST(Intersections, BadTrianglesAreLeftOutAndBadIndicesNamed) {
  TriangleMesh ground, junk;
  add_ground(ground, 5, 0, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::uint32_t a = add_vertex(junk, 0, 0, -1), b = add_vertex(junk, nan, 0, 1), c = add_vertex(junk, 0, 1, 1);
  const std::uint32_t d = add_vertex(junk, 1, 1, -1), e = add_vertex(junk, 2, 2, 1);
  add_triangle(junk, a, b, c, 2);  // a NaN corner
  add_triangle(junk, d, e, e, 2);  // zero area
  Intersections x;
  ASSERT_TRUE(find_intersections(scene_of({ground, junk}), x).ok());
  EXPECT_TRUE(x.segments.empty());
  junk.indices.push_back(99);
  junk.indices.push_back(0);
  junk.indices.push_back(1);
  Status st = find_intersections(scene_of({ground, junk}), x);
  EXPECT_EQ(st.kind(), ErrorKind::Input);
  EXPECT_NE(st.message().find("mesh1"), std::string::npos) << st.message();
  IntersectionParams bad;
  bad.touch = -1;
  EXPECT_EQ(find_intersections(scene_of({ground}), x, bad).kind(), ErrorKind::Usage);
}

}  // namespace
}  // namespace inkwell::toon
