// The ink pass in memory against the memory floor, on one G-buffer EXR (the report uses the
// 1080p scene): read once (not timed), then
//  - ink: filters::detect_ink_in_bands (Sobel on normal and depth, classify, width, colour) +
//    "over" the beauty: what the default graph does between reading and writing (the ink_lines
//    node's own sequence), median of 5; detect_ms is the part before "over";
//  - floor: streaming the planes the ink reads once and writing the output once: memcpy of
//    the same bytes into fresh buffers, median of 5;
//  - the ink again with the filters' loops on baseline x86-64 instead of AVX2
//    (inkwell/filters/vector_isa.h), where the CPU has AVX2: the same masks, the time each costs.
// Prints one line of key=value pairs for bench/report.py, and a readable line. Nothing is
// asserted (STYLE.md §7). Usage: inkwell_bench_ink_floor GBUFFER.exr [camera.json [--default-allocator]]
#include <inkwell/compositor/allocator.h>
#include <inkwell/compositor/blend.h>
#include <inkwell/filters/ink.h>
#include <inkwell/filters/vector_isa.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>

#include "bench_gbuffer.h"
#include "bench_util.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using inkwell::bench::Clock;
using inkwell::bench::median;
using inkwell::bench::ms_since;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s GBUFFER.exr [camera.json]\n", argv[0]);
    return 2;
  }
  namespace gb = inkwell::gbuffer;
  namespace filters = inkwell::filters;
  // As the CLI does (allocator.h); --default-allocator measures without it.
  const bool default_allocator = argc > 3 && std::strcmp(argv[3], "--default-allocator") == 0;
  const bool heap = !default_allocator && inkwell::compositor::keep_large_buffers_in_heap();
  const filters::InkParams ip;
  auto g = inkwell::bench::read_ink_gbuffer(argv[1], argc > 2 ? argv[2] : nullptr, true);
  if (!g) return 3;
  size_t read_bytes = 0;
  for (const auto& [name, plane] : g->planes)
    if (name != gb::kColor) read_bytes += plane.data.size() * sizeof(float);
  const inkwell::PlaneF& beauty = g->planes.at(gb::kColor);
  read_bytes += beauty.data.size() * sizeof(float);
  const size_t out_bytes = static_cast<size_t>(g->width) * g->height * 4 * sizeof(float);

  std::vector<double> floor_ms;
  struct InkTimes {
    double ink_ms = 0, detect_ms = 0;
  };
  const auto time_ink = [&]() -> InkTimes {
    std::vector<double> ink_ms, detect_ms;
    for (int i = 0; i < 6; ++i) {
      auto t0 = Clock::now();
      // As the default graph runs it (compositor/src/nodes_ink.cpp, nodes_blend.cpp): the image
      // first, no centre lines and no union; each band of rows of each type coloured over it
      // (black) as soon as it is styled; then "over" the beauty, written into the ink image (its
      // last reader). The colouring runs inside detect_ink_in_bands' bands and counts as ink.
      inkwell::PlaneF ink(g->width, g->height, 4, 0.f);
      filters::InkParams node_ip = ip;
      node_ip.keep_lines = false;
      node_ip.keep_coverage = false;
      filters::InkMasks m;
      const float black[3] = {0, 0, 0};
      const filters::StyledRowsSink paint = [&](const filters::StyledRows& r) {
        return inkwell::compositor::colorize_rect({r.coverage, r.stride, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0},
                                                  black, ink);
      };
      if (!filters::detect_ink_in_bands(*g, m, node_ip, paint).ok()) return {-1, -1};
      const double detect = ms_since(t0);
      if (i) detect_ms.push_back(detect);
      if (!inkwell::compositor::over_in_place(ink, beauty).ok()) return {-1, -1};
      if (i) ink_ms.push_back(ms_since(t0));
    }
    return {median(ink_ms), median(detect_ms)};
  };
  const filters::VectorIsa isa = filters::vector_isa();
  const InkTimes best = time_ink();
  filters::set_vector_isa(filters::VectorIsa::Baseline);
  const InkTimes baseline = isa == filters::VectorIsa::Baseline ? best : time_ink();
  filters::set_vector_isa(isa);
  if (best.ink_ms < 0 || baseline.ink_ms < 0) return 4;
  for (int i = 0; i < 6; ++i) {
    std::vector<float> dst(read_bytes / sizeof(float)), img(out_bytes / sizeof(float));
    auto t0 = Clock::now();
    size_t at = 0;
    for (const auto& [name, plane] : g->planes) {
      std::memcpy(dst.data() + at, plane.data.data(), plane.data.size() * sizeof(float));
      at += plane.data.size();
    }
    std::memcpy(img.data(), beauty.data.data(), std::min(out_bytes, beauty.data.size() * sizeof(float)));
    const double ms = ms_since(t0);
    if (dst[at / 2] == -12345.f || img[0] == -12345.f) std::puts("");  // keep the copies observable
    if (i) floor_ms.push_back(ms);
  }
  std::printf("ink_floor %dx%d allocator=%s isa=%s read_bytes=%zu out_bytes=%zu ink_ms=%.2f detect_ms=%.2f "
              "floor_ms=%.2f ratio=%.2f baseline_ink_ms=%.2f baseline_detect_ms=%.2f\n",
              g->width, g->height, heap ? "heap" : "default", filters::to_string(isa), read_bytes, out_bytes, best.ink_ms,
              best.detect_ms, median(floor_ms), best.ink_ms / median(floor_ms), baseline.ink_ms, baseline.detect_ms);
  return 0;
}
