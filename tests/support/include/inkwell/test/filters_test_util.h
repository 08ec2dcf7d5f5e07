// Test helpers for inkwell::filters: the published kernel taps (typed in from the
// literature, not taken from kernel_weights), a double-precision reference
// correlation with a replicate border, and synthetic G-buffers.
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::test {

struct Taps {
  std::vector<double> derivative, smoothing;
};

/// Sobel (1968), Scharr (2000), Prewitt (1970) taps as published.
inline Taps published_taps(filters::KernelKind kind) {
  switch (kind) {
    case filters::KernelKind::Sobel3: return {{-1, 0, 1}, {1, 2, 1}};
    case filters::KernelKind::Sobel5: return {{-1, -2, 0, 2, 1}, {1, 4, 6, 4, 1}};
    case filters::KernelKind::Scharr3: return {{-1, 0, 1}, {3, 10, 3}};
    case filters::KernelKind::Prewitt3: return {{-1, 0, 1}, {1, 1, 1}};
  }
  return {};
}

inline const std::vector<filters::KernelKind>& all_kinds() {
  static const std::vector<filters::KernelKind> kinds = {filters::KernelKind::Sobel3, filters::KernelKind::Sobel5,
                                                         filters::KernelKind::Scharr3, filters::KernelKind::Prewitt3};
  return kinds;
}

/// Brute-force 2D correlation of channel c with outer(along_y, along_x), edge pixels replicated.
inline std::vector<double> correlate_ref(const PlaneF& src, int c, const std::vector<double>& along_x,
                                         const std::vector<double>& along_y) {
  const int r = static_cast<int>(along_x.size() / 2);
  std::vector<double> out(src.pixel_count(), 0.0);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      double sum = 0;
      for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) {
          const int sx = std::clamp(x + i, 0, src.width - 1), sy = std::clamp(y + j, 0, src.height - 1);
          sum += along_y[j + r] * along_x[i + r] * src.at(sx, sy, c);
        }
      out[static_cast<size_t>(y) * src.width + x] = sum;
    }
  return out;
}

/// An all-valid G-buffer with the given depth and normal planes (either may be empty = absent).
inline gbuffer::GBuffer make_gbuffer(int w, int h, PlaneF depth, PlaneF normal, Mask valid = {}) {
  gbuffer::GBuffer gb;
  gb.width = w;
  gb.height = h;
  if (!depth.empty()) gb.planes[gbuffer::kDepth] = std::move(depth);
  if (!normal.empty()) gb.planes[gbuffer::kNormal] = std::move(normal);
  gb.valid = valid.empty() ? Mask(w, h, 1, 1) : std::move(valid);
  return gb;
}

/// A 3-channel plane filled with one normal.
inline PlaneF constant_normals(int w, int h, double nx, double ny, double nz) {
  PlaneF n(w, h, 3);
  for (size_t p = 0; p < n.pixel_count(); ++p) {
    n.data[p * 3 + 0] = static_cast<float>(nx);
    n.data[p * 3 + 1] = static_cast<float>(ny);
    n.data[p * 3 + 2] = static_cast<float>(nz);
  }
  return n;
}

inline size_t count_ones(const PlaneF& m) {
  return static_cast<size_t>(std::count(m.data.begin(), m.data.end(), 1.f));
}

/// Every value is exactly 0 or 1.
inline bool is_binary(const PlaneF& m) {
  return std::all_of(m.data.begin(), m.data.end(), [](float v) { return v == 0.f || v == 1.f; });
}

}  // namespace inkwell::test

// ---------------------------------------------------------------------------
// Ink helpers: per-type access, parameter presets, synthetic G-buffers with a
// known answer, geometric transforms of a G-buffer, and an independent
// double-precision reference of the two filtered tests (depth D2 and crease cosine).
// ---------------------------------------------------------------------------

