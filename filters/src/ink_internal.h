// Private pieces of detect_ink (not installed): validity masks and the two
// edge classifiers. Every mask is width x height, 1 channel, values {0, 1}.
#pragma once

#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

/// 1 on a valid pixel with an invalid 8-neighbour and on an invalid pixel with a valid
/// one: a ~2 px line centred on the surface/background boundary. O(pixels).
PlaneF background_boundary(const Mask& valid);

/// 1 where |normalised grad depth| / depth > threshold, on pixels whose kernel footprint
/// is valid (`footprint`) and whose depth is > 0. Invalid depth never enters the filter.
Status depth_edges(const PlaneF& depth, const Mask& valid, const Mask& footprint, KernelKind kind, float threshold,
                   PlaneF& out);

/// 1 where |delta n| = sqrt(sum_c gx_c^2 + gy_c^2) (normalised) > 2 sin(crease_deg / 2), on pixels
/// whose kernel footprint is valid. Invalid normals never enter the filter.
Status normal_edges(const PlaneF& normal, const Mask& valid, const Mask& footprint, KernelKind kind,
                    float crease_deg, PlaneF& out);

}  // namespace inkwell::filters::detail
