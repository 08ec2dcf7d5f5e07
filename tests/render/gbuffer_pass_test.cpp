// render_gbuffer on hand-built geometry: depth and normal at pixel centres derived by hand
// (or by the double-precision ray caster of render_test_util.h), ids, background, flat vs
// smooth normals, back faces, winding, visibility, normal spaces, packed formats.
#include <inkwell/filters/packed_format.h>
#include <inkwell/gl/gbuffer_pass.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <inkwell/test/gl_test_context.h>
#include <inkwell/test/render_test_util.h>

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace filters = inkwell::filters;
namespace scene = inkwell::scene;
using inkwell::test::RefHit;
using inkwell::test::Vec3d;

namespace {

gbuffer::GBuffer render(const scene::Scene& s, const gbuffer::Camera& cam, gl::GBufferPassParams p = {}) {
  gbuffer::GBuffer gb;
  gl::Context* ctx = inkwell::test::test_context();
  if (!ctx) return gb;
  const inkwell::Status st = gl::render_gbuffer(*ctx, s, cam, p, gb);
  EXPECT_TRUE(st.ok()) << st.message();
  return gb;
}

struct Comparison {
  size_t compared = 0, skipped = 0, coverage = 0, ids = 0;
  double depth_rel = 0, normal = 0;
};

// Every pixel against the ray caster, skipping pixels whose centre lies within `margin`
// (barycentric) of an edge or where two surfaces are within 1e-4 relative depth.
Comparison compare_to_reference(const gbuffer::GBuffer& gb, const scene::Scene& s, const gbuffer::Camera& cam,
                                bool view_normals = false, double margin = 1e-3) {
  Comparison c;
  const inkwell::PlaneF& depth = gb.planes.at(gbuffer::kDepth);
  const inkwell::PlaneF& normal = gb.planes.at(gbuffer::kNormal);
  const inkwell::PlaneF* object = gb.find(gbuffer::kObjectId);
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const RefHit r = inkwell::test::ray_cast(s, cam, x, y, view_normals);
      // A miss next to an edge: probe the half-pixel ring; if any probe hits, skip this pixel.
      bool near_edge = r.hit && (r.margin < margin || r.gap < 1e-4);
      if (!r.hit) {
        for (double dx : {-0.05, 0.05})
          for (double dy : {-0.05, 0.05}) {
            gbuffer::Camera shifted = cam;
            shifted.cx -= dx, shifted.cy -= dy;
            near_edge = near_edge || inkwell::test::ray_cast(s, shifted, x, y, view_normals).hit;
          }
      }
      if (near_edge) {
        ++c.skipped;
        continue;
      }
      ++c.compared;
      const bool hit = gb.valid.at(x, y) != 0;
      if (hit != r.hit) {
        ++c.coverage;
        continue;
      }
      if (!hit) continue;
      c.depth_rel = std::max(c.depth_rel, std::abs(depth.at(x, y) - r.depth) / r.depth);
      for (int k = 0; k < 3; ++k) c.normal = std::max(c.normal, std::abs(double(normal.at(x, y, k)) - r.normal[k]));
      if (object && object->at(x, y) != float(r.object)) ++c.ids;
    }
  }
  return c;
}

void expect_matches_reference(const Comparison& c, double depth_tol = 1e-5, double normal_tol = 1e-4) {
  EXPECT_GT(c.compared, 100u);
  EXPECT_EQ(c.coverage, 0u);
  EXPECT_EQ(c.ids, 0u);
  EXPECT_LE(c.depth_rel, depth_tol);
  EXPECT_LE(c.normal, normal_tol);
  std::printf("[reference] compared %zu px (skipped %zu near edges): max depth rel %.3g, max normal %.3g\n",
              c.compared, c.skipped, c.depth_rel, c.normal);
}

}  // namespace

