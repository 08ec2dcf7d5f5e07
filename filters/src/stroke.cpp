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
#include "ink_rules.h"

#include <tbb/parallel_reduce.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>

namespace inkwell::filters::detail {

namespace {

int reach_px(float width_px) { return static_cast<int>(std::ceil(rules::ink_reach(width_px))); }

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

// The disc around a line pixel, (2r + 1)^2 coverages: the same distances as the precise
// transform (sqrt of the integer squared offset, in float).
std::vector<float> disc_of(float width_px) {
  const int r = reach_px(width_px);
  std::vector<float> disc(static_cast<size_t>(2 * r + 1) * (2 * r + 1));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      disc[static_cast<size_t>(dy + r) * (2 * r + 1) + (dx + r)] =
          rules::ink_coverage(width_px, std::sqrt(static_cast<float>(dx * dx + dy * dy)));
  return disc;
}

// The first and last nonzero byte of l[0, w) (first > last when none), 8 bytes at a time: the
// line masks are mostly zero.
void nonzero_extent(const std::uint8_t* l, int w, int& first, int& last) {
  first = w;
  last = -1;
  int x = 0;
  for (; x + 8 <= w; x += 8) {
    std::uint64_t word;
    std::memcpy(&word, l + x, sizeof word);
    if (!word) continue;
    if (first == w) first = x + __builtin_ctzll(word) / 8;  // little-endian: byte 0 is the low one
    last = x + 7 - __builtin_clzll(word) / 8;
  }
  for (; x < w; ++x)
    if (l[x]) {
      first = std::min(first, x);
      last = x;
    }
}

// Stamps the discs of the line pixels within reach of rows [y0, y1) into dst, which holds those
// rows from column x0 on (row y at dst + (y - y0) * stride) and is zero where nothing was stamped
// yet; every disc must lie in the columns dst holds.
void stamp_band(const Mask& lines, const std::vector<float>& disc, int r, int y0, int y1, int x0, float* dst,
                size_t stride) {
  const int w = lines.width, h = lines.height;
  for (int y = std::max(0, y0 - r); y < std::min(h, y1 + r); ++y) {
    for_each_nonzero(lines.row(y), w, [&](int x) {
      for (int yy = std::max(y0, y - r); yy <= std::min(y1 - 1, y + r); ++yy) {
        const float* row = &disc[static_cast<size_t>(yy - y + r) * (2 * r + 1) + r];
        float* o = dst + static_cast<size_t>(yy - y0) * stride;
        for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx)
          o[xx - x0] = std::max(o[xx - x0], row[xx - x]);
      }
    });
  }
}

// OpenCV's precise transform (4.6) is exact only on small images: it squares pixel coordinates
// in float, which rounds them beyond 4096 (2^24 = 4096^2), and in 32-bit ints, which wrap from
// 46341. Along a row wider than about 8200 px its distances go wrong (0.09 coverage on a line
// pixel of a 3 px checker), from 46341 px NaN. So it runs on tiles of at most kPreciseTile px a
// side, margins included, each with a margin of the stroke's reach: coverage is 0 beyond reach,
// so the line pixels outside a tile cannot change its core, and the tiles give exact values.
constexpr int kPreciseTile = 4096;

// Exact-distance coverage of a constant-width stroke, tile by tile (see kPreciseTile; the
// widest stroke, 64 px, leaves a core of 4028 px).
void precise_coverage(const Mask& lines, float width_px, PlaneF& out) {
  const int w = lines.width, h = lines.height, m = reach_px(width_px) + 1, core = kPreciseTile - 2 * m;
  out = PlaneF(w, h, 1, 0.f);
  for (int ty = 0; ty < h; ty += core)
    for (int tx = 0; tx < w; tx += core) {
      const int x0 = std::max(0, tx - m), x1 = std::min(w, tx + core + m);
      const int y0 = std::max(0, ty - m), y1 = std::min(h, ty + core + m);
      cv::Mat not_line(y1 - y0, x1 - x0, CV_8U);
      bool any_line = false;
      for (int y = y0; y < y1; ++y) {
        const std::uint8_t* l = lines.row(y);
        auto* dst = not_line.ptr<std::uint8_t>(y - y0);
        for (int x = x0; x < x1; ++x) {
          dst[x - x0] = l[x] ? 0 : 255;
          any_line = any_line || l[x];
        }
      }
      if (!any_line) continue;  // nothing within reach of the core: coverage 0
      cv::Mat dist;
      // Exact Euclidean distances (Felzenszwalb's algorithm in OpenCV's precise mode).
      cv::distanceTransform(not_line, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      const int cx1 = std::min(w, tx + core), cy1 = std::min(h, ty + core);
      for_each_row(cy1 - ty, [&](int i) {
        const int y = ty + i;
        const float* d = dist.ptr<float>(y - y0);
        float* o = out.row(y);
        for (int x = tx; x < cx1; ++x) o[x] = rules::ink_coverage(width_px, d[x - x0]);
      });
    }
}

// Bands of output rows run in parallel; each stamps the line pixels within reach of its rows.
void stamp_discs(const Mask& lines, float width_px, PlaneF& out) {
  const int w = lines.width, h = lines.height, r = reach_px(width_px);
  const std::vector<float> disc = disc_of(width_px);
  out = PlaneF(w, h, 1, 0.f);
  for_each_band(h, kBandRows, [&](int, int y0, int y1) {
    stamp_band(lines, disc, r, y0, y1, 0, out.row(y0), static_cast<size_t>(w));
  });
}

}  // namespace

StrokeMethod stroke_method(const Mask& lines, const PlaneF* depth, float width_px, float width_ref_depth) {
  const size_t line_pixels = line_pixel_count(lines);
  if (line_pixels == 0) return StrokeMethod::Nothing;
  const bool scaled = width_ref_depth > 0 && depth;
  return !scaled && stamp_is_cheaper(lines, line_pixels, width_px) ? StrokeMethod::Stamp : StrokeMethod::Transform;
}

RowStamper::RowStamper(const Mask& lines, float width_px)
    : lines_(lines), disc_(disc_of(width_px)), r_(reach_px(width_px)) {}

void RowStamper::stamp(int y0, int y1, std::vector<float>& rows, int& x0, int& x1) const {
  const int w = lines_.width, h = lines_.height;
  int lo = w, hi = -1;
  for (int y = std::max(0, y0 - r_); y < std::min(h, y1 + r_); ++y) {
    int first, last;
    nonzero_extent(lines_.row(y), w, first, last);
    lo = std::min(lo, first);
    hi = std::max(hi, last);
  }
  if (hi < lo) {
    x0 = x1 = 0;
    return;
  }
  x0 = std::max(0, lo - r_);
  x1 = std::min(w, hi + r_ + 1);
  const size_t stride = static_cast<size_t>(x1 - x0);
  rows.assign(stride * static_cast<size_t>(y1 - y0), 0.f);
  stamp_band(lines_, disc_, r_, y0, y1, x0, rows.data(), stride);
}

Status stroke(const Mask& lines, const PlaneF* depth, float width_px, float width_ref_depth, PlaneF& out) {
  const int w = lines.width, h = lines.height;
  const StrokeMethod method = stroke_method(lines, depth, width_px, width_ref_depth);
  if (method == StrokeMethod::Nothing) {
    out = PlaneF(w, h, 1, 0.f);  // no line: nothing to measure distances to
    return {};
  }
  try {
    if (method == StrokeMethod::Stamp) {
      stamp_discs(lines, width_px, out);
      return {};
    }
    if (!(width_ref_depth > 0 && depth)) {
      precise_coverage(lines, width_px, out);
      return {};
    }
    // Depth-scaled widths need the nearest line pixel; OpenCV gives labels only with the
    // 5x5 chamfer metric (distances within 2 % of Euclidean), which is used here alone. It adds
    // integer steps: exact at every size (RowsWiderThanTheSquareOfAnIntStayExact, to 100000 px).
    cv::Mat not_line(h, w, CV_8U);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) not_line.at<unsigned char>(y, x) = lines.at(x, y) ? 0 : 255;
    cv::Mat dist, labels;
    cv::distanceTransform(not_line, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
    double max_label = 0;
    cv::minMaxLoc(labels, nullptr, &max_label);
    std::vector<float> width_of_label(static_cast<size_t>(max_label) + 1, width_px);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!lines.at(x, y)) continue;
        const float z = depth->at(x, y);
        width_of_label[static_cast<size_t>(labels.at<int>(y, x))] = rules::ink_scaled_width(width_px, width_ref_depth, z);
      }
    out = PlaneF(w, h, 1, 0.f);
    for_each_row(h, [&](int y) {
      for (int x = 0; x < w; ++x) {
        const float d = dist.at<float>(y, x);
        out.at(x, y) = rules::ink_coverage(width_of_label[static_cast<size_t>(labels.at<int>(y, x))], d);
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
