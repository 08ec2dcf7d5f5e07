// One numerical hard case of the stability suite. hard_cases.cpp holds the table of all of
// them (name, stage, input, expected value, how that value was derived); the cases_*.cpp
// files hold the checks, one function per case, written with gtest assertions.
#pragma once

#include <ostream>

namespace inkwell::stability {

struct HardCase {
  const char* name;        ///< [a-z0-9_], the gtest name: Stability/HardCase.Holds/<name>
  const char* stage;       ///< what it exercises: "filters", "ink cpu+glsl", "toon", "silhouettes gl", ...
  const char* input;       ///< the input, in words
  const char* expected;    ///< the expected value
  const char* derivation;  ///< how the expected value was derived (never the code's own output)
  void (*check)();         ///< nullptr: needs the GL module, which this build lacks (skipped)
};
/// gtest prints a case by its name (not its bytes).
inline void PrintTo(const HardCase& c, std::ostream* os) { *os << c.name; }

// filters (CPU) and their GLSL twins (cases_filters.cpp)
void sobel_constant_plane();
void sobel_unit_step();
void sobel_tiny_sizes();
void sobel_rejects_non_finite();
void sobel_cancellation_parity();
void packed_zero_normal_and_background();
// ink: filters::detect_ink and, in GL builds, gl::detect_ink (cases_ink.cpp)
void ink_background_values();
void ink_all_background();
void ink_constant_surface();
void ink_depth_step();
void ink_normal_step();
void ink_crease_threshold();
void ink_half_float_normals();
void ink_zero_nan_long_normals();
void ink_tiny_images();
void ink_grazing_planes();
void ink_id_steps();
void ink_extreme_depths();
void ink_openexr_test_images();
// toon (cases_toon.cpp)
void cel_band_extremes();
void gooch_ramp_ends();
void relight_hard_normals();
void mesh_edges_hard_faces();
void toon_pass_ndotl_extremes();
void toon_pass_hard_geometry();
// silhouettes (cases_silhouettes.cpp)
void silhouettes_empty_and_outside();
void silhouettes_open_quad_borders();
void silhouettes_degenerate();
void silhouettes_non_manifold();
void silhouettes_near_plane();
void silhouettes_folded();
// fur (cases_fur.cpp)
void fur_formulas_hard_points();
void fur_pass_hard_meshes();
// gbuffer: finalize, EXR I/O, the GL G-buffer pass (cases_gbuffer.cpp)
void gbuffer_finalize_non_finite();
void exr_non_finite_round_trip();
void exr_half_float_normals();
void exr_tiny_images();
void normals_to_view_zero();
void gbuffer_pass_hard_meshes();
void gbuffer_pass_tiny_images();
void gbuffer_pass_winding();
// compositor (cases_compositor.cpp)
void blend_exact_weights();
void graph_on_hard_gbuffer();
void ink_node_backends_agree();

}  // namespace inkwell::stability
