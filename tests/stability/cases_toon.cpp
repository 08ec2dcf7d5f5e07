// Toon hard cases: cel bands and the Gooch ramp at N.L = -1, 0, 1, at the thresholds and beyond
// (NaN, Inf); relighting zero, NaN, long and half-float normals; the mesh edge census on hinged,
// non-manifold, flipped and degenerate faces; and, in GL builds, the forward pass (render_toon)
// at the same N.L against the CPU shading functions, and on hard geometry.
#include <inkwell/toon/mesh_edges.h>
#include <inkwell/toon/relight.h>
#include <inkwell/toon/shading.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hard_case.h"
#include "stability_util.h"

#ifdef INKWELL_STABILITY_HAVE_GL
#include <inkwell/gl/toon_pass.h>

#include <inkwell/test/render_test_util.h>
#include <inkwell/test/toon_cases.h>
#endif

namespace inkwell::stability {
namespace {

using toon::Rgb;

void expect_rgb(const float* got, const Rgb& want, double tol, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << what << " channel " << k;
}

Rgb times(const Rgb& a, const Rgb& b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }

}  // namespace

void cel_band_extremes() {
  toon::CelParams p;  // dark_below 0.3, highlight_at 0.95
  const float below_dark = std::nextafter(p.dark_below, -2.f), below_hi = std::nextafter(p.highlight_at, -2.f);
  // Expected bands by the definitions (shading.h): "below dark_below is dark", "at or above
  // highlight_at is the highlight", out-of-range values clamp, NaN falls into the dark band.
  struct Row {
    float n_dot_l;
    int two, three;  // band with 2 tones, with 3 tones; 1 tone is always band 1
  };
  const Row rows[] = {{-1.f, 0, 0},         {0.f, 0, 0},        {1.f, 1, 2},
                      {p.dark_below, 1, 1}, {below_dark, 0, 0}, {p.highlight_at, 1, 2},
                      {below_hi, 1, 1},     {1.0000001f, 1, 2}, {-1.0000001f, 0, 0},
                      {kNaN, 0, 0},         {kInf, 1, 2},       {-kInf, 0, 0}};
  const Rgb kd{0.5f, 0.25f, 1.f};
  for (const Row& r : rows)
    for (int tones : {1, 2, 3}) {
      p.tones = tones;
      const int want = tones == 1 ? 1 : tones == 2 ? r.two : r.three;
      const std::string what = "N.L " + std::to_string(r.n_dot_l) + " tones " + std::to_string(tones);
      EXPECT_EQ(toon::cel_band(r.n_dot_l, p), want) << what;
      const Rgb c = toon::cel_shade(r.n_dot_l, kd, p);
      const Rgb e = want == 0 ? times(p.dark, kd) : want == 1 ? times(p.light, kd) : p.highlight;
      expect_rgb(c.data(), e, 0, what);
    }
}

void gooch_ramp_ends() {
  // Gooch et al. 1998: colour = t k_warm + (1 - t) k_cool, t = (1 + N.L) / 2 clamped to [0, 1],
  // k_cool = (0, 0, b) + alpha k_d, k_warm = (y, y, 0) + beta k_d; evaluated here in double.
  const toon::GoochParams p;  // b = y = 0.4, alpha 0.2, beta 0.6
  const Rgb kd{0.5f, 0.25f, 1.f};
  auto ref = [&](double t) {
    const double cool[3] = {p.alpha * kd[0], p.alpha * kd[1], p.b + p.alpha * kd[2]};
    const double warm[3] = {p.y + p.beta * kd[0], p.y + p.beta * kd[1], p.beta * kd[2]};
    return Rgb{float(t * warm[0] + (1 - t) * cool[0]), float(t * warm[1] + (1 - t) * cool[1]),
               float(t * warm[2] + (1 - t) * cool[2])};
  };
  // NaN reads the cool end (documented); +-Inf and |N.L| > 1 clamp.
  const std::pair<float, double> rows[] = {{-1.f, 0},  {0.f, 0.5}, {1.f, 1},  {kNaN, 0},      {kInf, 1},
                                           {-kInf, 0}, {2.f, 1},   {-2.f, 0}, {1.0000001f, 1}};
  for (auto [n, t] : rows) {
    EXPECT_EQ(toon::gooch_t(n), float(t)) << n;
    const Rgb c = toon::gooch_shade(n, 0.f, kd, p);
    expect_rgb(c.data(), ref(t), 1e-6, "gooch N.L " + std::to_string(n));
  }
  // Highlight max(N.H, 0)^s added in white: 1 at N.H = 1, 0 at N.H <= 0 and NaN; s = 0 gives 1
  // wherever N.H > 0 (no pow(0, 0), which differs between drivers).
  toon::GoochParams h = p;
  h.highlight = true;
  const std::pair<float, float> hl[] = {{1.f, 1.f}, {0.f, 0.f}, {-1.f, 0.f}, {kNaN, 0.f}, {2.f, 1.f}};
  for (auto [nh, add] : hl) {
    const Rgb c = toon::gooch_shade(0.f, nh, kd, h);
    const Rgb base = ref(0.5);
    expect_rgb(c.data(), {base[0] + add, base[1] + add, base[2] + add}, 1e-6, "N.H " + std::to_string(nh));
  }
  h.shininess = 0;
  EXPECT_NEAR(toon::gooch_shade(0.f, 1e-30f, kd, h)[0], ref(0.5)[0] + 1, 1e-6);
  const std::vector<float> ramp = toon::gooch_ramp_texels(p);
  ASSERT_EQ(ramp.size(), size_t(p.ramp_size) * 4);
  const float first[4] = {0, 0, p.b, p.alpha}, last[4] = {p.y, p.y, 0, p.beta};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(ramp[k], first[k]);
    EXPECT_NEAR(ramp[ramp.size() - 4 + k], last[k], 1e-7);
  }
}

