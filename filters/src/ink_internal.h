// Private pieces of detect_ink (not installed): validity masks, the edge
// classifiers and line styling. Every mask is width x height, 1 channel, {0, 1}
// unless it says otherwise; centre lines are byte masks (a quarter of a float plane's
// memory: they are converted to InkMasks' float planes only when kept).
#pragma once

#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <vector>

namespace inkwell::filters::detail {

/// Run body(y) for every row y in [0, height), rows in parallel (TBB). body must not throw.
template <class Body>
void for_each_row(int height, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) body(y);
  });
}

/// 1 where every pixel of the (2r+1)^2 box around it that lies in the image is valid.
/// Outside the image counts as the replicated edge pixel, which is already in the box. O(pixels * r).
Mask erode_box(const Mask& valid, int radius);

/// 1 on a valid pixel with an invalid 8-neighbour: the surface side of the
/// surface/background boundary (the nearer side: background is infinitely far). `box1` is
/// erode_box(valid, 1). O(pixels).
Mask background_boundary(const Mask& valid, const Mask& box1);

/// Sets 1 in `lines` (width x height, already holding other lines) on the nearer pixel of a depth
/// jump: -D2(1/z) / (1/z) > depth_rel along x or y, where D2 is the kernel's second-derivative
/// taps (smoothed across), on pixels whose footprint is valid.
Status depth_jumps(const PlaneF& depth, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                   float depth_rel, Mask& lines);

/// 1 where the normals on either side (derivative halves, spread `span` px) differ by more
/// than crease_deg, along x or y, on pixels whose footprint is valid. Cosines only.
Status normal_creases(const PlaneF& normal, const Mask& valid, const Mask& footprint, const SeparableKernel& k,
                      int span, float crease_deg, Mask& out);

/// Clears the crease pixels that do not lie on one surface (rules::ink_crease_on_one_surface):
/// within `footprint_px` (Chebyshev) of a `jumps` pixel, or with a valid 4-neighbour of another
/// `object_id`. Either may be nullptr (not known: not tested). O(pixels * footprint_px).
void keep_creases_on_one_surface(Mask& crease, const Mask* jumps, const PlaneF* object_id, const Mask& valid,
                                 int footprint_px);
/// Clears the material pixels with a valid 4-neighbour of another object
/// (rules::ink_material_within_object). O(material pixels).
void keep_materials_within_objects(Mask& material, const PlaneF& object_id, const Mask& valid);

/// 1 on the nearer pixel of each valid 4-neighbour pair whose ids differ.
Mask id_changes(const PlaneF& ids, const PlaneF* depth, const Mask& valid);

/// Moves silhouette pixels with a valid same-object 4-neighbour across the jump
/// (rules::ink_continues_behind) and a surface that faces the camera (|N.V| >= facing), or
/// beside the background a plane's rim (rules::ink_rim_depth_flat, ink_rim_normal_flat, |N.V| <
/// kInkRimMaxFacing), from `silhouette` into the returned border mask.
Mask split_borders(Mask& silhouette, const PlaneF& normal, const PlaneF& object_id, const PlaneF& depth,
                   const Mask& valid, const gbuffer::Intrinsics& k, float facing);

/// Each pixel of `silhouette` or `border` (disjoint) takes the type most of the silhouette and
/// border pixels within rules::kInkVoteRadius carry (rules::ink_vote_border); both masks are
/// read as they were before any pixel changed. O(pixels) to copy, O(line pixels x window).
void vote_borders(Mask& silhouette, Mask& border);

/// Coverage of a stroke of width w (px) centred on the line pixels: clamp(w/2 + 1/2 - d, 0, 1)
/// with d the Euclidean distance to the nearest line pixel centre. `width_at` gives w per
/// line pixel (constant or depth-scaled). O(pixels).
Status stroke(const Mask& lines, const PlaneF* depth, float width_px, float width_ref_depth, PlaneF& out);

/// How stroke() styles `lines`: not at all (no line pixel), by stamping a disc around each
/// line pixel (constant width, sparse lines), or by a whole-plane distance transform.
enum class StrokeMethod { Nothing, Stamp, Transform };
StrokeMethod stroke_method(const Mask& lines, const PlaneF* depth, float width_px, float width_ref_depth);

/// Styles `lines` band by band with stroke()'s stamped discs, the same values, without a
/// whole styled plane (for StrokeMethod::Stamp). Safe to call from several threads at once.
class RowStamper {
 public:
  RowStamper(const Mask& lines, float width_px);
  /// Rows [y0, y1) of the styled mask, columns [x0, x1): those that can be nonzero (x0 == x1
  /// when none is). rows holds them, row y at rows + (y - y0) (x1 - x0); the rest of the rows is 0.
  void stamp(int y0, int y1, std::vector<float>& rows, int& x0, int& x1) const;

 private:
  const Mask& lines_;
  std::vector<float> disc_;
  int r_;
};

}  // namespace inkwell::filters::detail
