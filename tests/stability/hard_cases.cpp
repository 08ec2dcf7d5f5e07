// The stability suite: every numerical hard case named in the earlier issues, in one table.
// Each row: name, stage, input, expected value, and how that value was derived. The checks are
// in cases_*.cpp; each runs on the CPU and, where it has a GL side, on the GL driver of this run
// (ctest runs the binary on llvmpipe and again with GALLIUM_DRIVER=softpipe). A listener prints
//   stability: <N> cases, <P> passed, <F> failed (driver: <GALLIUM_DRIVER or llvmpipe>)
// at the end. The robustness promise it checks: no NaN escapes, no crash, CPU and GLSL agree
// within a stated tolerance.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "hard_case.h"
#include "stability_util.h"

namespace inkwell::stability {
namespace {

#ifdef INKWELL_STABILITY_HAVE_GL
#define GL_ONLY(fn) fn
#else
#define GL_ONLY(fn) nullptr
#endif

// Tolerances used below (stated once):
//  T_INK   CPU vs GLSL ink: identical centre lines, styled masks and coverage within 1e-6
//          (tests/gl_ink/README.md tolerance 1; contexts with GL_ARB_gpu_shader_fp64).
//  T_SUM   float sums: |got - exact| <= 4 n u sum|w v| (n taps, u = 2^-24; Higham's bound).
//  T_CEL   cel colours 1e-6 (same float products); T_GOOCH 2e-5 (GLSL ramp through GL_LINEAR).
//  T_FUR   fur formulas 1e-6 absolute (values <= 1; the lecture's wrong form is off by 0.25).
const std::vector<HardCase> kCases = {
    // ---- filters: separable Sobel-kin kernels, CPU (OpenCV) and GLSL (gl::sobel_gl) ----
    {"sobel_constant_plane_is_zero", "filters cpu+glsl",
     "17x9x3 plane of 0.7; sobel3/sobel5/scharr3/prewitt3, normalized or not",
     "gx = gy = 0 exactly on the CPU; GLSL within T_SUM of 0",
     "derivative taps are antisymmetric (sum 0) and the replicate border keeps the plane constant: the exact "
     "correlation is 0; OpenCV pairs the taps (w(v - v) = 0)",
     sobel_constant_plane},
    {"sobel_unit_step_response", "filters cpu+glsl", "17x9 plane, 0 left of column 8, 1 from it on",
     "gx = the double correlation exactly (small integers); normalized, 1 on columns 7 and 8 = the maximum",
     "brute-force double correlation with the published taps (Sobel 1968, Scharr 2000, Prewitt 1970), replicate "
     "border; step_response = sum(smoothing) x sum(positive derivative taps)",
     sobel_unit_step},
    {"sobel_1x1_1xN_Nx1", "filters cpu+glsl", "1x1, 1x23, 23x1, 2x1, 1x2 planes of the ramp 0.25 (x + y)",
     "equal to the double correlation, exactly (1x1: 0)",
     "dyadic values and integer taps: every partial sum is exact in float, in any order", sobel_tiny_sizes},
    {"sobel_rejects_nan_and_inf", "filters cpu+glsl", "9x5x2 plane with NaN, +Inf or -Inf at pixel (3, 2)",
     "Input error naming pixel (3, 2); outputs untouched",
     "sobel.h / sobel_gl.h contract: non-finite input is an error, never filtered (GLSL 0 * NaN = NaN)",
     sobel_rejects_non_finite},
    {"sobel_cancellation_cpu_and_glsl", "filters cpu+glsl", "17x9x4 plane of 1000 + u, u in [-1, 1) (fixed LCG)",
     "gx, gy within T_SUM (|v| <= 1001) of the double correlation, CPU and GLSL",
     "double-precision correlation with the published taps; the bound is Higham's for an n-term float sum",
     sobel_cancellation_parity},
    {"packed_zero_normal_and_background", "filters cpu",
     "4x1: zero normal (valid), +z, background, +x; depth "
     "2, 4, 1e10, 2; through rgba8 and rgba16",
     "valid copied; zero normal decodes to 1/N per component (not "
     "renormalised); background normal 0, depth 0; depths 2 and 4 exact",
     "the codec by hand (packed_format.h): code = round((n+1)/2 N) = (N+1)/2 for 0, n' = 2 code/N - 1 = 1/N; "
     "1/z linear over [near, far] = [2, 4] is exact at both ends",
     packed_zero_normal_and_background},
    // ---- ink: filters::detect_ink and gl::detect_ink, every kernel x float32/rgba16/rgba8 ----
    {"ink_background_value_invariance", "ink cpu+glsl",
     "20x16, depth 2 | 2.4, normals +z | +x, a 6x6 hole of depth 1e10, 1e30, FLT_MAX, +Inf, -Inf, NaN",
     "every line type identical to the 1e10 hole's; masks finite in [0, 1]; GLSL = CPU within T_INK",
     "invariance: finalize_gbuffer marks the hole invalid whatever its value, and no kernel footprint may "
     "contain an invalid pixel, so the value cannot reach a filter",
     ink_background_values},
    {"ink_all_background", "ink cpu+glsl", "12x9, depth 1e10, normals 0 everywhere", "coverage 0 everywhere",
     "no surface pixel: nothing can be a line", ink_all_background},
    {"ink_constant_surface_no_ink", "ink cpu+glsl", "17x9, depth 3, normals +z", "coverage exactly 0",
     "D2 of a constant 1/z is 0 and equal normals have no turn (zero gradient)", ink_constant_surface},
    {"ink_depth_step_silhouette", "ink cpu+glsl", "24x12, depth 2 (x < 12) | 4, normals +z",
     "silhouette lines = column 11 exactly, no crease",
     "1/z = 0.5 | 0.25: D2 = 0.5 - 1 + 0.25 = -0.25 at x = 11 (relative 50 % > depth_rel 1 %), +0.25 on the far "
     "side, 0 elsewhere; the nearer pixel carries the line",
     ink_depth_step},
    {"ink_normal_step_crease_pair", "ink cpu+glsl", "24x12, depth 3, normals +z (x < 12) | +x",
     "crease lines = columns 11 and 12 exactly, no silhouette",
     "a 90 deg turn > crease_deg 60; ink.h thins the band to the 2-px pair where the turn peaks, which the "
     "input's mirror symmetry about x = 12 puts at (11, 12)",
     ink_normal_step},
    {"ink_crease_59_61_deg", "ink cpu+glsl", "24x10, normals +z | (sin a, 0, cos a), a = 59 and 61 deg, crease_deg 60",
     "61: 2 px per row; 59: none",
     "turn = a exactly (each side's normals are constant); cos 59 - cos 60 = 0.015 "
     "is far above float rounding of the cosine test",
     ink_crease_threshold},
    {"ink_half_float_normals", "ink cpu+glsl", "16x8, normals +z | (c, c, c), c = half(0.5774) = 1183/2048, N.N > 1",
     "no NaN; crease_deg 50: 2 px per row; crease_deg 60: none",
     "by hand: 0.5774 * 2048 = 1182.5 -> 1183; angle = acos(c / (sqrt3 c)) = acos(1/sqrt3) = 54.74 deg whatever c",
     ink_half_float_normals},
    {"ink_zero_nan_long_normals", "ink cpu+glsl",
     "16x8, a column of zero normals, one with a NaN component, and "
     "the field scaled to length 3",
     "clean masks; length-3 creases = unit-length creases",
     "the cosine test A.B < cos(t)|A||B| is invariant under scaling; the reader zeroes NaN vectors",
     ink_zero_nan_long_normals},
    {"ink_1x1_1xN_Nx1", "ink cpu+glsl",
     "1x1, 1x9, 9x1, 2x1, 1x2, 1x40, 40x1 with depth and normal steps, "
     "background at the far end",
     "clean masks; 1x1: no ink; the surface pixel next to the background is a silhouette",
     "a 1x1 image has no neighbour to differ from; ink.h: a surface pixel next to background is a silhouette",
     ink_tiny_images},
    {"ink_grazing_planes_no_ink", "ink cpu+glsl",
     "40x16 perspective planes at 0.02, 0.2, 0.9 rad from grazing "
     "(1.1 deg: depth 45..224 over the image)",
     "coverage exactly 0",
     "1/z on a plane is affine in the pixel position (z = 1.5 / (sin t - cos t ry), in double), so its second "
     "difference is 0 up to rounding, far below depth_rel; the normal is constant",
     ink_grazing_planes},
    {"ink_id_steps_nearer_pixel", "ink cpu+glsl",
     "16x12, an object id step 5 | 6, then a material id step 1 | 2, "
     "between columns 7 and 8, depth 2 | 2.01",
     "that type's lines = column 7 exactly; no silhouette, no other type",
     "ink.h: the nearer pixel of the pair carries an id line (2 < 2.01); the 0.5 % jump is below depth_rel "
     "(relative D2 = 0.0025 / 0.5)",
     ink_id_steps},
    {"ink_extreme_depths", "ink cpu+glsl", "8x8 depths 1e-30 | 2e-30, 1e-38 | 1, 1e8 | 9e8",
     "both backends succeed with clean, equal masks, or both fail with an Input error starting \"ink: \"",
     "1/z or D2 may overflow float: that is reported, never turned into NaN (ink.h)", ink_extreme_depths},
    {"ink_openexr_test_images", "ink cpu+glsl",
     "../shared/data/openexr-images TestImages AllHalfValues (every half "
     "value), BrightRingsNanInf (NaN, Inf), WideFloatRange (1e-38..1e38) as normal and depth planes, via the reader",
     "no NaN left by the reader; ink clean and equal across backends (T_INK), or the same Input error \"ink: \"",
     "reader invariants (gbuffer.h); ink.h error contract. Skipped without ../shared (fails under CI=true)",
     ink_openexr_test_images},
    // ---- toon ----
    {"cel_band_at_extremes_and_thresholds", "toon cpu",
     "N.L = -1, 0, 1, dark_below, highlight_at, one ulp below each, 1 + 1e-7, -1 - 1e-7, NaN, +-Inf; 1-3 tones",
     "bands by the table in the case (1 tone: always light); colours dark*kd, light*kd, highlight",
     "definitions (shading.h): below dark_below is dark, at or above highlight_at the highlight, clamped, NaN dark",
     cel_band_extremes},
    {"gooch_ramp_ends", "toon cpu", "N.L = -1, 0, 1, NaN, +-Inf, +-2; N.H = 1, 0, -1, NaN, 2 with the highlight",
     "k_cool at t = 0, k_warm at t = 1, their mean at N.L = 0 (1e-6); highlight +1 / +0",
     "Gooch et al. 1998 in double: t = (1 + N.L)/2 clamped, k_cool = (0,0,b) + alpha kd, k_warm = (y,y,0) + "
     "beta kd; NaN reads the cool end",
     gooch_ramp_ends},
    {"relight_hard_normals", "toon cpu",
     "7x1 G-buffer: +z, zero, NaN, length 3, half (c,c,c), background, -z; "
     "light +z",
     "N.L = 1, 0, 0, 1, 1/sqrt3, -, -1 -> cel and Gooch colours (1e-6); background (0,0,0,0); alpha 1",
     "normalisation by hand; zero normals read N.L = 0 (relight.h); Gooch formula in double", relight_hard_normals},
    {"mesh_edges_hinge_tedge_flip_degenerate", "toon cpu",
     "hinged triangle pairs at 59 and 61 deg; a T-edge (3 faces); a flipped pair; a repeated-corner, a collinear "
     "and a NaN-corner face",
     "cos_dihedral = cos a (1e-6), crease only at 61; 1 non-manifold edge; 1 flipped edge; "
     "3 degenerate faces, only the good face's 3 borders",
     "construction: the free corner (0.5, -cos a, -sin a) "
     "gives the normal (0, -sin a, cos a); the census rules of mesh_edges.h",
     mesh_edges_hard_faces},
    {"toon_pass_ndotl_extremes", "toon glsl",
     "camera-facing quad, light with N.L = -1, 0, 1 and at each threshold; "
     "cel 1-3 tones and Gooch",
     "every pixel = the CPU shading function at that N.L (T_CEL, T_GOOCH); at a "
     "threshold one of the two neighbouring bands",
     "all corner normals are +z: N.L = L.z exactly; the CPU "
     "functions share the shader's text",
     GL_ONLY(toon_pass_ndotl_extremes)},
    {"toon_pass_hard_geometry", "toon glsl",
     "48x36: quad with zero corner normals, point and sliver triangles, "
     "empty scene, quads behind and beside the camera",
     "no NaN; 400 / 0 / 0 / 0 covered pixels; alpha = valid; "
     "zero normals shaded at N.L = 0",
     "pinhole projection: [-1,1]^2 at z = -3 with f = 30 spans 24 +- 10 x 18 +- 10 "
     "pixel centres; zero area rasterises to nothing",
     GL_ONLY(toon_pass_hard_geometry)},
    // ---- silhouettes: gl::render_silhouettes, all six methods ----
    {"silhouettes_empty_and_outside", "silhouettes glsl", "empty scene; quads behind and beside the camera",
     "no ink from any method", "nothing is in view", GL_ONLY(silhouettes_empty_and_outside)},
    {"silhouettes_open_quad_borders", "silhouettes glsl", "quad [-1,1]^2 at z = -5, 64x48, f = 50",
     "explicit_edges and image_space ink within 1 px of x = 22, 42 and y = 14, 34; not on the diagonal",
     "pinhole: 32 +- 50/5, 24 +- 10; the diagonal is shared by two coplanar faces",
     GL_ONLY(silhouettes_open_quad_borders)},
    {"silhouettes_degenerate_triangles", "silhouettes glsl", "quad + collinear sliver + coincident corners",
     "every method: no error, planes finite in [0, 1], {0, 1} except image_space",
     "classify_edges leaves zero-area faces out (no NaN normal)", GL_ONLY(silhouettes_degenerate)},
    {"silhouettes_non_manifold_t_edge", "silhouettes glsl", "two coplanar faces and a fin on their shared edge",
     "as above, and explicit_edges inks something", "3 faces on an edge count as a crease (mesh_edges.h)",
     GL_ONLY(silhouettes_non_manifold)},
    {"silhouettes_through_near_plane", "silhouettes glsl", "floor y = -1 from z = +5 (behind the camera) to -50",
     "every method: no error, finite, in range", "edges crossing the near plane are clipped",
     GL_ONLY(silhouettes_near_plane)},
    {"silhouettes_folded_faces", "silhouettes glsl", "one triangle twice, opposite windings (n0 + n1 = 0)",
     "every method: no error, finite, in range", "edge expansion adds no fill for a fold (silhouette_pass.h)",
     GL_ONLY(silhouettes_folded)},
    // ---- fur ----
    {"fur_formulas_hard_points", "fur cpu+glsl",
     "V || N, V perp N, V.N = 1 + 1e-7, N.L = +-1, P = 0, 1, 2, 64, zero, "
     "NaN and Inf vectors, L = -V; sin^P at c = +-1, 1 + 1e-7, NaN; shadow at D < 0, 0, D_max, > D_max, Inf, NaN, "
     "D_max = 0",
     "values in the case's table, T_FUR, on the CPU and in GLSL",
     "by hand from K = Kd sin(N,L)^Pd + Ks sin(N,H)^Ps (sin^2 = 1 - cos^2; e.g. 0.2 * 0.9^32), fin = max(0, "
     "2|sin| - 1), S = clamp(D) (1 - Smin)/Dmax + Smin",
     fur_formulas_hard_points},
    {"fur_pass_degenerate_meshes", "fur glsl",
     "quad + zero-area triangles; quad with zero corner normals; empty "
     "scene; mesh without triangles",
     "no error, no NaN, coverage in [0, 1]; drawn > 0, empty = 0 with no fins",
     "no geometry, no fragment; degenerate faces have no edges (mesh_edges.h)", GL_ONLY(fur_pass_hard_meshes)},
    // ---- gbuffer I/O ----
    {"gbuffer_finalize_nan_inf_counts", "gbuffer cpu",
     "4x3 planes: depth NaN, +Inf, -Inf, 1e10; normal NaN and Inf "
     "components; color NaN",
     "valid 0 on row 0 only; notes 1 NaN, 2 Inf (depth), 1 NaN, 1 Inf (normal), 1 NaN "
     "(color); no NaN left; 1e10 kept",
     "counting the injected values; gbuffer.h invariants", gbuffer_finalize_non_finite},
    {"exr_nan_inf_round_trip", "gbuffer io", "9x5 float EXR (Arnold names) with NaN/Inf depth and normals",
     "read back finite, valid 0 exactly on the 4 injected pixels, counts noted; ink clean (T_INK)",
     "counting the injected values", exr_non_finite_round_trip},
    {"exr_half_float_normals", "gbuffer io", "16x8 half EXR, normals +z | 0.5774 (c,c,c), depth 3",
     "normal reads 0.57763671875 exactly, depth 3; ink crease_deg 50: 2 px per row",
     "half rounding by hand (1183/2048); angle acos(1/sqrt3) = 54.74 deg", exr_half_float_normals},
    {"exr_1x1_1xN_Nx1", "gbuffer io", "1x1, 1x7, 7x1 float EXR files", "same size, values bit for bit; ink clean",
     "float EXR stores float32 exactly", exr_tiny_images},
    {"normals_to_view_zero_normals", "gbuffer cpu", "normals (0,0,0), (0,0,2), (1,0,0); 90 deg rotation about +y",
     "(0,0,0) exactly, (-1,0,0), (0,0,1)", "rotation by hand; zero stays zero (no 0/0)", normals_to_view_zero},
    {"gbuffer_pass_hard_meshes", "gbuffer glsl",
     "NaN / Inf / 1e30 corners beside a quad; zero-area triangles; empty "
     "scene; a floor through the near plane; float32, rgba16, rgba8",
     "no NaN in any plane; quad 400 px at depth 3 exactly; degenerate/empty 0 px; floor depth = -1/ry (1e-5 rel.)",
     "pinhole projection; ray-plane intersection in double", GL_ONLY(gbuffer_pass_hard_meshes)},
    {"gbuffer_pass_1x1_1xN_Nx1", "gbuffer glsl", "1x1, 1x9, 9x1 cameras inside a large quad at z = -4",
     "every pixel valid, depth exactly 4, normal z exactly 1; ink clean", "a constant view z interpolates exactly",
     GL_ONLY(gbuffer_pass_tiny_images)},
    {"gbuffer_pass_inconsistent_winding", "gbuffer glsl",
     "80x60 UV sphere (smooth and flat), every other triangle "
     "reversed",
     "same valid mask; depth and normal within 1e-5 of the consistent mesh's",
     "nothing is culled and normals are turned toward the viewer (gbuffer_pass.h): winding cannot matter; 1e-5 "
     "allows the rounding of interpolating the corners in another order",
     GL_ONLY(gbuffer_pass_winding)},
    // ---- compositor ----
    {"blend_exact_weights", "compositor cpu", "premultiplied RGBA; alpha 0 and 1, factor 0 and 1, coverage 0 and 1",
     "over / mix / multiply / colorize return an input exactly; bad sizes and factors are errors",
     "Porter-Duff algebra with weights 0 and 1 is exact in float", blend_exact_weights},
    {"graph_on_hard_gbuffer", "compositor cpu",
     "17x9 G-buffer with background, NaN and Inf in every plane; "
     "ink, cel (3 tones), Gooch (highlight), over, multiply, mix",
     "every output finite, masks in [0, 1], relit "
     "alpha = valid, mix(1) = the product exactly",
     "relight.h background rule; mix weight 1 is exact", graph_on_hard_gbuffer},
    {"ink_node_gl_backend_agrees", "compositor glsl", "the same graph with ink_lines backend=gl",
     "every ink output within T_INK of backend=cpu", "tests/gl_ink/README.md tolerance 1",
     GL_ONLY(ink_node_backends_agree)},
};

#undef GL_ONLY

class HardCaseTest : public ::testing::TestWithParam<HardCase> {};

TEST_P(HardCaseTest, Holds) {
  const HardCase& c = GetParam();
  RecordProperty("stage", c.stage);
  RecordProperty("expected", c.expected);
  std::printf("[case] %s (%s)\n  input:    %s\n  expected: %s\n  derived:  %s\n", c.name, c.stage, c.input, c.expected,
              c.derivation);
  if (!c.check) GTEST_SKIP() << "needs the GL module (this build has none)";
  c.check();
}

INSTANTIATE_TEST_SUITE_P(Stability, HardCaseTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<HardCase>& info) { return std::string(info.param.name); });

/// Prints the summary line after the last test: cases run, passed, failed (skipped if any).
class Summary : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& t) override {
    ++m_cases;
    if (t.result()->Skipped()) {
      ++m_skipped;
    } else if (t.result()->Passed()) {
      ++m_passed;
    } else {
      ++m_failed;
    }
  }
  void OnTestProgramEnd(const ::testing::UnitTest&) override {
    std::printf("stability: %d cases, %d passed, %d failed (driver: %s)", m_cases, m_passed, m_failed,
                driver_name().c_str());
    if (m_skipped) std::printf(", %d skipped", m_skipped);
    std::printf("\n");
    std::fflush(stdout);
  }
  int m_cases = 0, m_passed = 0, m_failed = 0, m_skipped = 0;
};

// Registered before main() runs (gtest_main): listeners may be appended before RUN_ALL_TESTS.
[[maybe_unused]] const bool kSummaryRegistered = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new Summary);
  return true;
}();

}  // namespace
}  // namespace inkwell::stability