void relight_hard_normals() {
  // 7x1 pixels: unit +z, zero, NaN (zeroed by the reader), length 3, half-float (c,c,c), background,
  // facing away (-z). Light (0,0,1): N.L = 1, 0, 0, 1, 1/sqrt3, -, -1 after normalisation
  // (zero normals read N.L = 0, relight.h).
  const float c = 1183.f / 2048.f;
  const float n[7][3] = {{0, 0, 1}, {0, 0, 0}, {0, kNaN, 0}, {0, 0, 3}, {c, c, c}, {0, 0, 1}, {0, 0, -1}};
  PlaneF normal(7, 1, 3), depth(7, 1, 1, 2.f);
  for (int i = 0; i < 7; ++i)
    for (int k = 0; k < 3; ++k) normal.at(i, 0, k) = n[i][k];
  depth.at(5, 0) = 1e10f;
  const gbuffer::GBuffer gb = finalized(7, 1, depth, normal);
  const double n_dot_l[7] = {1, 0, 0, 1, 1 / std::sqrt(3.0), 0, -1};
  toon::RelightParams rp;
  rp.to_light = {0, 0, 1};
  const toon::CelParams cel;
  const toon::GoochParams gooch;
  PlaneF a, b;
  ASSERT_TRUE(toon::relight_cel(gb, cel, rp, a).ok());
  ASSERT_TRUE(toon::relight_gooch(gb, gooch, rp, b).ok());
  ASSERT_EQ(non_finite(a) + non_finite(b), 0u);
  for (int i = 0; i < 7; ++i) {
    const std::string what = "pixel " + std::to_string(i);
    if (i == 5) {  // background: every channel 0
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(a.at(i, 0, k), 0.f);
        EXPECT_EQ(b.at(i, 0, k), 0.f);
      }
      continue;
    }
    EXPECT_EQ(a.at(i, 0, 3), 1.f) << what;
    EXPECT_EQ(b.at(i, 0, 3), 1.f) << what;
    const Rgb want_cel = n_dot_l[i] < cel.dark_below ? times(cel.dark, rp.base_color) : times(cel.light, rp.base_color);
    expect_rgb(&a.at(i, 0, 0), want_cel, 1e-6, "cel " + what);
    const double t = (1 + n_dot_l[i]) / 2;
    for (int k = 0; k < 3; ++k) {
      const double cool = (k == 2 ? gooch.b : 0) + gooch.alpha * rp.base_color[k];
      const double warm = (k < 2 ? gooch.y : 0) + gooch.beta * rp.base_color[k];
      EXPECT_NEAR(b.at(i, 0, k), t * warm + (1 - t) * cool, 1e-6) << "gooch " << what << " channel " << k;
    }
  }
}

