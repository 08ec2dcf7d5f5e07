// Separable derivative filtering through cv::sepFilter2D (correlation, so the
// taps of kernel_weights apply as written: gx > 0 where values grow to the right).
#include <inkwell/filters/sobel.h>

#include "band_filter.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::filters {

namespace {

constexpr int kMaxChannels = CV_CN_MAX;  // OpenCV's limit for one Mat

std::string size_text(const PlaneF& p) {
  std::ostringstream s;
  s << p.width << "x" << p.height << "x" << p.channels;
  return s.str();
}

Status check_shape(const PlaneF& src) {
  if (src.width <= 0 || src.height <= 0) return Status::input_error("sobel: the input plane is empty (" + size_text(src) + ")");
  if (src.channels < 1 || src.channels > kMaxChannels) {
    return Status::usage_error("sobel: " + std::to_string(src.channels) + " channels is outside [1, " +
                               std::to_string(kMaxChannels) + "]");
  }
  if (src.data.size() != src.pixel_count() * static_cast<size_t>(src.channels)) {
    return Status::usage_error("sobel: the plane is " + size_text(src) + " but holds " +
                               std::to_string(src.data.size()) + " values");
  }
  return {};
}

// The reader guarantees finite planes; a NaN here is a caller's bug we report, not filter.
Status check_finite(const PlaneF& p, const char* what) {
  for (size_t i = 0; i < p.data.size(); ++i)
    if (!std::isfinite(p.data[i])) return detail::non_finite_error(what, {i, p.data[i]}, p.width, p.channels);
  return {};
}

cv::Mat wrap(PlaneF& p) { return cv::Mat(p.height, p.width, CV_32FC(p.channels), p.data.data()); }

// dst = sepFilter2D(src, along_x, along_y), written straight into dst's own memory.
void filter(const cv::Mat& src, const std::vector<float>& along_x, const std::vector<float>& along_y, PlaneF& dst) {
  cv::Mat out = wrap(dst);
  const cv::Mat kx(along_x), ky(along_y);
  cv::sepFilter2D(src, out, CV_32F, kx, ky, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  INKWELL_CHECK(out.data == reinterpret_cast<uchar*>(dst.data.data()), "sepFilter2D reallocated its output");
}

}  // namespace

Status detail::non_finite_error(const char* what, const detail::FirstNonFinite& f, int width, int channels) {
  const size_t pixel = f.index / static_cast<size_t>(channels);
  std::ostringstream s;
  s << "sobel: " << what << " value " << f.value << " at pixel (" << pixel % static_cast<size_t>(width) << ", "
    << pixel / static_cast<size_t>(width) << ") channel " << f.index % static_cast<size_t>(channels);
  if (std::string(what) != "input") s << " (the input is finite: the filter overflowed float)";
  return Status::input_error(s.str());
}

Status sobel(const PlaneF& src, PlaneF& gx, PlaneF& gy, const SobelParams& p) {
  if (&gx == &gy) return Status::usage_error("sobel: gx and gy must be different planes");
  INKWELL_TRY(check_shape(src));
  INKWELL_TRY(check_finite(src, "input"));
  // Filter into locals: gx and gy may alias src, and stay untouched on error.
  PlaneF ox, oy;
  try {
    const SeparableKernel k = kernel_weights(p.kind);
    const cv::Mat s(src.height, src.width, CV_32FC(src.channels), const_cast<float*>(src.data.data()));
    ox = PlaneF(src.width, src.height, src.channels);
    oy = PlaneF(src.width, src.height, src.channels);
    filter(s, k.derivative, k.smoothing, ox);
    filter(s, k.smoothing, k.derivative, oy);
    if (p.normalize) {
      // Divide (one rounding) rather than scale the taps by 1/step_response (inexact for 3, 48).
      for (float& v : ox.data) v /= k.step_response;
      for (float& v : oy.data) v /= k.step_response;
    }
  } catch (const cv::Exception& e) {
    return Status::internal_error("sobel: OpenCV failed on a " + size_text(src) + " plane (" +
                                  to_string(p.kind) + "): " + e.what());
  } catch (const std::bad_alloc&) {
    return Status::input_error("sobel: out of memory for two " + size_text(src) + " float planes");
  }
  INKWELL_TRY(check_finite(ox, "gx"));
  INKWELL_TRY(check_finite(oy, "gy"));
  gx = std::move(ox);
  gy = std::move(oy);
  return {};
}

Status separable_filter(const PlaneF& src, const std::vector<float>& along_x, const std::vector<float>& along_y,
                        PlaneF& dst) {
  INKWELL_TRY(check_shape(src));
  INKWELL_TRY(check_finite(src, "input"));
  if (along_x.size() % 2 == 0 || along_y.size() % 2 == 0) {
    return Status::usage_error("separable_filter: taps must have odd length");
  }
  PlaneF out;
  try {
    const cv::Mat s(src.height, src.width, CV_32FC(src.channels), const_cast<float*>(src.data.data()));
    out = PlaneF(src.width, src.height, src.channels);
    filter(s, along_x, along_y, out);
  } catch (const cv::Exception& e) {
    return Status::internal_error("separable_filter: OpenCV failed on a " + size_text(src) + " plane: " + e.what());
  } catch (const std::bad_alloc&) {
    return Status::input_error("separable_filter: out of memory for a " + size_text(src) + " float plane");
  }
  INKWELL_TRY(check_finite(out, "output"));
  dst = std::move(out);
  return {};
}

Status sobel_magnitude(const PlaneF& src, PlaneF& magnitude, const SobelParams& p) {
  PlaneF gx, gy;
  INKWELL_TRY(sobel(src, gx, gy, p));
  // Reuse gx's memory: magnitude may alias src, which sobel() no longer needs.
  for (size_t i = 0; i < gx.data.size(); ++i) {
    const double x = gx.data[i], y = gy.data[i];
    gx.data[i] = static_cast<float>(std::sqrt(x * x + y * y));  // double: no overflow in the squares
  }
  INKWELL_TRY(check_finite(gx, "magnitude"));
  magnitude = std::move(gx);
  return {};
}

}  // namespace inkwell::filters
