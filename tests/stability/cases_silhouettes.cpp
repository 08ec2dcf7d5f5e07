// gl::render_silhouettes, every method, on the hard meshes of the silhouette issue: an empty
// scene and geometry outside the frustum, an open quad (borders at analytic positions),
// degenerate triangles, a non-manifold T-edge, a floor through the near plane, folded faces.
#ifdef INKWELL_STABILITY_HAVE_GL
#include <inkwell/gl/silhouette_pass.h>

#include <algorithm>
#include <iterator>

#include <inkwell/test/render_test_util.h>
#include "hard_case.h"
#include "stability_util.h"

namespace inkwell::stability {
namespace {

using M = gl::SilhouetteMethod;
const M kMethods[] = {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges};

/// Every method on s: no error, both planes camera-sized, finite, in [0, 1], and {0, 1} only
/// for the methods that do not anti-alias (all but ImageSpace, silhouette_pass.h). Returns the
/// results by method.
std::vector<gl::SilhouetteResult> all_methods(const scene::Scene& s, const gbuffer::Camera& cam,
                                              const std::string& what) {
  std::vector<gl::SilhouetteResult> out;
  gl::Context* ctx = test::test_context();
  if (!ctx) return out;
  for (M m : kMethods) {
    SCOPED_TRACE(what + " " + gl::to_string(m));
    gl::SilhouetteParams p;
    p.method = m;
    gl::SilhouetteResult r;
    const Status st = gl::render_silhouettes(*ctx, s, cam, p, r);
    EXPECT_TRUE(st.ok()) << st.message();
    for (const PlaneF* plane : {&r.lines, &r.creases, &r.materials}) {
      EXPECT_TRUE(plane->same_size(cam.width, cam.height) && plane->channels == 1);
      size_t bad = 0, not_binary = 0;
      for (float v : plane->data) {
        bad += !(v >= 0.f && v <= 1.f);
        not_binary += m != M::ImageSpace && v != 0.f && v != 1.f;
      }
      EXPECT_EQ(bad, 0u) << "values outside [0, 1] or NaN";
      EXPECT_EQ(not_binary, 0u) << "values other than 0 and 1";
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool ink_near(const PlaneF& p, int x, int y, int r) {
  for (int yy = y - r; yy <= y + r; ++yy)
    for (int xx = x - r; xx <= x + r; ++xx)
      if (xx >= 0 && yy >= 0 && xx < p.width && yy < p.height && p.at(xx, yy) > 0.5f) return true;
  return false;
}

}  // namespace

void silhouettes_empty_and_outside() {
  // Nothing in view: no method may draw anything (and the camera's size still comes back).
  const gbuffer::Camera cam = test::simple_camera(64, 48, 50);
  for (const auto& [what, s] : std::vector<std::pair<const char*, scene::Scene>>{
           {"empty", scene::Scene{}},
           {"behind and beside", test::scene_of({test::quad(-1, 1, -1, 1, 5), test::quad(50, 60, -1, 1, -3)})}})
    for (const gl::SilhouetteResult& r : all_methods(s, cam, what))
      EXPECT_EQ(count_on(r.lines) + count_on(r.creases), 0u);
}

void silhouettes_open_quad_borders() {
  // A quad [-1, 1]^2 at z = -5 seen by simple_camera(64, 48, 50): its sides project to
  // x = 32 +- 50/5 = 22, 42 and y = 24 -+ 10 = 14, 34. Explicit edges and image space ink within
  // 1 px of each side's midpoint and not on the shared diagonal (no border, no crease there).
  const gbuffer::Camera cam = test::simple_camera(64, 48, 50);
  const std::vector<gl::SilhouetteResult> rs = all_methods(test::scene_of({test::quad(-1, 1, -1, 1, -5)}), cam, "quad");
  ASSERT_EQ(rs.size(), std::size(kMethods));
  for (size_t i = 0; i < rs.size(); ++i) {
    if (kMethods[i] != M::ExplicitEdges && kMethods[i] != M::ImageSpace) continue;
    SCOPED_TRACE(gl::to_string(kMethods[i]));
    const PlaneF& l = rs[i].lines;
    EXPECT_TRUE(ink_near(l, 22, 24, 1));
    EXPECT_TRUE(ink_near(l, 42, 24, 1));
    EXPECT_TRUE(ink_near(l, 32, 14, 1));
    EXPECT_TRUE(ink_near(l, 32, 34, 1));
    EXPECT_FALSE(ink_near(l, 35, 21, 1)) << "the shared diagonal is no border";
    EXPECT_EQ(count_on(rs[i].creases), 0u);
  }
}

void silhouettes_degenerate() {
  // A quad plus a collinear sliver and a triangle whose corners coincide (zero area): defined
  // output, no NaN (classify_edges leaves degenerate faces out).
  scene::TriangleMesh m = test::quad(-1, 1, -1, 1, -5);
  for (float v : {0.f, 0.f, -5.f, 0.5f, 0.f, -5.f, 1.f, 0.f, -5.f, 0.3f, 0.3f, -5.f}) m.positions.push_back(v);
  for (std::uint32_t i : {4u, 5u, 6u, 7u, 7u, 7u}) m.indices.push_back(i);
  for (int k = 0; k < 2; ++k) m.object_id.push_back(1), m.material_id.push_back(1);
  all_methods(test::scene_of({m}), test::simple_camera(64, 48, 50), "degenerate");
}

void silhouettes_non_manifold() {
  // Two coplanar triangles facing the camera and a fin on their shared edge: three faces on one
  // edge (non-manifold, counted as a crease): explicit edges must ink something.
  scene::TriangleMesh m;
  m.positions = {-1, -1, -5, 1, 1, -5, -1, 1, -5, 1, -1, -5, 0.2f, -0.2f, -4};
  m.indices = {0, 1, 2, 0, 3, 1, 0, 1, 4};
  m.object_id = {1, 1, 1};
  m.material_id = {1, 1, 1};
  const auto rs = all_methods(test::scene_of({m}), test::simple_camera(64, 48, 50), "T-edge");
  ASSERT_EQ(rs.size(), std::size(kMethods));
  EXPECT_GT(count_on(rs.back().lines) + count_on(rs.back().creases), 0u);
}

void silhouettes_near_plane() {
  // A floor from behind the camera to far ahead (y = -1, z from +5 to -50: the quad's rows -5..50
  // turned -90 deg about x, z = -y): edges cross the near plane and must be clipped, not
  // projected through w <= 0.
  scene::Scene s = test::scene_of({test::quad(-20, 20, -5, 50, 0)});
  s.meshes[0].model = test::rigid({1, 0, 0}, -90, {0, -1, 0});
  all_methods(s, test::simple_camera(64, 48, 50), "through near plane");
}

void silhouettes_folded() {
  // The same triangle twice with opposite windings (folded flat: n0 + n1 = 0, no outward side).
  scene::TriangleMesh m;
  m.positions = {-1, -1, -5, 1, -1, -5, 0, 1, -5};
  m.indices = {0, 1, 2, 1, 0, 2};
  m.object_id = {1, 1};
  m.material_id = {1, 1};
  all_methods(test::scene_of({m}), test::simple_camera(64, 48, 50), "folded");
}

}  // namespace inkwell::stability
#endif
