// score_lines: threshold, Zhang-Suen skeletons (OpenCV ximgproc), distance-transform matching.
// Mirrors shared/tools/ink_score.py step by step (see line_score.h).
#include <inkwell/filters/line_score.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include <cmath>
#include <cstdint>
#include <new>
#include <string>
#include <vector>

namespace inkwell::filters {
namespace {

std::string size_text(const PlaneF& p) {
  return std::to_string(p.width) + "x" + std::to_string(p.height) + "x" + std::to_string(p.channels);
}

Mask threshold(const PlaneF& p, float level) {
  Mask m(p.width, p.height, 1, 0);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = p.data[i] > level ? 1 : 0;  // NaN -> 0
  return m;
}

/// `mask` as an 8-bit cv::Mat: `on` where set, `off` elsewhere.
cv::Mat mat_of(const Mask& mask, std::uint8_t on, std::uint8_t off) {
  cv::Mat m(mask.height, mask.width, CV_8U);
  for (int y = 0; y < mask.height; ++y) {
    const std::uint8_t* src = mask.row(y);
    auto* dst = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < mask.width; ++x) dst[x] = src[x] ? on : off;
  }
  return m;
}

/// For each set pixel of `skeleton`: is a set pixel of `other` within tol (OpenCV DIST_L2, mask 5)?
size_t matched(const Mask& skeleton, const Mask& other, float tol) {
  const cv::Mat not_other = mat_of(other, 0, 1);
  cv::Mat dist;
  cv::distanceTransform(not_other, dist, cv::DIST_L2, 5, CV_32F);
  size_t n = 0;
  for (int y = 0; y < skeleton.height; ++y) {
    const std::uint8_t* s = skeleton.row(y);
    const float* d = dist.ptr<float>(y);
    for (int x = 0; x < skeleton.width; ++x) n += s[x] && d[x] <= tol;
  }
  return n;
}

size_t count_set(const Mask& m) {
  size_t n = 0;
  for (auto v : m.data) n += v != 0;
  return n;
}

}  // namespace

Status validate(const LineScoreParams& p) {
  if (!(p.tolerance_px >= 0) || !std::isfinite(p.tolerance_px)) {
    return Status::usage_error("line score: tolerance_px = " + std::to_string(p.tolerance_px) +
                               " is outside [0, inf)");
  }
  if (!(p.level >= 0 && p.level < 1)) {
    return Status::usage_error("line score: level = " + std::to_string(p.level) + " is outside [0, 1)");
  }
  return {};
}

void thin_zhang_suen(Mask& mask) {
  if (mask.empty()) return;
  // OpenCV's contrib thinning: the very routine ink_score.py calls (cv2.ximgproc.thinning).
  const cv::Mat m = mat_of(mask, 255, 0);
  cv::Mat thin;
  cv::ximgproc::thinning(m, thin, cv::ximgproc::THINNING_ZHANGSUEN);
  for (int y = 0; y < mask.height; ++y) {
    const auto* src = thin.ptr<std::uint8_t>(y);
    std::uint8_t* dst = mask.row(y);
    for (int x = 0; x < mask.width; ++x) dst[x] = src[x] ? 1 : 0;
  }
}

Status score_lines(const PlaneF& ours, const PlaneF& ref, LineScore& out, const LineScoreParams& p) {
  INKWELL_TRY(validate(p));
  if (ours.channels != 1 || ref.channels != 1) {
    return Status::usage_error("line score: expects 1-channel coverage planes, got " + size_text(ours) + " (ours) and " +
                               size_text(ref) + " (reference)");
  }
  if (ours.width != ref.width || ours.height != ref.height) {
    return Status::input_error("line score: size mismatch: ours is " + std::to_string(ours.width) + "x" +
                               std::to_string(ours.height) + ", the reference is " + std::to_string(ref.width) + "x" +
                               std::to_string(ref.height));
  }
  LineScore s;
  if (ours.empty()) {
    out = s;
    return {};
  }
  try {
    Mask so = threshold(ours, p.level), sr = threshold(ref, p.level);
    thin_zhang_suen(so);
    thin_zhang_suen(sr);
    s.ours_px = count_set(so);
    s.ref_px = count_set(sr);
    if (s.ours_px) s.precision = static_cast<double>(matched(so, sr, p.tolerance_px)) / static_cast<double>(s.ours_px);
    if (s.ref_px) s.recall = static_cast<double>(matched(sr, so, p.tolerance_px)) / static_cast<double>(s.ref_px);
    if (s.precision + s.recall > 0) s.f1 = 2 * s.precision * s.recall / (s.precision + s.recall);
  } catch (const cv::Exception& e) {
    return Status::internal_error(std::string("line score: OpenCV: ") + e.what());
  } catch (const std::bad_alloc&) {
    return Status::input_error("line score: out of memory for " + size_text(ours));
  }
  out = s;
  return {};
}

}  // namespace inkwell::filters
