// Ink lines from a G-buffer: one mask per edge type, styled, and their union.
//
// Edge types (each pixel gets at most one, in this priority):
//  silhouette: the nearer pixel of a depth discontinuity, or a surface pixel next
//              to background. The depth test is the relative second difference
//              of 1/z: -D2(1/z) / (1/z) > depth_rel on the nearer side. 1/z is an
//              affine function of the pixel position on any plane (perspective
//              projection), so D2 is exactly 0 on planes at any angle — the grazing
//              ground planes get no lines — and dividing by 1/z makes it scale-free:
//              a 1 % jump reads 1 % at 1 m and at 1 km.
//  border:     a silhouette inside one object, its surface behind it across the jump (not the
//              same face receding), whose nearer surface faces the camera
//              (|N.V| >= border_facing): a surface that ends instead of turning away
//              (the rim of an open tube). Or, next to background, a plane that ends
//              (flat depth and normal up to it, seen at a grazing angle: a ground
//              plane's far rim; filters/shaders/ink_rules.glsl). Needs view-space
//              normals, the camera intrinsics and the object id; without them border
//              stays empty.
//  crease:     the angle between the normals on either side of the pixel exceeds
//              crease_deg: the derivative kernel's two halves (taps spread crease_span_px
//              apart) give two smoothed normals A and B, and A.B < cos(crease_deg)|A||B|
//              is tested as cosines, never through acos. The band this marks is thinned
//              to the pair of adjacent pixels where the turn peaks (2 px, symmetric).
//  material, object: the id changes between 4-neighbours; the nearer pixel of the pair
//              carries the line.
// Kernels are only evaluated where their whole footprint is valid surface: background
// depth and (0,0,0) background normals never enter a filter. Centre lines are 1 px; the
// styled masks (`coverage`, per type) draw each line width_px wide with analytic
// coverage (the area of the pixel under a stroke of that width around the centre
// line), not a blur of a hard mask. All masks are 1-channel floats in [0, 1].
#pragma once

#include <inkwell/filters/kernels.h>
#include <inkwell/filters/packed_format.h>
#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <functional>
#include <string>
#include <vector>