namespace inkwell::test {

using filters::EdgeType;

inline const std::vector<EdgeType>& all_edge_types() {
  static const std::vector<EdgeType> t = {EdgeType::Silhouette, EdgeType::Border, EdgeType::Crease,
                                          EdgeType::Material, EdgeType::Object};
  return t;
}
inline const PlaneF& lines_of(const filters::InkMasks& m, EdgeType t) { return m.lines[static_cast<int>(t)]; }
inline const PlaneF& styled_of(const filters::InkMasks& m, EdgeType t) { return m.styled[static_cast<int>(t)]; }

/// Params with only the listed types on (everything else default).
inline filters::InkParams ink_only(std::initializer_list<EdgeType> on) {
  filters::InkParams p;
  p.silhouette = p.border = p.crease = p.material = p.object = false;
  for (EdgeType t : on) {
    switch (t) {
      case EdgeType::Silhouette: p.silhouette = true; break;
      case EdgeType::Border: p.border = true; break;
      case EdgeType::Crease: p.crease = true; break;
      case EdgeType::Material: p.material = true; break;
      case EdgeType::Object: p.object = true; break;
    }
  }
  return p;
}

/// Depth whose inverse is `inv(x, y)` (evaluated in double at the pixel index), rounded to float once.
inline PlaneF depth_from_inverse(int w, int h, const std::function<double(int, int)>& inv) {
  PlaneF d(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d.at(x, y) = static_cast<float>(1.0 / inv(x, y));
  return d;
}

/// Exact perspective plane for pinhole (fx, fy, cx, cy): the planar depth t of the plane n.P = dist
/// along the ray r = ((x+0.5-cx)/fx, -(y+0.5-cy)/fy, -1) is dist / (n.r), so 1/t = n.r / dist is affine in x, y.
inline PlaneF perspective_plane_depth(int w, int h, const gbuffer::Intrinsics& k, double nx, double ny, double nz,
                                      double dist) {
  return depth_from_inverse(w, h, [&](int x, int y) {
    const double rx = (x + 0.5 - k.cx) / k.fx, ry = -(y + 0.5 - k.cy) / k.fy, rz = -1.0;
    return (nx * rx + ny * ry + nz * rz) / dist;
  });
}

inline bool all_finite(const PlaneF& p) {
  return std::all_of(p.data.begin(), p.data.end(), [](float v) { return std::isfinite(v); });
}

inline bool all_in_unit_interval(const PlaneF& p) {
  return std::all_of(p.data.begin(), p.data.end(), [](float v) { return v >= 0.f && v <= 1.f; });
}

/// Every output plane of `m` finite, in [0, 1], and every non-empty one w x h; "" when fine, else what failed.
inline std::string check_masks(const filters::InkMasks& m, int w, int h) {
  auto check = [&](const PlaneF& p, const std::string& name, bool may_be_empty) -> std::string {
    if (p.empty()) return may_be_empty ? "" : name + " is empty";
    if (!p.same_size(w, h) || p.channels != 1) return name + " has the wrong size";
    if (!all_finite(p)) return name + " holds NaN or Inf";
    if (!all_in_unit_interval(p)) return name + " leaves [0, 1]";
    return "";
  };
  for (EdgeType t : all_edge_types()) {
    const std::string n = filters::to_string(t);
    std::string e = check(lines_of(m, t), "lines[" + n + "]", true);
    if (e.empty() && !is_binary(lines_of(m, t))) e = "lines[" + n + "] is not {0, 1}";
    if (e.empty()) e = check(styled_of(m, t), "styled[" + n + "]", true);
    if (e.empty() && lines_of(m, t).empty() != styled_of(m, t).empty()) e = n + ": lines and styled differ in emptiness";
    if (!e.empty()) return e;
  }
  return check(m.coverage, "coverage", false);
}

/// Pixels where `later` has ink (> 0) and `earlier` has none; an empty plane counts as no ink.
inline size_t added_pixels(const PlaneF& earlier, const PlaneF& later) {
  size_t n = 0;
  for (size_t i = 0; i < later.data.size(); ++i) n += later.data[i] > 0 && (earlier.empty() || earlier.data[i] == 0);
  return n;
}

/// Pixels where a and b differ (both non-empty and the same size, else SIZE_MAX).
inline size_t differing_pixels(const PlaneF& a, const PlaneF& b) {
  if (a.data.size() != b.data.size()) return std::numeric_limits<size_t>::max();
  size_t n = 0;
  for (size_t i = 0; i < a.data.size(); ++i) n += a.data[i] != b.data[i];
  return n;
}

inline size_t count_nonzero(const PlaneF& m) {
  return static_cast<size_t>(std::count_if(m.data.begin(), m.data.end(), [](float v) { return v != 0.f; }));
}

// --- Geometric transforms ---------------------------------------------------

enum class Flip { MirrorX, MirrorY, Transpose };

inline const char* to_string(Flip f) {
  return f == Flip::MirrorX ? "mirror x" : f == Flip::MirrorY ? "mirror y" : "transpose";
}

/// Plane p flipped: pixel (x, y) of the result is p(W-1-x, y) / p(x, H-1-y) / p(y, x). Values copied as they are.
template <class T>
Plane<T> flip_plane(const Plane<T>& p, Flip f) {
  if (p.empty()) return p;
  const bool t = f == Flip::Transpose;
  Plane<T> out(t ? p.height : p.width, t ? p.width : p.height, p.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int sx = f == Flip::MirrorX ? p.width - 1 - x : t ? y : x;
      const int sy = f == Flip::MirrorY ? p.height - 1 - y : t ? x : y;
      for (int c = 0; c < p.channels; ++c) out.at(x, y, c) = p.at(sx, sy, c);
    }
  return out;
}

/// The G-buffer of the flipped camera image. View-space normals keep N.V with the flipped view ray
/// ((x+0.5-cx)/fx, -(y+0.5-cy)/fy, -1): mirror x negates N.x, mirror y negates N.y, transpose maps
/// (nx, ny, nz) to (-ny, -nx, nz). Negation and swapping are exact, so angles between normals are
/// bit-identical. Intrinsics follow (cx -> W - cx, and so on).
inline gbuffer::GBuffer flip_gbuffer(const gbuffer::GBuffer& gb, Flip f) {
  gbuffer::GBuffer out = gb;
  out.planes.clear();
  for (const auto& [name, plane] : gb.planes) out.planes[name] = flip_plane(plane, f);
  out.valid = flip_plane(gb.valid, f);
  if (f == Flip::Transpose) std::swap(out.width, out.height);
  if (PlaneF* n = out.planes.count(gbuffer::kNormal) ? &out.planes[gbuffer::kNormal] : nullptr) {
    for (size_t p = 0; p < n->pixel_count(); ++p) {
      float* v = &n->data[p * 3];
      if (f == Flip::MirrorX) v[0] = -v[0];
      if (f == Flip::MirrorY) v[1] = -v[1];
      if (f == Flip::Transpose) {
        const float nx = v[0];
        v[0] = -v[1];
        v[1] = -nx;
      }
    }
  }
  gbuffer::Intrinsics& k = out.intrinsics;
  if (k.known()) {
    if (f == Flip::MirrorX) k.cx = gb.width - gb.intrinsics.cx;
    if (f == Flip::MirrorY) k.cy = gb.height - gb.intrinsics.cy;
    if (f == Flip::Transpose) k = {gb.intrinsics.fy, gb.intrinsics.fx, gb.intrinsics.cy, gb.intrinsics.cx};
  }
  return out;
}

// --- Half floats --------------------------------------------------------------

/// v rounded to the nearest IEEE half (ties to even), for |v| in the normal half range [2^-14, 65504].
inline float round_to_half(float v) {
  if (v == 0.f) return v;
  int e = 0;
  const double m = std::frexp(static_cast<double>(v), &e);  // v = m 2^e, |m| in [0.5, 1)
  return static_cast<float>(std::ldexp(std::nearbyint(std::ldexp(m, 11)), e - 11));  // 11 significant bits
}

// --- Independent double-precision reference of the filtered tests --------------

/// Box erosion of `valid` by `r` with the image edge replicated (outside = the edge pixel).
inline std::vector<bool> footprint_ref(const Mask& valid, int r) {
  std::vector<bool> out(valid.pixel_count(), true);
  for (int y = 0; y < valid.height; ++y)
    for (int x = 0; x < valid.width; ++x)
      for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) {
          const int sx = std::clamp(x + i, 0, valid.width - 1), sy = std::clamp(y + j, 0, valid.height - 1);
          if (!valid.at(sx, sy)) out[static_cast<size_t>(y) * valid.width + x] = false;
        }
  return out;
}

/// Second-difference taps typed in (not read from kernel_weights): [1, -2, 1] for the 3-tap
/// kernels, OpenCV's getDerivKernels(2, 0, 5) = [1, 0, -2, 0, 1] for Sobel5.
inline std::vector<double> second_taps(filters::KernelKind kind) {
  return kind == filters::KernelKind::Sobel5 ? std::vector<double>{1, 0, -2, 0, 1} : std::vector<double>{1, -2, 1};
}

/// What the double-precision depth references share: 1/z of valid pixels with depth > 0 (0
/// elsewhere), the footprint, the second-difference taps and the smoothing normalised to sum 1.
struct InverseDepthRef {
  InverseDepthRef(const PlaneF& depth, const Mask& valid, filters::KernelKind kind)
      : w(depth.width), h(depth.height), second(second_taps(kind)), smooth(published_taps(kind).smoothing),
        inv(depth.pixel_count(), 0.0) {
    r = static_cast<int>(second.size() / 2);
    double sum = 0;
    for (double v : smooth) sum += v;
    for (double& v : smooth) v /= sum;
    for (size_t i = 0; i < inv.size(); ++i)
      if (valid.data[i] && depth.data[i] > 0) inv[i] = 1.0 / static_cast<double>(depth.data[i]);
    fp = footprint_ref(valid, r);
  }
  /// 1/z at (x, y), replicate border.
  double at(int x, int y) const {
    return inv[static_cast<size_t>(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
  }
  /// The second difference along `axis` (0 = x) at (x, y), smoothed across.
  double d2(int x, int y, int axis) const {
    double v = 0;
    for (int j = -r; j <= r; ++j)
      for (int k = -r; k <= r; ++k)
        v += (axis == 0 ? second[k + r] * smooth[j + r] : smooth[k + r] * second[j + r]) * at(x + k, y + j);
    return v;
  }

  int w, h, r = 0;
  std::vector<double> second, smooth, inv;
  std::vector<bool> fp;
};

/// max over x and y of -D2(1/z) / (1/z) in double on footprint pixels with depth > 0 (else -inf):
/// the quantity detect_ink compares with depth_rel. Replicate border, smoothing normalised to sum 1.
inline std::vector<double> relative_d2_ref(const PlaneF& depth, const Mask& valid, filters::KernelKind kind) {
  const InverseDepthRef ref(depth, valid, kind);
  std::vector<double> out(ref.inv.size(), -std::numeric_limits<double>::infinity());
  for (int y = 0; y < ref.h; ++y)
    for (int x = 0; x < ref.w; ++x) {
      const size_t i = static_cast<size_t>(y) * ref.w + x;
      if (!ref.fp[i] || !(ref.inv[i] > 0)) continue;
      out[i] = std::max(-ref.d2(x, y, 0), -ref.d2(x, y, 1)) / ref.inv[i];
    }
  return out;
}

/// The depth-jump lines the detector must draw, in double: per axis, on the near side (D2 < -1e-3/z,
/// footprint valid, at least r px from the image edge along that axis), -D2/(1/z) > depth_rel,
/// and no near-side neighbour along the axis whose central difference |1/z(+1) - 1/z(-1)| exceeds
/// 1.01 x this pixel's. `borderline[i]` marks pixels within 1e-4 of any of those decisions
/// (float rounding may go either way there).
inline std::vector<float> depth_lines_ref(const PlaneF& depth, const Mask& valid, filters::KernelKind kind,
                                          double depth_rel, std::vector<bool>& borderline) {
  const InverseDepthRef ref(depth, valid, kind);
  const int w = ref.w, h = ref.h, r = ref.r;
  const std::vector<double>& inv = ref.inv;
  std::vector<float> out(inv.size(), 0.f);
  borderline.assign(inv.size(), false);
  for (int axis = 0; axis < 2; ++axis) {
    const int dx = axis == 0 ? 1 : 0, dy = 1 - dx;
    auto central = [&](int x, int y) { return std::fabs(ref.at(x + dx, y + dy) - ref.at(x - dx, y - dy)); };
    auto inside = [&](int x, int y) {
      const int pos = axis == 0 ? x : y, len = axis == 0 ? w : h;
      const size_t i = static_cast<size_t>(y) * w + x;
      return ref.fp[i] && inv[i] > 0 && pos >= r && pos < len - r;
    };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!inside(x, y)) continue;
        const size_t i = static_cast<size_t>(y) * w + x;
        const double rel = -ref.d2(x, y, axis) / inv[i];
        if (std::fabs(rel - depth_rel) < 1e-4) borderline[i] = true;
        if (!(rel > depth_rel)) continue;
        bool kept = true;
        for (int sgn = -1; sgn <= 1; sgn += 2) {
          const int nx = x + sgn * dx, ny = y + sgn * dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h || !inside(nx, ny)) continue;
          const double nd2 = ref.d2(nx, ny, axis), ratio = central(nx, ny) / std::max(central(x, y), 1e-300);
          const double near_margin = -1e-3 * inv[static_cast<size_t>(ny) * w + nx];
          if (std::fabs(nd2 - near_margin) < 1e-6 || std::fabs(ratio - 1.01) < 1e-4) borderline[i] = true;
          if (nd2 < near_margin && ratio > 1.01) kept = false;
        }
        if (kept) out[i] = 1.f;
      }
  }
  return out;
}

