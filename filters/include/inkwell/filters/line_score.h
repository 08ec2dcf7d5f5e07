// Scoring a line drawing against a reference line drawing (precision, recall, F1).
//
// The same metric as shared/tools/ink_score.py, so numbers can be compared:
// both coverage planes are thresholded (value > level), thinned to 1-px
// skeletons with Zhang-Suen (the algorithm and iteration order of
// cv::ximgproc::thinning, border pixels never removed), and a skeleton pixel
// is matched when the other skeleton lies within tolerance_px, measured with
// OpenCV's distanceTransform (DIST_L2, 5x5 mask: chamfer weights 1, 1.4, 2.1969,
// as the script). precision = matched share of our skeleton, recall = matched
// share of the reference skeleton, f1 their harmonic mean; an empty skeleton
// scores 0 (never NaN).
// Inputs: 1-channel planes of the same size, values in [0, 1] (NaN counts as
// no ink). Note: the script thresholds the reference at a fixed 0.5 and only
// OURS at --level; score_lines uses `level` for both (identical at the default).
#pragma once

#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <cstddef>

namespace inkwell::filters {

struct LineScore {
  double f1 = 0;         ///< harmonic mean of precision and recall, [0, 1]
  double precision = 0;  ///< share of our skeleton pixels near a reference line, [0, 1]
  double recall = 0;     ///< share of reference skeleton pixels near one of ours, [0, 1]
  size_t ours_px = 0;    ///< pixels in our skeleton
  size_t ref_px = 0;     ///< pixels in the reference skeleton
};

struct LineScoreParams {
  float tolerance_px = 2;  // a skeleton pixel matches within this L2 distance, pixels; >= 0
  float level = 0.5f;      // a pixel is ink when its value > level, coverage units; [0, 1)
};
/// Usage error naming the field, the value and the range. O(1).
Status validate(const LineScoreParams& p);

/// Thin `mask` (nonzero = set, 1 channel, modified in place) to a 1-px skeleton, exactly as
/// cv::ximgproc::thinning(THINNING_ZHANGSUEN). Cost: O(pixels * iterations), iterations ~ half
/// the thickest line.
void thin_zhang_suen(Mask& mask);

/// Score `ours` against `ref` (see above). Errors: params or channel count (Usage), size
/// mismatch (Usage, naming both sizes). Cost: O(pixels * thinning iterations) + two distance transforms.
Status score_lines(const PlaneF& ours, const PlaneF& ref, LineScore& out, const LineScoreParams& p = {});

}  // namespace inkwell::filters
