// score_lines: threshold, Zhang-Suen skeletons, distance-transform matching.
// Mirrors shared/tools/ink_score.py step by step (see line_score.h).
#include <inkwell/filters/line_score.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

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

/// One Zhang-Suen sub-iteration (`second` picks the second rule set), all decisions taken on
/// the image as it was before the sub-iteration (as OpenCV's marker image). Returns pixels removed.
size_t thin_pass(Mask& m, bool second, std::vector<size_t>& marked) {
  const int w = m.width, h = m.height;
  marked.clear();
  for (int y = 1; y < h - 1; ++y) {
    const std::uint8_t* up = m.row(y - 1);
    const std::uint8_t* mid = m.row(y);
    const std::uint8_t* dn = m.row(y + 1);
    for (int x = 1; x < w - 1; ++x) {
      if (!mid[x]) continue;  // removing a background pixel changes nothing
      const int p2 = up[x], p3 = up[x + 1], p4 = mid[x + 1], p5 = dn[x + 1];
      const int p6 = dn[x], p7 = dn[x - 1], p8 = mid[x - 1], p9 = up[x - 1];
      const int a = (p2 == 0 && p3 == 1) + (p3 == 0 && p4 == 1) + (p4 == 0 && p5 == 1) + (p5 == 0 && p6 == 1) +
                    (p6 == 0 && p7 == 1) + (p7 == 0 && p8 == 1) + (p8 == 0 && p9 == 1) + (p9 == 0 && p2 == 1);
      const int b = p2 + p3 + p4 + p5 + p6 + p7 + p8 + p9;
      const int m1 = second ? p2 * p4 * p8 : p2 * p4 * p6;
      const int m2 = second ? p2 * p6 * p8 : p4 * p6 * p8;
      if (a == 1 && b >= 2 && b <= 6 && m1 == 0 && m2 == 0) marked.push_back(static_cast<size_t>(y) * w + x);
    }
  }
  for (size_t i : marked) m.data[i] = 0;
  return marked.size();
}

Mask threshold(const PlaneF& p, float level) {
  Mask m(p.width, p.height, 1, 0);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = p.data[i] > level ? 1 : 0;  // NaN -> 0
  return m;
}

/// For each set pixel of `skeleton`: is a set pixel of `other` within tol (OpenCV DIST_L2, mask 5)?
size_t matched(const Mask& skeleton, const Mask& other, float tol) {
  cv::Mat not_other(other.height, other.width, CV_8U);
  for (int y = 0; y < other.height; ++y) {
    const std::uint8_t* src = other.row(y);
    auto* dst = not_other.ptr<std::uint8_t>(y);
    for (int x = 0; x < other.width; ++x) dst[x] = src[x] ? 0 : 1;
  }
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
  for (auto& v : mask.data) v = v ? 1 : 0;
  std::vector<size_t> marked;
  for (;;) {
    const size_t removed = thin_pass(mask, false, marked) + thin_pass(mask, true, marked);
    if (removed == 0) break;
  }
}

Status score_lines(const PlaneF& ours, const PlaneF& ref, LineScore& out, const LineScoreParams& p) {
  INKWELL_TRY(validate(p));
  if (ours.channels != 1 || ref.channels != 1) {
    return Status::usage_error("line score: expects 1-channel coverage planes, got " + size_text(ours) + " (ours) and " +
                               size_text(ref) + " (reference)");
  }
  if (ours.width != ref.width || ours.height != ref.height) {
    return Status::usage_error("line score: size mismatch: ours is " + std::to_string(ours.width) + "x" +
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