/// The two smoothed normals either side of (x, y) along `axis` (0 = x): the derivative's
/// positive taps into `a`, the negative ones into `b`, taps spread `span` px, replicate border.
inline void crease_sides_ref(const PlaneF& normal, const Mask& valid, const Taps& t, int span, int x, int y, int axis,
                             double a[3], double b[3]) {
  const int w = normal.width, h = normal.height, r = static_cast<int>(t.derivative.size() / 2);
  for (int c = 0; c < 3; ++c) a[c] = b[c] = 0;
  for (int i = -r; i <= r; ++i) {    // along the axis: derivative taps, spread
    const double d = t.derivative[i + r];
    if (d == 0) continue;
    for (int j = -r; j <= r; ++j) {  // across: smoothing
      const int sx = std::clamp(axis == 0 ? x + i * span : x + j, 0, w - 1);
      const int sy = std::clamp(axis == 0 ? y + j : y + i * span, 0, h - 1);
      for (int c = 0; c < 3; ++c)
        (d > 0 ? a : b)[c] += std::fabs(d) * t.smoothing[j + r] * (valid.at(sx, sy) ? normal.at(sx, sy, c) : 0.0);
    }
  }
}

/// cos(angle(A, B)) of the two sides of (x, y) along `axis` (crease_sides_ref) into cos_ab;
/// false where a side is zero.
inline bool crease_cos_ref(const PlaneF& normal, const Mask& valid, const Taps& t, int span, int x, int y, int axis,
                           double& cos_ab) {
  double a[3], b[3];
  crease_sides_ref(normal, valid, t, span, x, y, axis, a, b);
  double dot = 0, la = 0, lb = 0;
  for (int c = 0; c < 3; ++c) dot += a[c] * b[c], la += a[c] * a[c], lb += b[c] * b[c];
  if (!(la > 0 && lb > 0)) return false;
  cos_ab = dot / std::sqrt(la * lb);
  return true;
}

