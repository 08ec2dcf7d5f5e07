// Ink from packed G-buffer planes against ink from float32 planes, in memory, on one G-buffer
// EXR (the report runs it per public scene):
//  - encode_ms: filters::pack_gbuffer into rgba16 / rgba8: the simulation of a renderer writing
//    the packed target. It is not part of inking: a renderer hands over the packed target.
//  - ink_ms: what inking costs from the planes as they come: float32 = detect_ink on the float
//    planes; rgba16 / rgba8 = unpack_gbuffer (the decode) + detect_ink on what it decodes, the
//    decode's share in decode_ms;
//  - bytes per pixel the ink reads of normal + depth: the float planes' 16 and the packed
//    target's 8 (rgba16) or 4 (rgba8); PackedGBuffer holds rgba8 codes in 16-bit words, so in
//    memory both packed formats read 8;
//  - coverage_px and the lines: the accuracy side (the report scores them against Freestyle
//    through `inkwell sweep`).
// Large buffers stay in the heap, as in the CLI. Formats alternate in each of 7 rounds, the first dropped; medians. Prints one line of
// key=value pairs per format for bench/report.py. Nothing is asserted (STYLE.md §7).
// Usage: inkwell_bench_packed_ink GBUFFER.exr [camera.json]
#include <inkwell/compositor/allocator.h>
#include <inkwell/filters/ink.h>
#include <inkwell/filters/packed_format.h>

#include "bench_gbuffer.h"
#include "bench_util.h"

#include <cstdio>
#include <string>
#include <vector>

using inkwell::bench::Clock;
using inkwell::bench::median;
using inkwell::bench::ms_since;

namespace {

namespace gb = inkwell::gbuffer;
namespace filters = inkwell::filters;

struct FormatRun {
  filters::GBufferFormat format;
  filters::PackedGBuffer packed;
  std::vector<double> encode_ms, decode_ms, ink_ms;
  double coverage_px = 0;
};

double coverage_px(const filters::InkMasks& m) {
  double sum = 0;
  for (float v : m.coverage.data) sum += v > 0.5f ? 1 : 0;
  return sum;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s GBUFFER.exr [camera.json]\n", argv[0]);
    return 2;
  }
  inkwell::compositor::keep_large_buffers_in_heap();  // as the CLI does (allocator.h)
  const filters::InkParams ip;
  auto g = inkwell::bench::read_ink_gbuffer(argv[1], argc > 2 ? argv[2] : nullptr, false);
  if (!g) return 3;
  std::vector<FormatRun> runs;
  for (auto f : {filters::GBufferFormat::Float32, filters::GBufferFormat::Rgba16, filters::GBufferFormat::Rgba8})
    runs.push_back({f, {}, {}, {}, {}, 0});
  for (int round = 0; round < 7; ++round) {
    for (FormatRun& r : runs) {
      filters::InkMasks m;
      if (r.format == filters::GBufferFormat::Float32) {
        const auto t0 = Clock::now();
        if (!filters::detect_ink(*g, m, ip).ok()) return 4;
        if (round) r.ink_ms.push_back(ms_since(t0));
      } else {
        auto t0 = Clock::now();
        if (!filters::pack_gbuffer(*g, r.format, r.packed).ok()) return 4;
        if (round) r.encode_ms.push_back(ms_since(t0));
        // The planes pack_gbuffer does not carry (ids) travel beside the target, as a renderer's
        // id targets do; handing them over is not timed.
        gb::GBuffer decoded;
        t0 = Clock::now();
        if (!filters::unpack_gbuffer(r.packed, decoded).ok()) return 4;
        const double decode = ms_since(t0);
        for (const auto& [name, plane] : g->planes)
          if (name != gb::kNormal && name != gb::kDepth) decoded.planes[name] = plane;
        decoded.intrinsics = g->intrinsics;
        const auto t1 = Clock::now();
        if (!filters::detect_ink(decoded, m, ip).ok()) return 4;
        if (round) {
          r.decode_ms.push_back(decode);
          r.ink_ms.push_back(decode + ms_since(t1));
        }
      }
      r.coverage_px = coverage_px(m);
    }
  }
  const double float_ms = median(runs[0].ink_ms);
  for (const FormatRun& r : runs) {
    const bool f32 = r.format == filters::GBufferFormat::Float32;
    const int target_bytes = f32 ? 16 : filters::gbuffer_format_bits(r.format) / 2;
    std::printf("packed_ink %dx%d format=%s encode_ms=%.2f decode_ms=%.2f ink_ms=%.2f ratio=%.3f "
                "target_bytes_px=%d memory_bytes_px=%d coverage_px=%.0f depth_step_rel=%.3g\n",
                g->width, g->height, filters::to_string(r.format), f32 ? 0.0 : median(r.encode_ms),
                f32 ? 0.0 : median(r.decode_ms), median(r.ink_ms), median(r.ink_ms) / float_ms, target_bytes,
                f32 ? 16 : 8, r.coverage_px, filters::depth_step_rel(r.format, r.packed.range));
  }
  return 0;
}