namespace inkwell::filters {

enum class EdgeType { Silhouette, Border, Crease, Material, Object };
inline constexpr int kEdgeTypeCount = 5;
/// "silhouette", "border", "crease", "material", "object".
const char* to_string(EdgeType type);

/// What detect_ink looks for and how it draws it. Each parameter's key, range, unit and doc is
/// its line in ink_fields() (filters/src/ink_fields.cpp); the defaults are these initializers.
struct InkParams {
  KernelKind kernel = KernelKind::Sobel3;  // depth: 2nd order; normals: the 1st order halves
  GBufferFormat format = GBufferFormat::Float32;  // the packed rgba16 / rgba8 are cheaper and coarser
  bool silhouette = true;
  bool border = true;
  bool crease = true;
  bool material = true;
  bool object = true;
  bool ids = true;  // false: no id plane is read (the lecture's normal + depth only)
  float depth_rel = 0.01f;  // Accuracy: lower finds smaller jumps, and noise
  float crease_deg = 60.f;
  int crease_span_px = 1;  // 2 also reads a rounded (bevelled) edge resolved over 4-5 px as a crease
  float border_facing = 0.7f;  // Higher: fewer closed self-occlusions read as borders, fewer slanted rims
  float width_px = 2.f;  // Cost grows with width (the distance transform is O(pixels))
  float width_ref_depth = 0;
  // What to hand back (memory, not accuracy: the styled masks are the same either way); not in
  // ink_fields(), a caller's choice rather than a parameter of the lines.
  bool keep_lines = true;     // fill InkMasks::lines (float planes made from the internal byte masks); false makes none
  bool keep_coverage = true;  // fill InkMasks::coverage; false leaves it empty
};

/// The parameters of InkParams, once: validate() checks them, ink_lines declares them (JSON,
/// --set) and `inkwell nodes` prints them. Adding a parameter = a member above + a line there.
const gbuffer::FieldTable<InkParams>& ink_fields();
/// Every field in its range (ink_fields()); the Usage error names it: "ink: crease_deg = 200 is
/// outside (0, 180)". O(fields).
Status validate(const InkParams& p);

/// The G-buffer semantic planes detect_ink reads for these params. Ids are optional: pass
/// `available` (the semantics the source has; empty = assume all) so that a missing id
/// plane turns that type off instead of failing.
std::vector<std::string> ink_semantics(const InkParams& p, const std::vector<std::string>& available = {});

struct InkMasks {
  /// Centre lines per edge type (1 px, {0,1}); empty when the type is off or cannot be computed.
  PlaneF lines[kEdgeTypeCount];
  /// Styled coverage per type (width and anti-aliasing applied), same emptiness as lines (or
  /// empty where a StyledSink released it; always empty from detect_ink_in_bands).
  PlaneF styled[kEdgeTypeCount];
  PlaneF coverage;  ///< styled union of all types; empty when InkParams::keep_coverage is false
  std::vector<std::string> notes;  ///< e.g. "border: off (no camera intrinsics)"
};

/// The planes detect_ink reads for p, looked up and checked (size and channels) with
/// detect_ink's own messages ("ink: needs the normal plane (crease is on)"); planes used only
/// when present stay nullptr when absent. Every backend calls this, so all accept and reject
/// the same G-buffers. O(1).
struct InkPlanes {
  const PlaneF* depth = nullptr;
  const PlaneF* normal = nullptr;
  const PlaneF* material = nullptr;
  const PlaneF* object = nullptr;
};
Status find_ink_planes(const gbuffer::GBuffer& gb, const InkParams& p, InkPlanes& out);
/// gb.valid is empty (all surface) or width x height x 1; else detect_ink's Input error. O(1).
Status check_valid_mask(const gbuffer::GBuffer& gb);

/// Called with each styled type as soon as it is made, lowest priority first (object, material,
/// crease, border, silhouette: the order to stack them in). The sink may release the plane
/// (assign an empty one) to free it at once; what it leaves is returned in InkMasks::styled.
/// A consumer that only paints the types then holds one styled plane at a time, not five.
using StyledSink = std::function<Status(EdgeType type, PlaneF& styled)>;

/// Cost: O(pixels). The depth and normal filters (1/z: 2, normals: 4 x 3 channels, the kernels
/// of kernels.h) run fused with their classification in bands of rows that stay in cache
/// (filters/src/band_filter.h); then O(pixels) priority and one stroke per enabled type.
Status detect_ink(const gbuffer::GBuffer& gb, InkMasks& out, const InkParams& p = {}, const StyledSink& sink = {});

/// Rows [y0, y1) of one type's styled mask, columns [x0, x1) (x0 < x1): the only columns of
/// those rows where it can be nonzero. Pixel (x, y) at coverage[(y - y0) * stride + (x - x0)].
/// Valid during the call only.
struct StyledRows {
  EdgeType type = EdgeType::Silhouette;
  int y0 = 0, y1 = 0, x0 = 0, x1 = 0;
  size_t stride = 0;
  const float* coverage = nullptr;
};
/// Called with the styled types band of rows by band of rows: for each band, its types lowest
/// priority first (StyledSink's order), skipping types with no ink there. Calls for different
/// bands run concurrently (TBB), so a sink must only touch rows [y0, y1) of what it shares.
using StyledRowsSink = std::function<Status(const StyledRows& rows)>;

/// detect_ink, handing the styled types to `sink` as rows instead of whole planes: a consumer
/// that paints them (ink_lines' image) then never holds a styled plane, and paints each band of
/// rows while it is in cache. The same lines and coverage as detect_ink, bit for bit;
/// out.styled is left empty (lines and coverage follow keep_lines / keep_coverage).
Status detect_ink_in_bands(const gbuffer::GBuffer& gb, InkMasks& out, const InkParams& p,
                           const StyledRowsSink& sink);

}  // namespace inkwell::filters