// Camera: 64x48, f = 50 px, c = (32, 24), view = identity. A quad at z = -5 spanning
// x, y in [-1, 1]: pixel centre col + 0.5 maps to x = (col + 0.5 - 32) / 50 * 5 = (col - 31.5) / 10,
// so |x| < 1 <=> col in 22..41; y = -(row - 23.5) / 10, |y| < 1 <=> row in 14..33. Depth is 5
// exactly, the normal (0, 0, 1), object 7, material 3; every other pixel is background.
TEST(GBufferPass, QuadAtKnownDepthIsExactAtPixelCentres) {
  const auto cam = inkwell::test::simple_camera();
  const auto gb = render(inkwell::test::scene_of({inkwell::test::quad(-1, 1, -1, 1, -5, 7, 3)}), cam);
  ASSERT_EQ(gb.width, 64);
  ASSERT_EQ(gb.height, 48);
  const auto& d = gb.planes.at(gbuffer::kDepth);
  const auto& n = gb.planes.at(gbuffer::kNormal);
  const auto& ob = gb.planes.at(gbuffer::kObjectId);
  const auto& ma = gb.planes.at(gbuffer::kMaterialId);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool inside = x >= 22 && x <= 41 && y >= 14 && y <= 33;
      ASSERT_EQ(gb.valid.at(x, y), inside ? 1 : 0) << x << "," << y;
      if (inside) {
        EXPECT_NEAR(d.at(x, y), 5.0f, 5.0f * 1e-6f);
        EXPECT_FLOAT_EQ(n.at(x, y, 0), 0.0f);
        EXPECT_FLOAT_EQ(n.at(x, y, 1), 0.0f);
        EXPECT_FLOAT_EQ(n.at(x, y, 2), 1.0f);
        EXPECT_EQ(ob.at(x, y), 7.0f);
        EXPECT_EQ(ma.at(x, y), 3.0f);
      } else {
        EXPECT_EQ(d.at(x, y), 1e10f);
        EXPECT_EQ(n.at(x, y, 0) * n.at(x, y, 0) + n.at(x, y, 1) * n.at(x, y, 1) + n.at(x, y, 2) * n.at(x, y, 2), 0.0f);
        EXPECT_EQ(ob.at(x, y), 0.0f);
        EXPECT_EQ(ma.at(x, y), 0.0f);
      }
    }
  }
  EXPECT_EQ(gb.normal_space, gbuffer::NormalSpace::World);
  EXPECT_EQ(gb.intrinsics.fx, 50);
  EXPECT_EQ(gb.intrinsics.cx, 32);
  EXPECT_EQ(gb.intrinsics.cy, 24);
  EXPECT_TRUE(inkwell::test::has_note(gb, "planar view depth"));
}

// The plane z = -5 - x / 2 (view = identity). Along the ray (u, v, -1) d, u = (col + 0.5 - cx) / fx:
// -d = -5 - u d / 2, so d = 5 / (1 - u / 2); its normal is (1/2, 0, 1) / |.| (faces the camera).
TEST(GBufferPass, TiltedPlaneDepthMatchesTheHandDerivation) {
  const auto cam = inkwell::test::simple_camera();
  scene::TriangleMesh m;
  m.positions = {-3, -3, -3.5f, 3, -3, -6.5f, 3, 3, -6.5f, -3, 3, -3.5f};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.object_id = {1, 1};
  m.material_id = {1, 1};
  const auto gb = render(inkwell::test::scene_of({m}), cam);
  const auto& d = gb.planes.at(gbuffer::kDepth);
  const auto& n = gb.planes.at(gbuffer::kNormal);
  const double len = std::sqrt(1.25);
  size_t checked = 0;
  double worst = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double u = (x + 0.5 - 32) / 50, v = -(y + 0.5 - 24) / 50;
      const double depth = 5 / (1 - u / 2);
      const double px = u * depth, py = v * depth;
      if (std::abs(px) > 2.95 || std::abs(py) > 2.95) continue;  // clear of the quad's border
      ASSERT_EQ(gb.valid.at(x, y), 1) << x << "," << y;
      worst = std::max(worst, std::abs(d.at(x, y) - depth) / depth);
      EXPECT_NEAR(n.at(x, y, 0), 0.5 / len, 1e-6);
      EXPECT_NEAR(n.at(x, y, 1), 0.0, 1e-6);
      EXPECT_NEAR(n.at(x, y, 2), 1.0 / len, 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LE(worst, 2e-6) << "planar depth from the interpolated view-space z must be float-exact";
  std::printf("[tilted plane] %zu px, max depth rel error %.3g\n", checked, worst);
}

// Moving the camera (rigid V) and the mesh by V^-1 leaves the view-space scene unchanged: the
// same depths, and world normals = V^-1's rotation applied to the view-space ones.
TEST(GBufferPass, CameraAndModelTransformsCompose) {
  const auto cam0 = inkwell::test::simple_camera();
  auto cam = cam0;
  cam.view = inkwell::test::rigid({1, 2, 3}, 40, {1, -2, 3});
  scene::Scene moved = inkwell::test::scene_of({inkwell::test::uv_sphere({0.3, -0.2, -6}, 1.5, 24, 12, true)});
  moved.meshes[0].model = inkwell::test::rigid_inverse(cam.view);
  const scene::Scene still = inkwell::test::scene_of({inkwell::test::uv_sphere({0.3, -0.2, -6}, 1.5, 24, 12, true)});
  const auto a = render(still, cam0);
  const auto b = render(moved, cam);
  const auto inv = inkwell::test::rigid_inverse(cam.view);
  size_t hits = 0;
  double worst_d = 0, worst_n = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (!a.valid.at(x, y) || !b.valid.at(x, y)) continue;
      ++hits;
      const float da = a.planes.at(gbuffer::kDepth).at(x, y), db = b.planes.at(gbuffer::kDepth).at(x, y);
      worst_d = std::max(worst_d, double(std::abs(da - db) / da));
      const auto& na = a.planes.at(gbuffer::kNormal);
      for (int i = 0; i < 3; ++i) {
        const double expect = inv[i][0] * na.at(x, y, 0) + inv[i][1] * na.at(x, y, 1) + inv[i][2] * na.at(x, y, 2);
        worst_n = std::max(worst_n, std::abs(expect - b.planes.at(gbuffer::kNormal).at(x, y, i)));
      }
    }
  }
  EXPECT_GT(hits, 300u);
  EXPECT_LE(worst_d, 1e-5);
  EXPECT_LE(worst_n, 1e-4);
  expect_matches_reference(compare_to_reference(b, moved, cam));
}

