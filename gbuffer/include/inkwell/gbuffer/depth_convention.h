// Depth conventions: what a file's depth values mean, and their conversion to the planar camera
// depth every filter works on (gbuffer.h).
//
// Renderers write depth several ways: planar camera z (Blender, RenderMan's z), its inverse 1/z
// (Nuke's ScanlineRender), the distance along the pixel's ray (Arnold's Z by AOV setting),
// a 0-1 ramp between two depths (V-Ray's VRayZDepth, between its zdepth min and max), or no
// depth at all but the position of each pixel's surface (world space: Arnold's P, Blender's
// Position; camera space: Pcam).
// read.depth chooses one; auto takes the one the matched pass name documents, and otherwise
// planar unless the values say it cannot be (background 0 and every value in [0, 1]), a guess
// that is always warned about.
#pragma once

#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::gbuffer {

enum class DepthConvention { Auto, Planar, Inverse, RayDistance, Normalized, Position, CameraPosition };
const char* to_string(DepthConvention c);

/// How to read a depth plane (described in depth_fields(); the read node exposes them as
/// read.depth, read.depth_at_0, read.depth_at_1).
struct DepthParams {
  DepthConvention convention = DepthConvention::Auto;
  double at_0 = 0;  ///< normalized: the planar depth a value of 0 stands for (scene units; 0 = not given)
  double at_1 = 0;  ///< normalized: the planar depth a value of 1 stands for (scene units; 0 = not given)
};
const FieldTable<DepthParams>& depth_fields();
/// Usage error naming the field unless the depths are >= 0 and finite. O(1).
Status validate(const DepthParams& p);

/// The convention `named` (PlaneMatch::depth: "planar", "inverse", "normalized", "") stands for.
DepthConvention convention_named(const std::string& named);

/// What auto reads `depth` as: the named convention when there is one, else planar unless the
/// values cannot be planar depth (no background at or above `cutoff`, some zeros, every finite
/// value in [0, 1]): then inverse. `guess` gets the warning text when it was a guess from the
/// values, else stays empty. O(pixels).
DepthConvention resolve_depth_convention(const PlaneF& depth, DepthConvention named, double cutoff,
                                         std::string* guess);

/// Convert `depth` (1 channel, values as the file holds them) to planar camera depth in place.
///  - Inverse: 1/v; v <= 0 or not finite is background (+Inf).
///  - RayDistance: d / |r| with r the pixel's view ray through `k` (gbuffer.h); needs k.known().
///  - Normalized: at_0 + v * (at_1 - at_0); needs at_0 != at_1. A value at the far end (0 when
///    at_0 > at_1, else 1) is background: renderers clamp the background to it.
/// Values that are background already (not finite) stay so. Usage error naming the missing
/// camera or depths; O(pixels).
Status to_planar_depth(PlaneF& depth, DepthConvention c, const DepthParams& p, const Intrinsics& k);

/// True for Position and CameraPosition: the depth is read from a 3-channel position pass.
bool is_position(DepthConvention c);

/// Planar depth from a position plane (3 channels): world space through `view` (Position; needs
/// it), or camera space looking down -Z (CameraPosition). (0, 0, 0) is background, as
/// renderers write it where nothing was hit. Usage error without the view; O(pixels).
Expected<PlaneF> depth_from_position(const PlaneF& position, DepthConvention c, const Mat4* view);

}  // namespace inkwell::gbuffer
