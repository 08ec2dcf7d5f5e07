// filters::detect_ink (CPU: OpenCV + TBB) vs gl::detect_ink (GLSL on the offscreen context)
// on the public scenes, default params with the scene's camera (view normals: borders on):
// median of 5 runs each after one warm-up (program builds and allocation not counted), GL split
// into prepare / upload / passes / readback, plus how many centre-line pixels differ.
// Prints figures only; nothing is asserted (STYLE.md §7).
// Usage: inkwell_bench_gl_ink [shared data dir] (default: $INKWELL_SHARED_DATA or ../shared/data)
#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/ink_gl.h>

#include "bench_util.h"

#include <algorithm>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using inkwell::bench::median;
using inkwell::bench::ms_since;

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Keep freed memory in the process: both backends allocate ~90 MB of planes per 1080p call,
  // and a fresh page costs this sandbox dearly (~200 ms per 88 MB, bimodal), which would swamp
  // the figures of either backend. A renderer reusing its buffers pays it once.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
  const std::string root = inkwell::bench::shared_data_root(argc > 1 ? argv[1] : nullptr);
  inkwell::gl::ContextParams cp;
  cp.major = 3, cp.minor = 3;  // the ink shaders are GLSL 330
  auto ctx = inkwell::gl::create_offscreen_context(cp);
  if (!ctx) {
    std::fprintf(stderr, "%s\n", ctx.status().message().c_str());
    return 3;
  }
  std::printf("renderer: %s | %s\n", (*ctx)->renderer().c_str(), (*ctx)->version().c_str());
  std::printf("%-20s %9s %8s %8s %8s %8s %8s %8s %9s\n", "scene", "size", "cpu_ms", "gl_ms", "prep", "upload",
              "passes", "readback", "lines!=");
  constexpr int kRuns = 5;
  for (const char* scene : {"bunny", "far", "mechanical", "open", "suzanne_trio", "suzanne_trio_1080p"}) {
    const std::string dir = root + "/scenes/" + scene;
    auto gb = inkwell::gbuffer::read_gbuffer(dir + "/gbuffer.exr");
    if (!gb) {
      std::fprintf(stderr, "%s: %s\n", scene, gb.status().message().c_str());
      continue;
    }
    auto cam = inkwell::gbuffer::load_camera_json(dir + "/camera.json", inkwell::gbuffer::CameraUse::Normals);
    if (cam) (void)inkwell::gbuffer::normals_to_view(*gb, *cam);
    inkwell::filters::InkMasks cpu, gpu;
    std::vector<double> c_ms, g_ms, prep, up, passes, down;
    for (int r = 0; r <= kRuns; ++r) {
      cpu = {};  // released first, so that the next run can reuse the pages (see main)
      const auto t0 = inkwell::bench::Clock::now();
      if (!inkwell::filters::detect_ink(*gb, cpu).ok()) return 4;
      if (r > 0) c_ms.push_back(ms_since(t0));
    }
    for (int r = 0; r <= kRuns; ++r) {
      inkwell::gl::InkGlTimings t;
      gpu = {};
      const inkwell::Status s = inkwell::gl::detect_ink(**ctx, *gb, gpu, {}, &t);
      if (!s.ok()) {
        std::fprintf(stderr, "%s: %s\n", scene, s.message().c_str());
        return 4;
      }
      if (r == 0) continue;
      g_ms.push_back(t.total_ms());
      prep.push_back(t.prepare_ms);
      up.push_back(t.upload_ms);
      passes.push_back(t.passes_ms);
      down.push_back(t.readback_ms);
    }
    size_t differ = 0;
    for (int t = 0; t < inkwell::filters::kEdgeTypeCount; ++t) {
      const auto& a = cpu.lines[t].data;
      const auto& b = gpu.lines[t].data;
      if (a.size() != b.size()) continue;
      for (size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
    }
    std::printf("%-20s %4dx%-4d %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %9zu\n", scene, gb->width, gb->height,
                median(c_ms), median(g_ms), median(prep), median(up), median(passes), median(down), differ);
  }
  return 0;
}
