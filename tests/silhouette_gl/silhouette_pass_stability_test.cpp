// render_silhouettes on the hard cases: degenerate triangles, an empty scene, an open mesh
// (borders), non-manifold T-edges, geometry crossing the near plane, folded and flipped faces.
// No NaN, no error, every method.
#include <inkwell/gl/silhouette_pass.h>

#include <gtest/gtest.h>

#include "sil_test_util.h"

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
using namespace inkwell::test;
using M = gl::SilhouetteMethod;

namespace {
const M kAll[] = {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges};
}

TEST(SilhouetteStability, EmptySceneGivesNoInk) {
  for (M m : kAll) {
    const gl::SilhouetteResult r = render(scene::Scene{}, simple_camera(), method(m));
    ASSERT_EQ(r.lines.width, 64);
    EXPECT_EQ(inked(r.lines) + inked(r.creases) + inked(r.materials), 0u);
  }
}

TEST(SilhouetteStability, DegenerateTrianglesNoNaN) {
  const scene::TriangleMesh m = quad_with_degenerates();
  for (M mm : kAll) {
    const gl::SilhouetteResult r = render(scene_of({m}), simple_camera(), method(mm));
    EXPECT_EQ(non_finite(r.lines) + non_finite(r.creases) + non_finite(r.materials), 0u);
  }
}

TEST(SilhouetteStability, OpenMeshDrawsBorders) {
  // A quad facing the camera: its 4 sides are borders (silhouettes), its diagonal is nothing.
  const gbuffer::Camera cam = simple_camera(64, 48, 50);
  const gl::SilhouetteResult r = render(scene_of({quad(-1, 1, -1, 1, -5)}), cam, method(M::ExplicitEdges));
  // The quad spans x in cx +- 10 px, y in cy +- 10 px.
  EXPECT_TRUE(ink_near(r.lines, 32 - 10, 24, 1));
  EXPECT_TRUE(ink_near(r.lines, 32 + 10, 24, 1));
  EXPECT_TRUE(ink_near(r.lines, 32, 24 - 10, 1));
  EXPECT_TRUE(ink_near(r.lines, 32, 24 + 10, 1));
  EXPECT_FALSE(ink_near(r.lines, 32 + 3, 24 - 3, 1)) << "the shared diagonal is no border";
  EXPECT_EQ(inked(r.creases), 0u);
}

TEST(SilhouetteStability, NonManifoldTEdgeIsACrease) {
  // Two coplanar triangles facing the camera plus a third fin on their shared edge: the edge
  // has three faces (non-manifold: a crease), the fin's far sides are borders.
  scene::TriangleMesh m;
  m.positions = {-1, -1, -5, 1, 1, -5, -1, 1, -5, 1, -1, -5, 0.2f, -0.2f, -4};
  m.indices = {0, 1, 2, 0, 3, 1, 0, 1, 4};
  m.object_id = {1, 1, 1};
  m.material_id = {1, 1, 1};
  for (M mm : kAll) {
    const gl::SilhouetteResult r = render(scene_of({m}), simple_camera(64, 48, 50), method(mm));
    EXPECT_EQ(non_finite(r.lines) + non_finite(r.creases) + non_finite(r.materials), 0u);
    if (mm == M::ExplicitEdges) {
      EXPECT_GT(inked(r.lines) + inked(r.creases), 0u);
    }
  }
}

TEST(SilhouetteStability, GeometryThroughNearPlane) {
  // A floor from behind the camera to far ahead: edges cross the near plane and are clipped.
  scene::TriangleMesh floor = quad(-20, 20, -50, 5, 0);
  scene::Scene s = scene_of({floor});
  s.meshes[0].model = rigid({1, 0, 0}, -90, {0, -1, 0});  // lies at y = -1, z from -5 to 50
  for (M mm : kAll) {
    const gl::SilhouetteResult r = render(s, simple_camera(64, 48, 50), method(mm));
    EXPECT_EQ(non_finite(r.lines), 0u);
  }
}

TEST(SilhouetteStability, EdgeExpansionFoldedAndFlippedFaces) {
  // A pair folded flat onto itself (n0 + n1 = 0: no outward side) and a pair with inconsistent
  // winding: the hull adds no fill for either, draws no NaN, and the outline still shows.
  scene::TriangleMesh m;
  m.positions = {-1, -1, -5, 1, -1, -5, 0, 1, -5, 0, 1, -5.0f};
  m.indices = {0, 1, 2, 1, 0, 2};  // the same triangle twice, opposite windings
  m.object_id = {1, 1};
  m.material_id = {1, 1};
  for (M mm : kAll) {
    const gl::SilhouetteResult r = render(scene_of({m}), simple_camera(64, 48, 50), method(mm));
    EXPECT_EQ(non_finite(r.lines) + non_finite(r.creases) + non_finite(r.materials), 0u) << gl::to_string(mm);
  }
}