TEST(GBufferPass, SmoothAndFlatNormalsMatchTheRayCaster) {
  auto cam = inkwell::test::simple_camera(96, 72, 80);
  cam.view = inkwell::test::rigid({0, 1, 0}, 20, {0.5, 0, -1});
  for (bool smooth : {true, false}) {
    SCOPED_TRACE(smooth ? "smooth" : "flat");
    const scene::Scene s = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, -6}, 1.8, 20, 10, smooth)});
    const auto gb = render(s, cam);
    expect_matches_reference(compare_to_reference(gb, s, cam));
  }
  // Flat shading is piecewise constant: neighbouring pixels differ only across triangle edges,
  // so many pixel pairs are exactly equal; smooth shading varies almost everywhere.
  const scene::Scene flat = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, -6}, 1.8, 20, 10, false)});
  const scene::Scene smooth = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, -6}, 1.8, 20, 10, true)});
  auto equal_pairs = [&](const gbuffer::GBuffer& gb) {
    size_t n = 0;
    const auto& p = gb.planes.at(gbuffer::kNormal);
    for (int y = 0; y < gb.height; ++y)
      for (int x = 0; x + 1 < gb.width; ++x)
        if (gb.valid.at(x, y) && gb.valid.at(x + 1, y) && p.at(x, y, 0) == p.at(x + 1, y, 0) &&
            p.at(x, y, 1) == p.at(x + 1, y, 1) && p.at(x, y, 2) == p.at(x + 1, y, 2))
          ++n;
    return n;
  };
  EXPECT_GT(equal_pairs(render(flat, cam)), 5 * equal_pairs(render(smooth, cam)) + 100);
}

// A quad wound clockwise seen from the camera: its face normal points away (0, 0, -1) and is
// turned toward the viewer; likewise smooth corner normals that point away.
TEST(GBufferPass, BackFacesTurnTowardTheViewer) {
  const auto cam = inkwell::test::simple_camera();
  auto cw = inkwell::test::quad(-1, 1, -1, 1, -5);
  std::swap(cw.indices[1], cw.indices[2]);
  std::swap(cw.indices[4], cw.indices[5]);
  auto away = inkwell::test::quad(-1, 1, -1, 1, -5);
  away.corner_normals.assign(18, 0.f);
  for (int c = 0; c < 6; ++c) away.corner_normals[c * 3 + 2] = -1.f;
  for (const auto& m : {cw, away}) {
    const auto gb = render(inkwell::test::scene_of({m}), cam);
    EXPECT_EQ(gb.valid.at(32, 24), 1);
    EXPECT_FLOAT_EQ(gb.planes.at(gbuffer::kNormal).at(32, 24, 2), 1.0f);
  }
  // From inside a sphere every visible face is a back face: all normals face the viewer.
  const scene::Scene inside = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, 0}, 4, 24, 12, true)});
  const auto gb = render(inside, cam);
  const auto& n = gb.planes.at(gbuffer::kNormal);
  size_t hits = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (!gb.valid.at(x, y)) continue;
      ++hits;
      const Vec3d ray{(x + 0.5 - 32) / 50, -(y + 0.5 - 24) / 50, -1};
      EXPECT_LT(n.at(x, y, 0) * ray[0] + n.at(x, y, 1) * ray[1] + n.at(x, y, 2) * ray[2], 0.0);
    }
  }
  EXPECT_EQ(hits, 64u * 48u);
  expect_matches_reference(compare_to_reference(gb, inside, cam));
}

