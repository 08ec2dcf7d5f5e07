// Line styling: width and anti-aliasing by coverage. Each pixel's coverage is the
// fraction of it under a stroke of width w around the nearest centre line pixel,
// approximated by the box-filtered edge clamp(w/2 + 1/2 - d, 0, 1) (d = distance
// between pixel centres, exact Euclidean for constant widths). A hard mask is never
// blurred: a 1 px line stays 1 px.
// Constant widths: coverage is 0 beyond reach = w/2 + 1/2 of every line pixel, and the clamp
// is decreasing in d, so max over line pixels of clamp(reach - d) equals clamp(reach - min d).
// Lines are thin and sparse: stamping that disc around each line pixel costs
// O(line pixels x (2 reach + 1)^2), far below a full-image distance transform (which had a
// cliff: 148 ms at 1080p, 1.7 s at 1440p for the five types on 2 cores). The transform stays
// for wide strokes on dense lines, where stamping would cost more.
#include "band_filter.h"
#include "ink_internal.h"

#include <tbb/parallel_reduce.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>

namespace inkwell::filters::detail {

namespace {

int reach_px(float width_px) { return static_cast<int>(std::ceil(width_px * 0.5f + 0.5f)); }

// A plain function, so that the byte loop vectorises (w is a local the loads cannot alias).
size_t count_nonzero(const std::uint8_t* l, int w) {
  size_t n = 0;
  for (int x = 0; x < w; ++x) n += l[x] != 0;
  return n;
}

size_t line_pixel_count(const Mask& lines) {
  return tbb::parallel_reduce(
      tbb::blocked_range<int>(0, lines.height), size_t{0},
      [&](const tbb::blocked_range<int>& rows, size_t n) {
        for (int y = rows.begin(); y != rows.end(); ++y) n += count_nonzero(lines.row(y), lines.width);
        return n;
      },
      [](size_t a, size_t b) { return a + b; });
}

bool stamp_is_cheaper(const Mask& lines, size_t line_pixels, float width_px) {
  const size_t side = 2 * static_cast<size_t>(reach_px(width_px)) + 1;
  return line_pixels * side * side < lines.data.size();
}

// The same distances as the precise transform: sqrt of the integer squared offset, in float.
// Bands of output rows run in parallel; each stamps the line pixels within reach of its rows.
void stamp_discs(const Mask& lines, float width_px, PlaneF& out) {
  const int w = lines.width, h = lines.height, r = reach_px(width_px);
  const float reach = width_px * 0.5f + 0.5f;
  std::vector<float> disc(static_cast<size_t>(2 * r + 1) * (2 * r + 1));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      disc[static_cast<size_t>(dy + r) * (2 * r + 1) + (dx + r)] =
          std::clamp(reach - std::sqrt(static_cast<float>(dx * dx + dy * dy)), 0.f, 1.f);
  out = PlaneF(w, h, 1, 0.f);
  for_each_band(h, kBandRows, [&](int, int y0, int y1) {
    for (int y = std::max(0, y0 - r); y < std::min(h, y1 + r); ++y) {
      const std::uint8_t* l = lines.row(y);
      for (int x = 0; x < w; ++x) {
        if (!l[x]) continue;
        for (int yy = std::max(y0, y - r); yy <= std::min(y1 - 1, y + r); ++yy) {
          const float* row = &disc[static_cast<size_t>(yy - y + r) * (2 * r + 1) + r];
          float* o = out.row(yy);
          for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) o[xx] = std::max(o[xx], row[xx - x]);
        }
      }
    }
  });
}

}  // namespace

Status stroke(const Mask& lines, const PlaneF* depth, float width_px, float width_ref_depth, PlaneF& out) {
  const int w = lines.width, h = lines.height;
  const size_t line_pixels = line_pixel_count(lines);
  if (line_pixels == 0) {
    out = PlaneF(w, h, 1, 0.f);  // no line: nothing to measure distances to
    return {};
  }
  try {
    const bool scaled = width_ref_depth > 0 && depth;
    if (!scaled && stamp_is_cheaper(lines, line_pixels, width_px)) {
      stamp_discs(lines, width_px, out);
      return {};
    }
    cv::Mat not_line(h, w, CV_8U);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) not_line.at<unsigned char>(y, x) = lines.at(x, y) ? 0 : 255;
    cv::Mat dist, labels;
    std::vector<float> width_of_label;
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
          if (!lines.at(x, y)) continue;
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
