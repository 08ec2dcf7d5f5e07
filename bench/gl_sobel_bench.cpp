// OpenCV sobel vs GLSL sobel_gl (OSMesa) at 960x540 and 1920x1080, 3-channel planes (a
// normal pass): median of 10 runs each, GLSL split into upload / filter / readback.
// Prints figures only; nothing is asserted (STYLE.md §7).
#include <inkwell/filters/sobel.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/sobel_gl.h>

#include "bench_util.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using inkwell::bench::median;

int main() {
  auto ctx = inkwell::gl::create_offscreen_context();
  if (!ctx) {
    std::fprintf(stderr, "%s\n", ctx.status().message().c_str());
    return 3;
  }
  std::printf("renderer: %s | %s\n", (*ctx)->renderer().c_str(), (*ctx)->version().c_str());
  // min is printed beside the median: on this sandbox a call whose outputs land on fresh pages
  // pays ~100 ms of page faults at 1080p, so OpenCV's times are bimodal (see the report).
  std::printf("%-10s %4s %10s %10s %10s %10s %10s %12s %10s\n", "size", "ch", "opencv_ms", "(min)", "glsl_ms", "(min)",
              "upload_ms", "readback_ms", "max|d|");
  constexpr int kRuns = 10;
  for (const auto& [w, h] : {std::pair{960, 540}, std::pair{1920, 1080}}) {
    const int channels = 3;
    inkwell::PlaneF src(w, h, channels);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.f, 1.f);
    for (float& v : src.data) v = u(rng);
    std::vector<double> cpu, filt, up, down;
    inkwell::PlaneF cx, cy, gx, gy;
    // The two loops run apart: llvmpipe's worker threads and OpenCV's share the cores.
    for (int r = 0; r < kRuns; ++r) {
      const auto t0 = inkwell::bench::Clock::now();
      if (!inkwell::filters::sobel(src, cx, cy)) return 4;
      cpu.push_back(inkwell::bench::ms_since(t0));
    }
    for (int r = 0; r < kRuns; ++r) {
      inkwell::gl::GlTimings t;
      const inkwell::Status s = inkwell::gl::sobel_gl(**ctx, src, gx, gy, {}, &t);
      if (!s) {
        std::fprintf(stderr, "%s\n", s.message().c_str());
        return 4;
      }
      filt.push_back(t.filter_ms);
      up.push_back(t.upload_ms);
      down.push_back(t.readback_ms);
    }
    double max_d = 0;
    for (size_t i = 0; i < gx.data.size(); ++i) {
      max_d = std::max({max_d, std::abs(double(gx.data[i]) - cx.data[i]), std::abs(double(gy.data[i]) - cy.data[i])});
    }
    std::printf("%4dx%-5d %4d %10.2f %10.2f %10.2f %10.2f %10.2f %12.2f %10.3g\n", w, h, channels, median(cpu),
                *std::min_element(cpu.begin(), cpu.end()), median(filt), *std::min_element(filt.begin(), filt.end()),
                median(up), median(down), max_d);
  }
  return 0;
}