/// What the crease references share: the published taps, cos(crease_deg), and the footprint of
/// the derivative spread `span` px.
struct CreaseRef {
  CreaseRef(const Mask& valid, filters::KernelKind kind, int span, double crease_deg)
      : t(published_taps(kind)), r(static_cast<int>(t.derivative.size() / 2)),
        cos_t(std::cos(crease_deg * 3.14159265358979323846 / 180.0)), fp(footprint_ref(valid, r * span)) {}
  Taps t;
  int r;
  double cos_t;
  std::vector<bool> fp;
};

/// min over x and y of cos(angle(A, B)) - cos(crease_deg) in double, A and B the smoothed normals
/// of the derivative's + and - taps spread `span` px (crease where < 0); +inf off the footprint
/// or where a side is zero.
inline std::vector<double> crease_margin_ref(const PlaneF& normal, const Mask& valid, filters::KernelKind kind,
                                             int span, double crease_deg) {
  const CreaseRef ref(valid, kind, span, crease_deg);
  const int w = normal.width, h = normal.height;
  std::vector<double> out(normal.pixel_count(), std::numeric_limits<double>::infinity());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      if (!ref.fp[p]) continue;
      for (int axis = 0; axis < 2; ++axis) {
        double cos_ab = 0;
        if (crease_cos_ref(normal, valid, ref.t, span, x, y, axis, cos_ab)) out[p] = std::min(out[p], cos_ab - ref.cos_t);
      }
    }
  return out;
}

