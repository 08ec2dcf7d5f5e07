// Ink lines from a G-buffer: one mask per edge type, and their union.
//
// silhouette: a depth discontinuity (relative jump, so 5 % means 5 % at 1 m and
//             at 1 km) or a surface pixel next to background, and vice versa.
// crease:     the angle between neighbouring normals exceeds crease_deg. Only
//             evaluated where the whole kernel footprint is valid surface: a
//             background normal is never differenced.
// A pixel that is both is a silhouette. Masks are 1 channel floats in {0, 1}
// (coverage; anti-aliasing comes later), width x height of the G-buffer.
//
// Details that matter:
// - Validity is gb.valid (1 = surface); an empty mask means every pixel is surface.
//   Background depth and normals are never read into a gradient (they are
//   replaced by 0 before filtering and masked out after).
// - The background boundary is drawn on both sides (valid pixel with an invalid
//   8-neighbour, and vice versa): ~2 px centred on the boundary, like Freestyle.
//   The image border is not background.
// - Depth edges: step-normalised Sobel |grad d| divided by the centre depth, only
//   where the (2r+1)^2 kernel footprint is valid. A surface pixel with depth <= 0
//   has no relative scale and gets no depth edge. Known limit of this first node:
//   a plane seen at a grazing angle has a large |grad d| / d and inks as a false
//   edge (suzanne_trio's ground at 0.05: ~19k silhouette pixels, mostly ground).
// - Crease: |delta n| = sqrt(sum_c gx_c^2 + gy_c^2) of the step-normalised normal
//   components vs the chord 2 sin(crease_deg / 2); footprint-valid pixels only.
// - Only the planes of ink_semantics(p) are read; a missing one is an Input error
//   ("ink: needs the normal plane (crease is on)"). Both types off: coverage is all 0.
#pragma once

#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <string>
#include <vector>

namespace inkwell::filters {

struct InkParams {
  KernelKind kernel = KernelKind::Sobel3;  // edge kernel for depth and normals
  bool silhouette = true;                   // draw depth / background edges (needs depth)
  bool crease = true;                       // draw normal edges (needs normal)
  float depth_threshold = 0.05f;  // relative depth jump that counts as an edge, step-normalised |grad d| / d; (0, 10]
  float crease_deg = 60.f;        // angle between neighbouring normals that counts as a crease, degrees; (0, 180)
};
/// Usage error naming field, value and range, e.g. "ink: crease_deg = 200 is outside (0, 180)". O(1).
Status validate(const InkParams& p);

/// The G-buffer semantic planes detect_ink reads for these params (nothing else is needed):
/// "depth" when silhouette, "normal" when crease. O(1).
std::vector<std::string> ink_semantics(const InkParams& p);

struct InkMasks {
  PlaneF silhouette;  ///< empty when p.silhouette is false
  PlaneF crease;      ///< empty when p.crease is false
  PlaneF coverage;    ///< union of the enabled types
};

/// Fill `out` (left untouched on error). Errors: params (Usage), missing or mis-sized plane (Input).
/// Cost: one separable filter pass per channel used (depth: 1, normal: 3) plus O(pixels) classification.
Status detect_ink(const gbuffer::GBuffer& gb, InkMasks& out, const InkParams& p = {});

}  // namespace inkwell::filters
