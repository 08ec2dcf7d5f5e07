// G-buffer hard cases: NaN / Inf / background in hand-filled planes (finalize_gbuffer) and in EXR
// files (write_exr_layers -> read_gbuffer), half-float normals longer than 1, 1x1 / 1xN / Nx1
// files, zero normals rotated to view space; in GL builds the G-buffer pass on non-finite, huge,
// degenerate and near-plane geometry and at 1x1 / 1xN / Nx1.
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hard_case.h"
#include <inkwell/test/scratch_dir.h>
#include "stability_util.h"

#ifdef INKWELL_STABILITY_HAVE_GL
#include <inkwell/gl/gbuffer_pass.h>

#include <inkwell/test/gbuffer_pass_util.h>
#include <inkwell/test/render_test_util.h>
#endif

namespace inkwell::stability {
namespace {

bool has_note(const gbuffer::GBuffer& gb, const std::string& what) {
  for (const auto& n : gb.notes)
    if (n.find(what) != std::string::npos) return true;
  return false;
}

/// Arnold-style EXR (N.R/G/B/A float or half, Z) of `normal` (3 ch) and `depth`.
void write_arnold(const std::string& path, const PlaneF& normal, const PlaneF& depth, gbuffer::SampleType type) {
  PlaneF n4(normal.width, normal.height, 4, 1.f);
  for (size_t i = 0; i < normal.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) n4.data[i * 4 + k] = normal.data[i * 3 + k];
  gbuffer::WriteParams wp;
  wp.type = type;
  const Status st = gbuffer::write_exr_layers(path, {{"N", &n4}, {"Z", &depth}}, wp);
  ASSERT_TRUE(st.ok()) << st.message();
}

Expected<gbuffer::GBuffer> read_arnold(const std::string& path) {
  gbuffer::ReadParams rp;
  rp.preset = "arnold";
  rp.semantics = {gbuffer::kNormal, gbuffer::kDepth};
  return gbuffer::read_gbuffer(path, rp);
}

}  // namespace

void gbuffer_finalize_non_finite() {
  // depth row 0: NaN, +Inf, -Inf, 1e10 (>= the 1e9 cutoff); normal (1,1) with a NaN component,
  // (2,1) with an Inf one; color (0,2) channel 1 NaN. Expected by counting what was put in:
  // valid 0 exactly on row 0, depth "1 NaN, 2 Inf", normal "1 NaN, 1 Inf" (whole vectors zeroed),
  // color "1 NaN, 0 Inf"; the 1e10 value is kept (background by the mask, not rewritten).
  gbuffer::GBuffer gb;
  gb.width = 4, gb.height = 3;
  PlaneF depth(4, 3, 1, 2.f), normal = constant_normals(4, 3, 0, 0, 1), color(4, 3, 4, 0.5f);
  depth.at(0, 0) = kNaN, depth.at(1, 0) = kInf, depth.at(2, 0) = -kInf, depth.at(3, 0) = 1e10f;
  normal.at(1, 1, 0) = kNaN, normal.at(2, 1, 2) = kInf;
  color.at(0, 2, 1) = kNaN;
  gb.planes[gbuffer::kDepth] = depth;
  gb.planes[gbuffer::kNormal] = normal;
  gb.planes[gbuffer::kColor] = color;
  ASSERT_TRUE(gbuffer::finalize_gbuffer(gb).ok());
  EXPECT_EQ(non_finite(gb), 0u);
  EXPECT_EQ(gb.valid.data, (std::vector<std::uint8_t>{0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(gb.planes[gbuffer::kDepth].at(3, 0), 1e10f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(gb.planes[gbuffer::kNormal].at(1, 1, k), 0.f);
    EXPECT_EQ(gb.planes[gbuffer::kNormal].at(2, 1, k), 0.f);
  }
  EXPECT_TRUE(has_note(gb, "depth: 1 NaN, 2 Inf")) << testing::PrintToString(gb.notes);
  EXPECT_TRUE(has_note(gb, "normal: 1 NaN, 1 Inf")) << testing::PrintToString(gb.notes);
  EXPECT_TRUE(has_note(gb, "color: 1 NaN, 0 Inf")) << testing::PrintToString(gb.notes);
}

void exr_non_finite_round_trip() {
  // The same injection through a float EXR: what the reader gives must obey the G-buffer
  // invariants (no NaN/Inf, valid 0 on the injected background), and the ink runs on it.
  test::ScratchDir dir;
  const int w = 9, h = 5;
  PlaneF depth(w, h, 1, 2.f), normal = constant_normals(w, h, 0, 0, 1);
  depth.at(0, 0) = kNaN, depth.at(1, 0) = kInf, depth.at(2, 0) = -kInf, depth.at(3, 0) = 1e10f;
  normal.at(5, 2, 1) = kNaN, normal.at(6, 2, 0) = -kInf;
  const std::string path = dir.file("nonfinite.exr");
  write_arnold(path, normal, depth, gbuffer::SampleType::Float);
  auto gb = read_arnold(path);
  ASSERT_TRUE(gb.ok()) << gb.status().message();
  ASSERT_EQ(gb->width, w);
  ASSERT_EQ(gb->height, h);
  EXPECT_EQ(non_finite(*gb), 0u);
  for (int x = 0; x < w; ++x) EXPECT_EQ(gb->valid.at(x, 0), x < 4 ? 0 : 1) << x;
  EXPECT_TRUE(has_note(*gb, "1 NaN, 2 Inf")) << testing::PrintToString(gb->notes);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(gb->planes[gbuffer::kNormal].at(5, 2, k), 0.f);
  ink_everywhere(*gb, {}, "ink on the file");
}

void exr_half_float_normals() {
  // Half EXR: 0.5774 stored as half reads back as 1183/2048 = 0.57763671875 exactly (10-bit
  // mantissa: 0.5774 * 2048 = 1182.5152 -> 1183), so N.N = 1.000977 > 1; depth 3 is exact in half.
  // The ink on the file then finds the 54.74 deg crease at crease_deg 50 (2 px x h rows).
  test::ScratchDir dir;
  const int w = 16, h = 8;
  PlaneF depth(w, h, 1, 3.f), normal = constant_normals(w, h, 0, 0, 1);
  for (int y = 0; y < h; ++y)
    for (int x = w / 2; x < w; ++x)
      for (int k = 0; k < 3; ++k) normal.at(x, y, k) = 0.5774f;
  const std::string path = dir.file("half.exr");
  write_arnold(path, normal, depth, gbuffer::SampleType::Half);
  auto gb = read_arnold(path);
  ASSERT_TRUE(gb.ok()) << gb.status().message();
  EXPECT_EQ(gb->planes[gbuffer::kNormal].at(w - 1, 0, 0), 0.57763671875f);
  EXPECT_EQ(gb->planes[gbuffer::kDepth].at(0, 0), 3.f);
  filters::InkParams p;
  p.silhouette = p.border = p.material = p.object = false;
  p.crease_span_px = 1;
  p.crease_deg = 50;
  ink_everywhere(*gb, p, "half normals from EXR", [&](const filters::InkMasks& m, const std::string&) {
    EXPECT_EQ(count_on(lines_of(m, filters::EdgeType::Crease)), 2u * h);
  });
}

void exr_tiny_images() {
  // 1x1, 1x7, 7x1 float files: read back with their size and every value bit for bit; the ink on
  // them gives clean masks (and none at 1x1, where nothing has a neighbour).
  test::ScratchDir dir;
  for (const auto& size : {std::pair{1, 1}, std::pair{1, 7}, std::pair{7, 1}}) {
    // Plain ints, not structured bindings: C++17 lets no lambda capture those (clang refuses).
    const int w = size.first, h = size.second;
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    PlaneF depth(w, h, 1), normal(w, h, 3);
    for (int i = 0; i < w * h; ++i) {
      depth.data[i] = 1.f + 0.37f * i;
      normal.data[i * 3] = 0.1f * i, normal.data[i * 3 + 1] = -0.2f, normal.data[i * 3 + 2] = 0.9f;
    }
    const std::string path = dir.file("tiny" + std::to_string(w) + "x" + std::to_string(h) + ".exr");
    write_arnold(path, normal, depth, gbuffer::SampleType::Float);
    auto gb = read_arnold(path);
    ASSERT_TRUE(gb.ok()) << gb.status().message();
    ASSERT_EQ(gb->width, w);
    ASSERT_EQ(gb->height, h);
    EXPECT_EQ(gb->planes[gbuffer::kDepth].data, depth.data);
    EXPECT_EQ(gb->planes[gbuffer::kNormal].data, normal.data);
    ink_everywhere(*gb, {}, "ink", [&](const filters::InkMasks& m, const std::string&) {
      if (w * h == 1) {
        EXPECT_EQ(m.coverage.data[0], 0.f);
      }
    });
  }
}

void normals_to_view_zero() {
  // A rotation of 90 deg about +y as the view rotation: (x, y, z) -> (-z, y, x) (rows (0,0,-1),
  // (0,1,0), (1,0,0)). Zero normals stay exactly zero (no 0/0), others come out unit length.
  gbuffer::GBuffer gb;
  gb.width = 3, gb.height = 1;
  PlaneF n(3, 1, 3, 0.f);
  n.at(1, 0, 2) = 2.f;  // (0, 0, 2): rotated and renormalised to (-1, 0, 0)
  n.at(2, 0, 0) = 1.f;  // (1, 0, 0) -> (0, 0, 1)
  gb.planes[gbuffer::kNormal] = n;
  ASSERT_TRUE(gbuffer::finalize_gbuffer(gb).ok());
  gbuffer::Camera cam;
  cam.view = {{{0, 0, -1, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 1}}};
  cam.width = 3, cam.height = 1;
  ASSERT_TRUE(gbuffer::normals_to_view(gb, cam).ok());
  const PlaneF& v = gb.planes[gbuffer::kNormal];
  const float want[9] = {0, 0, 0, -1, 0, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(v.data[i], want[i], 1e-7) << i;
  EXPECT_EQ(v.data[0], 0.f);
  EXPECT_EQ(gb.normal_space, gbuffer::NormalSpace::View);
}

#ifdef INKWELL_STABILITY_HAVE_GL
using test::render_every_format;
using test::valid_count;

void gbuffer_pass_hard_meshes() {
  const gbuffer::Camera cam = test::simple_camera(48, 36, 30);
  // NaN / Inf / 1e30 corners are dropped (noted); the quad [-1,1]^2 at z = -3 still covers its
  // 20 x 20 = 400 pixel centres (pinhole: 24 +- 30/3, 18 +- 10) at depth exactly 3 (a constant
  // interpolated view z).
  scene::TriangleMesh bad;
  bad.positions = {kNaN, 0, -5, 1,  0,  -5, 0,  1,     -5, -1, 0, -5, kInf, 0,
                   -5,   0, 1,  -5, -1, 0,  -5, 1e30f, 0,  -5, 0, 1,  -5};
  bad.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  bad.object_id = {1, 1, 1};
  bad.material_id = {1, 1, 1};
  const gbuffer::GBuffer gb =
      render_every_format(test::scene_of({bad, test::quad(-1, 1, -1, 1, -3, 2, 2)}), cam, "non-finite");
  EXPECT_EQ(valid_count(gb), 400u);
  for (size_t i = 0; i < gb.valid.data.size(); ++i)
    if (gb.valid.data[i]) {
      EXPECT_EQ(gb.planes.at(gbuffer::kDepth).data[i], 3.f);
    }
  EXPECT_TRUE(has_note(gb, "dropped")) << testing::PrintToString(gb.notes);
  // Zero-area triangles (collinear, two corners equal, all equal) and an empty scene: no pixel.
  scene::TriangleMesh deg;
  deg.positions = {-1, -1, -5, 0, 0, -5, 1, 1, -5, -1, 1, -5, -1, 1, -5, 1, -1, -5, 0, 0, -5};
  deg.indices = {0, 1, 2, 3, 4, 5, 6, 6, 6};
  EXPECT_EQ(valid_count(render_every_format(test::scene_of({deg}), cam, "degenerate")), 0u);
  EXPECT_EQ(valid_count(render_every_format(scene::Scene{}, cam, "empty")), 0u);
  // A floor y = -1 from z = +5 (behind the camera) to z = -50 (ahead), crossing the near plane:
  // where the ray of pixel row y (ry = -(y + 0.5 - cy) / f < 0) meets it, the planar depth is
  // t = -1 / ry (double); the float pass must give it to 1e-5 relative, background elsewhere.
  scene::Scene floor = test::scene_of({test::quad(-20, 20, -5, 50, 0)});
  floor.meshes[0].model = test::rigid({1, 0, 0}, -90, {0, -1, 0});
  const gbuffer::GBuffer f = render_every_format(floor, cam, "through near plane");
  size_t compared = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double ry = -(y + 0.5 - cam.cy) / cam.fy, rx = (x + 0.5 - cam.cx) / cam.fx;
      const double t = ry < 0 ? -1 / ry : 1e300;
      const bool hit = t <= 50 && std::abs(rx * t) <= 20;
      const bool margin = std::abs(t - 50) < 0.5 || std::abs(std::abs(rx * t) - 20) < 0.5;
      if (margin) continue;
      ASSERT_EQ(f.valid.at(x, y), hit ? 1 : 0) << x << "," << y;
      if (hit) {
        EXPECT_NEAR(f.planes.at(gbuffer::kDepth).at(x, y), t, 1e-5 * t) << x << "," << y;
        ++compared;
      }
    }
  EXPECT_GT(compared, 300u);
}

void gbuffer_pass_tiny_images() {
  // 1x1, 1x9, 9x1 cameras looking at a quad much larger than the view at z = -4: every pixel is
  // surface at depth exactly 4, normal exactly (0, 0, 1) (the face normal of a CCW quad facing +z).
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}}) {
    const std::string what = std::to_string(w) + "x" + std::to_string(h);
    const gbuffer::GBuffer gb =
        render_every_format(test::scene_of({test::quad(-50, 50, -50, 50, -4)}), test::simple_camera(w, h, 10), what);
    ASSERT_EQ(gb.width, w) << what;
    ASSERT_EQ(gb.height, h) << what;
    EXPECT_EQ(valid_count(gb), size_t(w) * h) << what;
    for (float d : gb.planes.at(gbuffer::kDepth).data) EXPECT_EQ(d, 4.f) << what;
    for (size_t i = 0; i < size_t(w) * h; ++i) EXPECT_EQ(gb.planes.at(gbuffer::kNormal).data[i * 3 + 2], 1.f) << what;
    ink_everywhere(gb, {}, what + " ink");
  }
}
void gbuffer_pass_winding() {
  // A sphere with every other triangle reversed (corner normals swapped along): nothing is culled
  // and normals are turned toward the viewer (gbuffer_pass.h), so the winding cannot change a
  // pixel: the same valid mask, and depth and normal within 1e-5 (the reversed corner order only
  // changes the rounding of the interpolation).
  const gbuffer::Camera cam = test::simple_camera(80, 60, 70);
  for (bool smooth : {true, false}) {
    SCOPED_TRACE(smooth ? "smooth" : "flat");
    const scene::TriangleMesh m = test::uv_sphere({0.2, 0.1, -5}, 1.6, 16, 8, smooth);
    scene::TriangleMesh flipped = m;
    for (size_t t = 0; t < flipped.triangle_count(); t += 2) {
      std::swap(flipped.indices[t * 3 + 1], flipped.indices[t * 3 + 2]);
      if (smooth)
        for (int k = 0; k < 3; ++k)
          std::swap(flipped.corner_normals[t * 9 + 3 + k], flipped.corner_normals[t * 9 + 6 + k]);
    }
    const gbuffer::GBuffer a = render_every_format(test::scene_of({m}), cam, "consistent");
    const gbuffer::GBuffer b = render_every_format(test::scene_of({flipped}), cam, "flipped");
    ASSERT_EQ(a.valid.data, b.valid.data);
    EXPECT_GT(valid_count(a), 500u);
    for (size_t i = 0; i < a.valid.data.size(); ++i) {
      if (!a.valid.data[i]) continue;
      ASSERT_NEAR(a.planes.at(gbuffer::kDepth).data[i], b.planes.at(gbuffer::kDepth).data[i], 1e-5);
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(a.planes.at(gbuffer::kNormal).data[i * 3 + k], b.planes.at(gbuffer::kNormal).data[i * 3 + k], 1e-5);
    }
  }
}
#endif

}  // namespace inkwell::stability
