// Shell and fin textures from a strand set: each strand is a disc (shells) or a segment (fins)
// whose radius tapers with height; union by the largest coverage.
//
// Cost: only the texels within radius + 0.5 of a strand are visited, O(size^2 + strands * r^2)
// per shell level. The geometry is in double, the coverage is rounded to float once, and the
// union compares those floats (ties: the brighter tint), so the result does not depend on the
// strand order or the thread count.
#include "fur_internal.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>

namespace inkwell::fur {

namespace {

std::atomic<std::uint64_t> g_shell_levels{0};
std::atomic<std::uint64_t> g_fin_textures{0};

/// The indices t (each once modulo n) of the texel centres t + 0.5 within `reach` of c on a
/// ring of n texels: [first, first + count), possibly below 0 or past n (wrap them).
struct Span {
  int first = 0;
  int count = 0;
};
Span ring_span(double c, double reach, int n) {
  Span s;
  s.first = static_cast<int>(std::ceil(c - 0.5 - reach));
  s.count = static_cast<int>(std::floor(c - 0.5 + reach)) - s.first + 1;
  if (s.count > n) s = {0, n};  // the reach covers the whole ring: every texel once
  return s;
}

int wrap(int t, int n) { return ((t % n) + n) % n; }

/// Signed distance from c to the texel centre t + 0.5 along the ring, the nearest image: |d| <= n/2.
double ring_delta(int t, double c, int n) { return std::remainder(t + 0.5 - c, static_cast<double>(n)); }

/// Strand radius at relative height h, or a value <= 0 when the strand stops at or below h.
double radius_at(double thickness, double h, double len) { return h < len ? thickness * (1.0 - h / len) : 0.0; }

/// Antialiased coverage of a texel centre at distance d from the axis of a strand of radius r.
float coverage(double r, double d) {
  const double a = r - d + 0.5;
  return static_cast<float>(a <= 0 ? 0.0 : (a >= 1 ? 1.0 : a));
}

/// Texel (alpha in channel 3, tint in channel 0) takes the strand if it covers more, or as much
/// and brighter.
void take(float* px, float a, float tint) {
  if (a > px[3] || (a == px[3] && a > 0 && tint > px[0])) {
    px[3] = a;
    px[0] = tint;
  }
}

/// Fills `out` (already texture_size^2 x 4) with the shell at h; strands and h already checked.
void fill_shell(const Strands& s, float h, float skin_tint, PlaneF& out) {
  const int n = s.texture_size;
  std::fill(out.data.begin(), out.data.end(), 0.0f);
  for (size_t i = 0; i < s.x.size(); ++i) {
    const double r = radius_at(s.thickness_texels, h, s.length[i]);
    if (!(r > 0)) continue;
    const double reach = r + 0.5;  // coverage is 0 from here on
    const Span sx = ring_span(s.x[i], reach, n), sy = ring_span(s.y[i], reach, n);
    for (int ky = 0; ky < sy.count; ++ky) {
      const int ty = wrap(sy.first + ky, n);
      const double dy = ring_delta(ty, s.y[i], n);
      for (int kx = 0; kx < sx.count; ++kx) {
        const int tx = wrap(sx.first + kx, n);
        const double dx = ring_delta(tx, s.x[i], n);
        const float a = coverage(r, std::sqrt(dx * dx + dy * dy));
        if (a > 0) take(&out.at(tx, ty), a, s.tint[i]);
      }
    }
  }
  // Channels 0 and 3 hold (tint, coverage); make them straight RGBA.
  const bool skin = h == 0;
  for (size_t p = 0; p < out.pixel_count(); ++p) {
    float* px = &out.data[p * 4];
    float rgb = px[0];
    if (skin) {  // the strand over the skin, blended by its coverage; the skin is opaque
      rgb = static_cast<float>(static_cast<double>(px[3]) * px[0] + (1.0 - px[3]) * skin_tint);
      px[3] = 1.0f;
    }
    px[0] = px[1] = px[2] = rgb;
  }
}

Status check_shell_inputs(const Strands& s, float skin_tint) {
  INKWELL_TRY(detail::validate_strands(s));
  if (!(skin_tint >= 0 && skin_tint <= 1)) return detail::out_of_range("skin_tint", skin_tint, "[0, 1]");
  return {};
}

}  // namespace

void detail::count_shell_levels(std::uint64_t n) { g_shell_levels.fetch_add(n, std::memory_order_relaxed); }
void detail::count_fin_textures(std::uint64_t n) { g_fin_textures.fetch_add(n, std::memory_order_relaxed); }

TextureStats texture_stats() {
  TextureStats t;
  t.shell_levels = g_shell_levels.load(std::memory_order_relaxed);
  t.fin_textures = g_fin_textures.load(std::memory_order_relaxed);
  return t;
}

Status shell_texture(const Strands& s, float h, float skin_tint, PlaneF& out) {
  INKWELL_TRY(check_shell_inputs(s, skin_tint).with_context("shell_texture"));
  if (!(h >= 0 && h <= 1)) return detail::out_of_range("shell_texture: h", h, "[0, 1] (relative height)");
  try {
    PlaneF level(s.texture_size, s.texture_size, 4);
    fill_shell(s, h, skin_tint, level);
    out = std::move(level);
  } catch (const std::bad_alloc&) {
    return Status::input_error("shell_texture: out of memory for a " + std::to_string(s.texture_size) + "^2 level");
  }
  detail::count_shell_levels(1);
  return {};
}

Status shell_stack(const Strands& s, int shells, float skin_tint, std::vector<PlaneF>& out) {
  INKWELL_TRY(check_shell_inputs(s, skin_tint).with_context("shell_stack"));
  if (!(shells >= 1 && shells <= 512)) return detail::out_of_range("shell_stack: shells", shells, "[1, 512]");
  const int levels = shells + 1;  // the skin + the shells
  try {
    // Allocated up front, so the parallel part cannot throw.
    std::vector<PlaneF> stack(static_cast<size_t>(levels), PlaneF(s.texture_size, s.texture_size, 4));
    tbb::parallel_for(0, levels, [&](int i) {
      // The same float h that a serial shell_texture(s, float(i) / float(shells)) gets; i / N and
      // 2i / 2N round to the same float, so the levels of N shells are among those of 2N.
      const float h = static_cast<float>(i) / static_cast<float>(shells);
      fill_shell(s, h, skin_tint, stack[static_cast<size_t>(i)]);
    });
    out = std::move(stack);
  } catch (const std::bad_alloc&) {
    return Status::input_error("shell_stack: out of memory for " + std::to_string(levels) + " levels of " +
                               std::to_string(s.texture_size) + "^2 texels");
  }
  detail::count_shell_levels(static_cast<std::uint64_t>(levels));
  return {};
}

Status fin_texture(const Strands& s, int height, PlaneF& out, float slab_texels) {
  INKWELL_TRY(detail::validate_strands(s).with_context("fin_texture"));
  if (!(height >= 2 && height <= 4096)) return detail::out_of_range("fin_texture: height", height, "[2, 4096] texels");
  if (!(slab_texels >= 0 && std::isfinite(slab_texels)))
    return detail::out_of_range("fin_texture: slab_texels", slab_texels, "[0, inf) texels");
  const int n = s.texture_size;
  const float slab = slab_texels > 0 ? slab_texels : static_cast<float>(n);
  try {
    PlaneF fin(n, height, 4, 0.0f);
    for (int y = 0; y < height; ++y) {
      const double h = (height - y - 0.5) / height;  // row centre; row height-1 touches the skin
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (!(s.y[i] < slab)) continue;
        const double r = radius_at(s.thickness_texels, h, s.length[i]);
        if (!(r > 0)) continue;
        const Span sx = ring_span(s.x[i], r + 0.5, n);
        for (int kx = 0; kx < sx.count; ++kx) {
          const int tx = wrap(sx.first + kx, n);
          const float a = coverage(r, std::fabs(ring_delta(tx, s.x[i], n)));
          if (a > 0) take(&fin.at(tx, y), a, s.tint[i]);
        }
      }
    }
    for (size_t p = 0; p < fin.pixel_count(); ++p) fin.data[p * 4 + 1] = fin.data[p * 4 + 2] = fin.data[p * 4];
    out = std::move(fin);
  } catch (const std::bad_alloc&) {
    return Status::input_error("fin_texture: out of memory for " + std::to_string(n) + "x" + std::to_string(height));
  }
  detail::count_fin_textures(1);
  return {};
}

}  // namespace inkwell::fur
