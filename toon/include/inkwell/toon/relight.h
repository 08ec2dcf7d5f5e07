// Relighting a G-buffer's normal pass with the cel or Gooch shader: toon shading for an
// EXR that a renderer wrote, no mesh needed. The same per-pixel functions as the forward
// pass (shading.h), so a rendered and a relit image of one scene agree.
//
// In: gb.normal (3 ch, any length; normalised here, zero normals read N.L = 0), gb.valid,
// optionally gb.material_id (for per-material base colours). Out: RGBA premultiplied,
// scene-linear, alpha 1 on surface pixels and 0 (all channels) on background.
// The light direction is given in the space of the normals (gb.normal_space); the Gooch
// highlight needs the view vector, hence view-space normals and the camera intrinsics.
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/toon/shading.h>

#include <map>
#include <string>
#include <vector>

namespace inkwell::toon {

// to_light and base_color are described in relight_fields() (toon/src/shading_fields.cpp).
struct RelightParams {
  Rgb to_light{-0.4f, 0.5f, 0.77f};  // normalised here
  Rgb base_color{0.8f, 0.8f, 0.8f};
  std::map<int, Rgb> material_colors;  // k_d by material id (read from gb.material_id when present)
};
const gbuffer::FieldTable<RelightParams>& relight_fields();
/// The fields in their ranges, to_light non-zero, every material colour in gbuffer::kColorRange;
/// the Usage error names the field. O(fields + material colours).
Status validate(const RelightParams& p);

/// rgba = cel shading of gb's normals. Notes (assumptions) are appended to `notes`. O(pixels).
Status relight_cel(const gbuffer::GBuffer& gb, const CelParams& cel, const RelightParams& p, PlaneF& rgba,
                   std::vector<std::string>* notes = nullptr);

/// rgba = Gooch shading of gb's normals (highlight only with view-space normals). O(pixels).
Status relight_gooch(const gbuffer::GBuffer& gb, const GoochParams& gooch, const RelightParams& p, PlaneF& rgba,
                     std::vector<std::string>* notes = nullptr);

}  // namespace inkwell::toon
