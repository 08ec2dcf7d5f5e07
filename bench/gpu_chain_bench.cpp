// One graph, two schedules: mesh -> render_gbuffer (float32 | rgba16 | rgba8) -> ink_lines
// (backend gl) -> over render_toon, with RunInputs::gpu_values on (the chain stays on the GPU
// until the output is downloaded) and off (each GL node reads its result back; the ink uploads
// the planes again). Whole compositor::run per frame, the two schedules alternated, median of
// `reps` after a warm-up that builds the programs; and how far apart their images are.
// Prints one line per format and size: key=value pairs that bench/report.py reads. Prints
// figures only; nothing is asserted (STYLE.md section 7).
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef INKWELL_BENCH_SOURCE_DIR
#define INKWELL_BENCH_SOURCE_DIR "."
#endif

namespace compositor = inkwell::compositor;

namespace {

std::string graph(const std::string& format, int w, int h) {
  const std::string src = "\"file\": \"" + std::string(INKWELL_BENCH_SOURCE_DIR) +
                          "/samples/scenes/trio.json\", \"width\": " + std::to_string(w) +
                          ", \"height\": " + std::to_string(h);
  return R"({"nodes": {
    "gbuf": {"type": "render_gbuffer", "params": {)" + src + R"(, "format": ")" + format + R"("}},
    "toon": {"type": "render_toon", "params": {)" + src + R"(, "tones": 3}},
    "ink":  {"type": "ink_lines", "inputs": {"gbuffer": "gbuf.gbuffer"}, "params": {"backend": "gl", "preset": "toon"}},
    "comp": {"type": "over", "inputs": {"fg": "ink.image", "bg": "toon.image"}}},
    "outputs": {"image": "comp.image"}})";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const std::pair<int, int> sizes[] = {{960, 540}, {1920, 1080}};
  for (const auto& [w, h] : sizes)
    for (const char* format : {"rgba8", "rgba16", "float32"}) {
      auto g = compositor::parse_graph_json(graph(format, w, h), "<gpu chain bench>");
      if (!g) return std::fprintf(stderr, "%s\n", g.status().message().c_str()), 1;
      auto plan = compositor::compile(*g, {"image"});
      if (!plan) return std::fprintf(stderr, "%s\n", plan.status().message().c_str()), 1;
      std::vector<double> ms[2];
      inkwell::PlaneF image[2];
      for (int i = 0; i <= reps; ++i)
        for (int gpu = 0; gpu < 2; ++gpu) {
          compositor::RunInputs in;
          in.gpu_values = gpu == 1;
          const auto t0 = std::chrono::steady_clock::now();
          auto res = compositor::run(*plan, in);
          const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          if (!res) return std::fprintf(stderr, "%s\n", res.status().message().c_str()), 1;
          if (i > 0) ms[gpu].push_back(t);  // run 0 builds the programs
          image[gpu] = *res->outputs.at("image").plane;
        }
      std::vector<double> ratios;  // pair by pair: the two runs of a pair saw the same machine load
      for (size_t k = 0; k < ms[0].size(); ++k) ratios.push_back(ms[1][k] / ms[0][k]);
      double max_d = 0;
      size_t differ = 0;
      for (size_t k = 0; k < image[0].data.size(); ++k) {
        const double d = std::fabs(double(image[0].data[k]) - image[1].data[k]);
        max_d = std::max(max_d, d);
        differ += d > 0;
      }
      std::printf("gpu_chain size=%dx%d format=%s readback_ms=%.1f gpu_ms=%.1f ratio=%.3f differing=%zu max_diff=%.3g\n",
                  w, h, format, median(ms[0]), median(ms[1]), median(ratios), differ, max_d);
      std::fflush(stdout);
    }
  return 0;
}