void mesh_edges_hard_faces() {
  // Two triangles hinged on the edge (0,0,0)-(1,0,0): T1 in the xy plane (normal +z), T2's free
  // corner at (0.5, -cos a, -sin a): its normal (0, -sin a, cos a) makes the angle a with +z, so
  // cos_dihedral = cos a exactly, and crease_deg 60 makes a crease of 61 deg, not of 59 deg.
  for (double deg : {59.0, 61.0}) {
    const double a = deg * 3.14159265358979323846 / 180;
    scene::TriangleMesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, float(-std::cos(a)), float(-std::sin(a))};
    m.indices = {0, 1, 2, 1, 0, 3};
    toon::MeshEdges e;
    ASSERT_TRUE(toon::classify_edges(m, e).ok());
    ASSERT_EQ(e.edges.size(), 5u);
    EXPECT_EQ(e.count(toon::kEdgeBorder), 4u);
    EXPECT_EQ(e.count(toon::kEdgeCrease), deg > 60 ? 1u : 0u) << deg;
    for (const toon::MeshEdge& ed : e.edges)
      if (ed.face1 >= 0) {
        EXPECT_NEAR(ed.cos_dihedral, std::cos(a), 1e-6);
      }
  }
  // A T-edge: a third triangle (a fin) on the same edge of a flat pair: 3 faces = non-manifold,
  // counted as a crease. A flipped pair: both faces traverse the edge the same way.
  scene::TriangleMesh t;
  t.positions = {0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 0.5f, -1, 0, 0.5f, 0, 1};
  t.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  toon::MeshEdges et;
  ASSERT_TRUE(toon::classify_edges(t, et).ok());
  EXPECT_EQ(et.count(toon::kEdgeNonManifold), 1u);
  EXPECT_EQ(et.count(toon::kEdgeCrease), 1u);
  scene::TriangleMesh f = t;
  f.indices = {0, 1, 2, 0, 1, 3};
  toon::MeshEdges ef;
  ASSERT_TRUE(toon::classify_edges(f, ef).ok());
  EXPECT_EQ(ef.count(toon::kEdgeFlipped), 1u);
  EXPECT_EQ(ef.count(toon::kEdgeCrease), 1u);
  // Degenerate faces (a repeated corner, a collinear sliver, a NaN corner) take part in no test:
  // only T1's three borders remain, and every face normal is finite ((0,0,0) for the bad ones).
  scene::TriangleMesh d;
  d.positions = {0, 0, 0, 1, 0, 0, 0.5f, 1, 0, 2, 0, 0, kNaN, 0, 0};
  d.indices = {0, 1, 2, 0, 0, 1, 0, 1, 3, 0, 4, 1};
  toon::MeshEdges ed;
  ASSERT_TRUE(toon::classify_edges(d, ed).ok());
  EXPECT_EQ(ed.degenerate_faces, 3u);
  EXPECT_EQ(ed.edges.size(), 3u);
  EXPECT_EQ(ed.count(toon::kEdgeBorder), 3u);
  for (float v : ed.face_normals) EXPECT_TRUE(std::isfinite(v));
  for (const toon::MeshEdge& e : ed.edges) EXPECT_TRUE(std::isfinite(e.cos_dihedral));
}

#ifdef INKWELL_STABILITY_HAVE_GL
namespace {

gl::ToonResult draw(const scene::Scene& s, const gbuffer::Camera& cam, const gl::ToonPassParams& p) {
  return test::render_toon_here(s, cam, p);
}

}  // namespace