TEST(GBufferPass, InconsistentWindingGivesTheSameImage) {
  auto cam = inkwell::test::simple_camera(80, 60, 70);
  for (bool smooth : {true, false}) {
    SCOPED_TRACE(smooth ? "smooth" : "flat");
    auto m = inkwell::test::uv_sphere({0.2, 0.1, -5}, 1.6, 16, 8, smooth);
    auto flipped = m;
    for (size_t t = 0; t < flipped.triangle_count(); t += 2) {  // every other triangle reversed
      std::swap(flipped.indices[t * 3 + 1], flipped.indices[t * 3 + 2]);
      if (smooth)
        for (int k = 0; k < 3; ++k) std::swap(flipped.corner_normals[t * 9 + 3 + k], flipped.corner_normals[t * 9 + 6 + k]);
    }
    const auto a = render(inkwell::test::scene_of({m}), cam);
    const auto b = render(inkwell::test::scene_of({flipped}), cam);
    ASSERT_EQ(a.valid.data, b.valid.data);
    for (size_t i = 0; i < a.valid.data.size(); ++i) {
      if (!a.valid.data[i]) continue;
      EXPECT_NEAR(a.planes.at(gbuffer::kDepth).data[i], b.planes.at(gbuffer::kDepth).data[i], 1e-5);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(a.planes.at(gbuffer::kNormal).data[i * 3 + k], b.planes.at(gbuffer::kNormal).data[i * 3 + k], 1e-5);
    }
  }
}

TEST(GBufferPass, NearerSurfaceWinsInEitherDrawOrder) {
  const auto cam = inkwell::test::simple_camera();
  const auto far_quad = inkwell::test::quad(-2, 1, -1, 1, -5, 1, 1);
  const auto near_quad = inkwell::test::quad(-1, 2, -1.5, 0.5, -3, 2, 2);
  for (const auto& s : {inkwell::test::scene_of({far_quad, near_quad}), inkwell::test::scene_of({near_quad, far_quad})}) {
    const auto gb = render(s, cam);
    expect_matches_reference(compare_to_reference(gb, s, cam));
    // Pixel (32, 24): ray (0.01, -0.01, -1): inside both quads; the near one (object 2, z = -3) wins.
    EXPECT_EQ(gb.planes.at(gbuffer::kObjectId).at(32, 24), 2.0f);
    EXPECT_NEAR(gb.planes.at(gbuffer::kDepth).at(32, 24), 3.0f, 3e-6f);
  }
}

// The `far` scene's regime: clip 0.1 .. 1e5, surfaces 6e4 away and 10 units apart.
TEST(GBufferPass, FarSurfacesStayOrdered) {
  const auto cam = inkwell::test::simple_camera(64, 48, 50, 0.1, 1e5);
  const auto back = inkwell::test::quad(-50000, 50000, -50000, 50000, -60010, 1, 1);
  const auto front = inkwell::test::quad(-5000, 5000, -5000, 5000, -60000, 2, 2);
  const scene::Scene s = inkwell::test::scene_of({front, back});
  const auto gb = render(s, cam);
  EXPECT_EQ(gb.planes.at(gbuffer::kObjectId).at(32, 24), 2.0f);
  EXPECT_EQ(gb.planes.at(gbuffer::kObjectId).at(2, 2), 1.0f);
  expect_matches_reference(compare_to_reference(gb, s, cam), 1e-6);
}

TEST(GBufferPass, ViewSpaceNormalsAreTheRotatedWorldNormals) {
  auto cam = inkwell::test::simple_camera();
  cam.view = inkwell::test::rigid({1, 0.3, 0}, 25, {0, 0.5, -1});
  const scene::Scene s = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0.5, -6}, 1.5, 24, 12, true)});
  gl::GBufferPassParams p;
  p.normals = gbuffer::NormalSpace::View;
  const auto view = render(s, cam, p);
  const auto world = render(s, cam);
  EXPECT_EQ(view.normal_space, gbuffer::NormalSpace::View);
  ASSERT_EQ(view.valid.data, world.valid.data);
  const auto& nv = view.planes.at(gbuffer::kNormal);
  const auto& nw = world.planes.at(gbuffer::kNormal);
  for (size_t i = 0; i < view.valid.data.size(); ++i) {
    if (!view.valid.data[i]) continue;
    for (int r = 0; r < 3; ++r) {
      const double expect = cam.view[r][0] * nw.data[i * 3] + cam.view[r][1] * nw.data[i * 3 + 1] +
                            cam.view[r][2] * nw.data[i * 3 + 2];
      EXPECT_NEAR(nv.data[i * 3 + r], expect, 1e-5);
    }
  }
  expect_matches_reference(compare_to_reference(view, s, cam, true));
}