/// The crease lines the detector must draw, in double: per axis, the band where
/// cos(angle(A, B)) < cos(crease_deg) (A, B as in crease_margin_ref, that axis only), thinned to
/// both pixels of the adjacent pair whose turn 1 - cos(n(p), n(p+1)) is a local maximum (>= both
/// neighbouring pairs, > 0). 1 = line.
inline std::vector<float> crease_lines_ref(const PlaneF& normal, const Mask& valid, filters::KernelKind kind,
                                           int span, double crease_deg) {
  const CreaseRef ref(valid, kind, span, crease_deg);
  const int w = normal.width, h = normal.height;
  std::vector<float> out(normal.pixel_count(), 0.f);
  for (int axis = 0; axis < 2; ++axis) {
    const int dx = axis == 0 ? 1 : 0, dy = 1 - dx;
    auto turn = [&](int x, int y) -> double {  // pair (x, y) - (x + dx, y + dy)
      if (x < 0 || y < 0 || x + dx >= w || y + dy >= h || !valid.at(x, y) || !valid.at(x + dx, y + dy)) return 0;
      double dot = 0, la = 0, lb = 0;
      for (int c = 0; c < 3; ++c) {
        const double a = normal.at(x, y, c), b = normal.at(x + dx, y + dy, c);
        dot += a * b, la += a * a, lb += b * b;
      }
      return la > 0 && lb > 0 ? 1 - dot / std::sqrt(la * lb) : 0;
    };
    auto peak = [&](int x, int y) {
      const double v = turn(x, y);
      return v > 0 && v >= turn(x - dx, y - dy) && v >= turn(x + dx, y + dy);
    };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t p = static_cast<size_t>(y) * w + x;
        if (!ref.fp[p]) continue;
        double cos_ab = 0;
        const bool band = crease_cos_ref(normal, valid, ref.t, span, x, y, axis, cos_ab) && cos_ab < ref.cos_t;
        if (band && (peak(x, y) || peak(x - dx, y - dy))) out[p] = 1.f;
      }
  }
  return out;
}

