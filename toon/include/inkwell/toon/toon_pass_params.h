// The parameters of the toon forward pass (gl::render_toon, gl/toon_pass.h). They live here,
// beside the shading they configure, so that a build without OpenGL still knows them: the
// render_toon node lists and checks them either way.
#pragma once

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/status.h>
#include <inkwell/toon/shading.h>

#include <array>
#include <optional>

namespace inkwell::toon {

enum class ToonShading { Cel, Gooch };
/// "cel", "gooch".
const char* to_string(ToonShading s);

// Each scalar parameter's key, range, unit and doc is its line in toon_pass_fields()
// (toon/src/toon_pass_params.cpp); the defaults are these initializers.
struct ToonPassParams {
  ToonShading shading = ToonShading::Cel;
  CelParams cel;      // shading = Cel
  GoochParams gooch;  // shading = Gooch
  // Unit-free direction TOWARD the light, world space (normalised here, non-zero, finite).
  // Unset: minus the direction of the scene's first Sun light; no Sun: from the upper left
  // behind the camera, view-space (-1, 1, 1) / sqrt(3) (noted in the G-buffer's notes).
  std::optional<std::array<double, 3>> light;
  // Silhouette by surface angle (lecture class 1). Marks the rim of curved surfaces, and also
  // whole flat faces seen at a grazing angle (the method's known flaw); width varies with curvature.
  float surface_angle = 0;
  // Where N.L is computed. false (default): per fragment, from the interpolated and renormalised
  // normal, so a band edge follows the light's iso-line across the mesh. true: per vertex and
  // interpolated (the lecture's Gouraud-style cel), so band edges follow the triangles and look
  // ragged on a coarse mesh; docs/toon.md has the measured difference.
  bool per_vertex_light = false;
  std::array<float, 3> silhouette_color{0.f, 0.f, 0.f};
  std::array<float, 3> default_base_color{0.8f, 0.8f, 0.8f};
  float background_depth = 1e10f;
};
const gbuffer::FieldTable<ToonPassParams>& toon_pass_fields();
/// Every field in its range (cel and gooch by their own tables), light finite and non-zero; the
/// Usage error names the field: "ToonPassParams.surface_angle = 1 is outside [0, 1)". O(fields).
Status validate(const ToonPassParams& p);

}  // namespace inkwell::toon