TEST(GBufferPass, IdsOffKeepsCoverage) {
  const auto cam = inkwell::test::simple_camera();
  const scene::Scene s = inkwell::test::scene_of({inkwell::test::uv_sphere({0, 0, -6}, 1.5, 24, 12, true)});
  gl::GBufferPassParams p;
  p.ids = false;
  const auto a = render(s, cam, p);
  const auto b = render(s, cam);
  EXPECT_FALSE(a.has(gbuffer::kObjectId));
  EXPECT_FALSE(a.has(gbuffer::kMaterialId));
  EXPECT_EQ(a.valid.data, b.valid.data);
  EXPECT_EQ(a.planes.at(gbuffer::kDepth).data, b.planes.at(gbuffer::kDepth).data);
}

// rgba16 / rgba8 targets against the CPU codec applied to the float32 render (the same
// formulas): every code within one step. Raw decodes (renormalize off) so that a normal
// component's step is exactly 2/N; depth compared in 1/z, where one code is (1/near - 1/far)/N.
TEST(GBufferPass, PackedFormatsEqualTheCodecOfTheFloatRender) {
  auto cam = inkwell::test::simple_camera(96, 72, 80, 0.5, 40);
  cam.view = inkwell::test::rigid({0, 1, 0.2}, 15, {0, 0, -0.5});
  scene::TriangleMesh plane;
  plane.positions = {-6, -3, -4, 6, -3, -4, 6, -3, -30, -6, -3, -30};
  plane.indices = {0, 1, 2, 0, 2, 3};
  const scene::Scene s = inkwell::test::scene_of(
      {inkwell::test::uv_sphere({0, 0, -6}, 1.5, 24, 12, true), inkwell::test::uv_sphere({1.5, 0.5, -9}, 1.5, 16, 8, false), plane});
  gl::GBufferPassParams p;
  p.renormalize = false;
  const auto f32 = render(s, cam, p);
  for (auto f : {filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8}) {
    SCOPED_TRACE(filters::to_string(f));
    const double N = f == filters::GBufferFormat::Rgba8 ? 255 : 65535;
    gbuffer::GBuffer expect;
    filters::UnpackParams u;
    u.renormalize = false;
    ASSERT_TRUE(filters::quantize_through(f32, f, expect,
                                          {static_cast<float>(cam.near_clip), static_cast<float>(cam.far_clip)}, u)
                    .ok());
    p.format = f;
    const auto got = render(s, cam, p);
    ASSERT_EQ(got.valid.data, f32.valid.data);
    const double near_f = static_cast<float>(cam.near_clip), far_f = static_cast<float>(cam.far_clip);
    const double step_inv_z = (1 / near_f - 1 / far_f) / N;
    size_t exact = 0, total = 0;
    double worst_n = 0, worst_z = 0;
    for (size_t i = 0; i < got.valid.data.size(); ++i) {
      if (!got.valid.data[i]) continue;
      ++total;
      bool same = true;
      for (int k = 0; k < 3; ++k) {
        const double d = std::abs(double(got.planes.at(gbuffer::kNormal).data[i * 3 + k]) -
                                  expect.planes.at(gbuffer::kNormal).data[i * 3 + k]);
        worst_n = std::max(worst_n, d * N / 2);  // in codes
        same = same && d == 0;
      }
      const double dz = std::abs(1.0 / got.planes.at(gbuffer::kDepth).data[i] - 1.0 / expect.planes.at(gbuffer::kDepth).data[i]);
      worst_z = std::max(worst_z, dz / step_inv_z);
      exact += same && dz == 0;
    }
    EXPECT_LE(worst_n, 1.0 + 1e-3);
    EXPECT_LE(worst_z, 1.0 + 1e-2);
    std::printf("[%s] %zu px, %.1f %% identical to the CPU codec; max normal diff %.3f codes, depth %.3f codes\n",
                filters::to_string(f), total, 100.0 * exact / std::max<size_t>(total, 1), worst_n, worst_z);
    EXPECT_EQ(inkwell::test::non_finite_values(got), 0u);
  }
}
