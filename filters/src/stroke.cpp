// Line styling: width and anti-aliasing by coverage. Each pixel's coverage is the
// fraction of it under a stroke of width w around the nearest centre line pixel,
// approximated by the box-filtered edge clamp(w/2 + 1/2 - d, 0, 1) (d = distance
// between pixel centres, exact Euclidean for constant widths). A hard mask is never
// blurred: a 1 px line stays 1 px.
#include "ink_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <new>

namespace inkwell::filters::detail {

Status stroke(const PlaneF& lines, const PlaneF* depth, float width_px, float width_ref_depth, PlaneF& out) {
  const int w = lines.width, h = lines.height;
  if (std::none_of(lines.data.begin(), lines.data.end(), [](float v) { return v > 0; })) {
    out = PlaneF(w, h, 1, 0.f);  // no line: nothing to measure distances to
    return {};
  }
  try {
    cv::Mat not_line(h, w, CV_8U);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) not_line.at<unsigned char>(y, x) = lines.at(x, y) > 0 ? 0 : 255;
    cv::Mat dist, labels;
    std::vector<float> width_of_label;
    const bool scaled = width_ref_depth > 0 && depth;
    if (!scaled) {
      // Exact Euclidean distances (Felzenszwalb's algorithm in OpenCV's precise mode).
      cv::distanceTransform(not_line, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    } else {
      // Depth-scaled widths need the nearest line pixel; OpenCV gives labels only with the
      // 5x5 chamfer metric (distances within 2 % of Euclidean), which is used here alone.
      cv::distanceTransform(not_line, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
      double max_label = 0;
      cv::minMaxLoc(labels, nullptr, &max_label);
      width_of_label.assign(static_cast<size_t>(max_label) + 1, width_px);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          if (lines.at(x, y) <= 0) continue;
          const float z = depth->at(x, y);
          const float wz = z > 0 ? width_px * width_ref_depth / z : width_px;
          width_of_label[static_cast<size_t>(labels.at<int>(y, x))] = std::clamp(wz, 0.5f, 64.f);
        }
    }
    out = PlaneF(w, h, 1, 0.f);
    for_each_row(h, [&](int y) {
      for (int x = 0; x < w; ++x) {
        const float d = dist.at<float>(y, x);
        const float wl = scaled ? width_of_label[static_cast<size_t>(labels.at<int>(y, x))] : width_px;
        out.at(x, y) = std::clamp(wl * 0.5f + 0.5f - d, 0.f, 1.f);
      }
    });
  } catch (const cv::Exception& e) {
    return Status::internal_error(std::string("ink: stroke failed: ") + e.what());
  } catch (const std::bad_alloc&) {
    return Status::input_error("ink: out of memory styling a " + std::to_string(w) + "x" + std::to_string(h) +
                               " line mask");
  }
  return {};
}

}  // namespace inkwell::filters::detail