void toon_pass_ndotl_extremes() {
  // A quad facing the camera filling the image: every corner normal is (0,0,1), so N.L = L.z for
  // the light L = (sqrt(1 - lz^2), 0, lz): -1, 0, 1 exactly. Each pixel must equal the CPU shading
  // function at that N.L: 1e-6 for cel (same float arithmetic), 2e-5 for Gooch (the GLSL ramp is a
  // GL_LINEAR texture lookup, exact only to the texture unit's filtering precision). At N.L equal
  // to a threshold the float rounding of L.z decides: either neighbouring band, nothing else.
  const test::NdotLCase c;
  const scene::Scene& s = c.scene;
  const Rgb kd = c.kd;
  const gbuffer::Camera& cam = c.cam;
  gl::ToonPassParams p = c.params;
  for (float lz : c.ndotl) {
    p.light = test::light_with_ndotl(lz);
    const bool at_threshold = lz == p.cel.dark_below || lz == p.cel.highlight_at;
    for (int tones : {1, 2, 3})
      for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch}) {
        if (sh == gl::ToonShading::Gooch && tones > 1) continue;
        p.cel.tones = tones;
        p.shading = sh;
        const std::string what =
            "N.L " + std::to_string(lz) + " tones " + std::to_string(tones) + " " + gl::to_string(sh);
        const gl::ToonResult r = draw(s, cam, p);
        ASSERT_EQ(r.color.pixel_count(), size_t(cam.width) * cam.height) << what;
        ASSERT_EQ(non_finite(r.color), 0u) << what;
        std::vector<Rgb> allowed;
        if (sh == gl::ToonShading::Gooch) {
          allowed = {toon::gooch_shade(lz, 0.f, kd, p.gooch)};
        } else if (!at_threshold) {
          allowed = {toon::cel_shade(lz, kd, p.cel)};
        } else {
          allowed = {toon::cel_shade(lz, kd, p.cel), toon::cel_shade(std::nextafter(lz, -2.f), kd, p.cel)};
        }
        const double tol = sh == gl::ToonShading::Gooch ? 2e-5 : 1e-6;
        for (size_t i = 0; i < r.color.pixel_count(); ++i) {
          const float* c = &r.color.data[i * 4];
          ASSERT_EQ(c[3], 1.f) << what;
          bool ok = false;
          for (const Rgb& e : allowed)
            ok = ok || (std::abs(c[0] - e[0]) <= tol && std::abs(c[1] - e[1]) <= tol && std::abs(c[2] - e[2]) <= tol);
          ASSERT_TRUE(ok) << what << ": pixel " << i << " = (" << c[0] << ", " << c[1] << ", " << c[2] << "), CPU ("
                          << allowed[0][0] << ", " << allowed[0][1] << ", " << allowed[0][2] << ")";
        }
      }
  }
}

void toon_pass_hard_geometry() {
  // simple_camera(48, 36, 30): a quad [-1, 1]^2 at z = -3 projects to cx +- 30/3 = 24 +- 10,
  // cy +- 10: 20 x 20 = 400 pixel centres (its edges lie on pixel boundaries, no tie). With zero
  // corner normals it is shaded at N.L = 0 (toon_pass.h: "zero normals give N.L = 0"), i.e. in the
  // dark band. A point and a collinear sliver, an empty scene, and quads behind the camera or
  // beside the frustum cover no pixel. No NaN anywhere, alpha 1 exactly where valid.
  const gbuffer::Camera cam = test::simple_camera(48, 36, 30);
  scene::TriangleMesh zero = test::quad(-1, 1, -1, 1, -3);
  zero.corner_normals.assign(18, 0.f);
  scene::TriangleMesh degenerate;
  degenerate.positions = {0, 0, -2, 0, 0, -2, 0, 0, -2, -1, -1, -2, 1, 1, -2, 2, 2, -2};
  degenerate.indices = {0, 1, 2, 3, 4, 5};
  const std::vector<std::tuple<const char*, scene::Scene, size_t>> cases = {
      {"zero normals", test::scene_of({zero}), 400},
      {"degenerate", test::scene_of({degenerate}), 0},
      {"empty", scene::Scene{}, 0},
      {"behind and beside", test::scene_of({test::quad(-1, 1, -1, 1, 5), test::quad(50, 60, -1, 1, -3)}), 0}};
  for (const auto& [what, s, covered_want] : cases)
    for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch})
      for (bool extras : {false, true}) {
        gl::ToonPassParams p;
        p.shading = sh;
        p.gooch.highlight = extras;
        p.surface_angle = extras ? 0.2f : 0.f;
        const std::string label = std::string(what) + " " + gl::to_string(sh) + (extras ? " +highlight/angle" : "");
        const gl::ToonResult r = draw(s, cam, p);
        ASSERT_EQ(r.color.channels, 4) << label;
        EXPECT_EQ(non_finite(r.color) + non_finite(r.gbuffer), 0u) << label;
        size_t covered = 0;
        for (size_t i = 0; i < r.gbuffer.valid.data.size(); ++i) {
          covered += r.gbuffer.valid.data[i];
          EXPECT_EQ(r.color.data[i * 4 + 3], r.gbuffer.valid.data[i] ? 1.f : 0.f) << label;
          if (r.gbuffer.valid.data[i] && !extras) {
            const Rgb kd = p.default_base_color;
            const Rgb want =
                sh == gl::ToonShading::Cel ? toon::cel_shade(0.f, kd, p.cel) : toon::gooch_shade(0.f, 0.f, kd, p.gooch);
            expect_rgb(&r.color.data[i * 4], want, sh == gl::ToonShading::Cel ? 1e-6 : 2e-5, label);
          }
        }
        EXPECT_EQ(covered, covered_want) << label;
      }
}
#endif

}  // namespace inkwell::stability