// --- Synthetic scenes -------------------------------------------------------------

// A smooth synthetic scene (pinhole fx = fy = 120, 128x96), ray-traced in double: a tilted ground
// plane (exact perspective, depth 1.92 .. 25, cut there), a sphere in front of it (depth 4.4 .. 5,
// analytic normals, ~14 px radius) and a convex wedge of two flat faces meeting at 90 deg (a
// flat-shaded crease, depth 4.5 .. 5); background above the ground's far edge.
inline gbuffer::GBuffer smooth_scene() {
  const int w = 128, h = 96;
  const gbuffer::Intrinsics k{120, 120, w / 2.0, h / 2.0};
  PlaneF depth(w, h, 1, 1e10f), normal(w, h, 3, 0.f), object(w, h, 1, 0.f), material(w, h, 1, 0.f);
  Mask valid(w, h, 1, 0);
  const double sc[3] = {-0.3, -0.1, -5.0}, sr = 0.6;  // sphere centre, radius (camera space)
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double r[3] = {(x + 0.5 - k.cx) / k.fx, -(y + 0.5 - k.cy) / k.fy, -1.0};
      double best = 1e30, n[3] = {0, 0, 0};
      float obj = 0, mat = 0;
      // Ground y = -1 tilted: n = (0, 1, 0.12), n.P = -1; planar depth t = -1 / (n.r).
      const double g = r[1] + 0.12 * r[2];
      if (g < -0.04) {
        best = -1.0 / g;
        const double l = std::hypot(1.0, 0.12);
        n[0] = 0, n[1] = 1 / l, n[2] = 0.12 / l;
        obj = 1, mat = 1;
      }
      // Sphere: |t r - c| = sr, nearest root.
      const double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      const double rc = r[0] * sc[0] + r[1] * sc[1] + r[2] * sc[2];
      const double cc = sc[0] * sc[0] + sc[1] * sc[1] + sc[2] * sc[2];
      const double disc = rc * rc - rr * (cc - sr * sr);
      if (disc > 0) {
        const double t = (rc - std::sqrt(disc)) / rr;
        if (t < best) {
          best = t;
          for (int c = 0; c < 3; ++c) n[c] = (t * r[c] - sc[c]) / sr;
          obj = 2, mat = 2;
        }
      }
      // Wedge: faces n = (-+0.7071, 0, 0.7071) through the ridge x = 0.6, z = -4.5, for y in (-0.4, 0.3).
      for (int f = 0; f < 2; ++f) {
        const double s = f == 0 ? -1 : 1;
        const double nn[3] = {s * 0.70710678, 0, 0.70710678};
        const double dist = nn[0] * 0.6 + nn[2] * -4.5;  // through (0.6, *, -4.5), the ridge
        const double t = dist / (nn[0] * r[0] + nn[2] * r[2]);
        const double px = t * r[0], py = t * r[1];
        if (t > 0 && py > -0.4 && py < 0.3 && (f == 0 ? px <= 0.6 : px > 0.6) && std::abs(px - 0.6) < 0.5 &&
            t < best) {
          best = t;
          for (int c = 0; c < 3; ++c) n[c] = nn[c];
          obj = 3, mat = 3;
        }
      }
      if (best >= 1e29) continue;
      valid.at(x, y) = 1;
      depth.at(x, y) = static_cast<float>(best);
      for (int c = 0; c < 3; ++c) normal.at(x, y, c) = static_cast<float>(n[c]);
      object.at(x, y) = obj;
      material.at(x, y) = mat;
    }
  gbuffer::GBuffer gb = make_gbuffer(w, h, depth, normal, valid);
  gb.planes[gbuffer::kObjectId] = object;
  gb.planes[gbuffer::kMaterialId] = material;
  gb.intrinsics = k;
  gb.normal_space = gbuffer::NormalSpace::View;
  return gb;
}


}  // namespace inkwell::test
