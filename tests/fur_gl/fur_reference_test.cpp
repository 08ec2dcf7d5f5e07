// gl::render_fur_reference: the strands the shell textures are slices of, drawn as geometry.
// Its strand count against the texture area the surface maps (derived here from the mesh), the
// shells converging toward it, and its hard cases.
#include <inkwell/gl/fur_pass.h>
#include <inkwell/gl/fur_reference.h>
#include <inkwell/scene/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

#include "fur_test_scene.h"

namespace gl = inkwell::gl;
namespace scene = inkwell::scene;
using namespace inkwell::test;

namespace {


gl::FurPassParams params() {
  gl::FurPassParams p;
  p.length = 0.15f;
  p.texture_scale = 1.5f;
  p.gbuffer = false;
  return p;
}

// Texture area (texels^2) the fur pass maps onto the mesh: each face projected along its dominant
// axis (fur_pass.h), times (texture_scale * texture_size)^2.
double texture_area(const scene::TriangleMesh& m, double tiles_per_unit, int size) {
  double area = 0;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) p[k][c] = m.positions[m.indices[t * 3 + k] * 3 + c];
    const double a[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double b[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    area += 0.5 * std::max({std::abs(n[0]), std::abs(n[1]), std::abs(n[2])});  // the projected area
  }
  const double texels = tiles_per_unit * size;
  return area * texels * texels;
}

double rmse_over_white(const inkwell::PlaneF& a, const inkwell::PlaneF& b) {
  double se = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    const float* p = &a.data[i * 4];
    const float* q = &b.data[i * 4];
    if (p[3] <= 0 && q[3] <= 0) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = (p[c] + 1 - p[3]) - (q[c] + 1 - q[3]);
      se += d * d / 3;
    }
    ++n;
  }
  return n ? std::sqrt(se / n) : 0;
}

double coverage_sum(const inkwell::PlaneF& c) {
  double s = 0;
  for (size_t i = 0; i < c.pixel_count(); ++i) s += c.data[i * 4 + 3];
  return s;
}

}  // namespace

TEST(FurReference, OneStrandPerRootCopyInTheMappedTextureArea) {
  gl::Context* ctx = test_context();
  if (!ctx) GTEST_SKIP() << "no OpenGL context";
  const scene::Scene s = fur_sphere();
  const gl::FurPassParams p = params();
  gl::FurReference r;
  ASSERT_TRUE(gl::render_fur_reference(*ctx, s, fur_camera(), p, {2}, r).ok());
  // density strands per texel^2 of the tile, every copy counted: the expected count is density
  // times the mapped area; Poisson scatter of ~20,000 roots is under 1 %, the faces' edges
  // (a root on a shared edge counted twice or not at all) far less.
  const double expected = p.strands.density * texture_area(s.meshes[0].mesh, p.texture_scale, p.strands.texture_size);
  EXPECT_GT(expected, 5000);
  EXPECT_NEAR(static_cast<double>(r.strands), expected, 0.03 * expected);
}

double fur_error(const scene::Scene& s, const gl::FurPassParams& p, const gl::FurReference& ref) {
  gl::FurResult f;
  const inkwell::Status st = gl::render_fur(*test_context(), s, fur_camera(), p, f);
  EXPECT_TRUE(st.ok()) << st.message();
  return rmse_over_white(f.color, ref.color);
}

// Shells alone converge toward the strands; fins make up for few shells; a fin that shows a
// slice of the strands (the default) errs less than one that piles up the whole tile.
TEST(FurReference, ShellsConvergeAndFinsHelpAgainstTheStrands) {
  gl::Context* ctx = test_context();
  if (!ctx) GTEST_SKIP() << "no OpenGL context";
  const scene::Scene s = fur_sphere();
  gl::FurPassParams p = params();
  gl::FurReference ref;
  ASSERT_TRUE(gl::render_fur_reference(*ctx, s, fur_camera(), p, {4}, ref).ok());
  p.fins = false;
  double previous = 1e9;
  for (int shells : {2, 8, 32}) {
    p.shells = shells;
    const double e = fur_error(s, p, ref);
    EXPECT_LT(e, previous) << shells << " shells, no fins";
    previous = e;
  }
  p.shells = 8;
  const double without = fur_error(s, p, ref);
  p.fins = true;
  const double slice = fur_error(s, p, ref);
  p.fin_slab_texels = static_cast<float>(p.strands.texture_size);
  const double whole_tile = fur_error(s, p, ref);
  EXPECT_LT(slice, without) << "8 shells: fins fill the silhouette";
  EXPECT_LT(slice, whole_tile) << "the whole tile on every fin over-covers";
  EXPECT_LT(slice, 0.1);
  // Coverage: the shells' fuzzy outline covers about what the strands do (within 10 %).
  p.fin_slab_texels = 0;
  p.shells = 32;
  gl::FurResult f;
  ASSERT_TRUE(gl::render_fur(*ctx, s, fur_camera(), p, f).ok());
  EXPECT_NEAR(coverage_sum(f.color), coverage_sum(ref.color), 0.1 * coverage_sum(ref.color));
}

TEST(FurReference, FiniteDeterministicAndChecked) {
  gl::Context* ctx = test_context();
  if (!ctx) GTEST_SKIP() << "no OpenGL context";
  const scene::Scene s = fur_sphere();
  gl::FurReference a, b;
  ASSERT_TRUE(gl::render_fur_reference(*ctx, s, fur_camera(), params(), {2}, a).ok());
  ASSERT_TRUE(gl::render_fur_reference(*ctx, s, fur_camera(), params(), {2}, b).ok());
  EXPECT_EQ(a.color.data, b.color.data);
  for (float v : a.color.data) ASSERT_TRUE(std::isfinite(v) && v >= 0 && v <= 1.0001f) << v;
  gl::FurReference untouched;
  const inkwell::Status st = gl::render_fur_reference(*ctx, s, fur_camera(), params(), {9}, untouched);
  EXPECT_EQ(st.kind(), inkwell::ErrorKind::Usage);
  EXPECT_NE(st.message().find("supersample = 9"), std::string::npos) << st.message();
  EXPECT_TRUE(untouched.color.data.empty());
  gl::FurPassParams files = params();
  files.shell_images = {"a.png", "b.png"};
  EXPECT_EQ(gl::render_fur_reference(*ctx, s, fur_camera(), files, {2}, untouched).kind(), inkwell::ErrorKind::Usage);
  // A mapping that would place hundreds of millions of strands is refused before anything is made.
  gl::FurPassParams dense = params();
  dense.texture_scale = 400;
  const inkwell::Status too_many = gl::render_fur_reference(*ctx, s, fur_camera(), dense, {2}, untouched);
  EXPECT_EQ(too_many.kind(), inkwell::ErrorKind::Input);
  EXPECT_NE(too_many.message().find("strands"), std::string::npos) << too_many.message();
  // An empty scene: all background, no strands.
  gl::FurReference empty;
  ASSERT_TRUE(gl::render_fur_reference(*ctx, scene::Scene{}, fur_camera(), params(), {2}, empty).ok());
  EXPECT_EQ(empty.strands, 0u);
  EXPECT_EQ(coverage_sum(empty.color), 0.0);
}
