// Test helpers for inkwell::filters: the published kernel taps (typed in from the
// literature, not taken from kernel_weights), a double-precision reference
// correlation with a replicate border, and synthetic G-buffers.
#pragma once

#include <inkwell/filters/kernels.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <algorithm>
#include <cmath>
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
