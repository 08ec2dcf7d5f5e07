// gl::render_silhouettes per public scene at 960x540: F1 against Blender Freestyle
// (filters::score_lines, ink_score.py's metric, 2 px) and the time of one call, median of 5
// after one warm-up (which builds the programs and targets), for each method side by side.
// Time = the whole call (CPU prepare incl. the edge census, draws, readback, plane split).
// Explicit edges are scored on silhouettes + borders + creases, 2a/2b on their silhouettes.
// Scenes: argv[1] or INKWELL_SHARED_DATA or the path compiled in, + "/scenes/<name>"; a scene
// whose reference is not 960x540 (suzanne_trio_1080p) is skipped: same geometry as suzanne_trio.
// Prints figures only; nothing is asserted (STYLE.md §7).
#include <inkwell/filters/line_score.h>
#include <inkwell/gbuffer/image_read.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/scene/scene.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#ifndef INKWELL_BENCH_SHARED_DATA
#define INKWELL_BENCH_SHARED_DATA ""
#endif

namespace {

namespace gl = inkwell::gl;
namespace scene = inkwell::scene;
using M = gl::SilhouetteMethod;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("INKWELL_SHARED_DATA");
  const std::string root = std::string(argc > 1 ? argv[1] : env && *env ? env : INKWELL_BENCH_SHARED_DATA) + "/scenes";
  if (!std::filesystem::is_directory(root)) {
    std::fprintf(stderr, "no scenes folder at %s\n", root.c_str());
    return 1;
  }
  auto ctx = gl::create_offscreen_context();
  if (!ctx) {
    std::fprintf(stderr, "%s\n", ctx.status().message().c_str());
    return 1;
  }
  std::printf("renderer: %s | %s\n", (*ctx)->renderer().c_str(), (*ctx)->version().c_str());
  std::vector<std::string> dirs;
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (std::filesystem::exists(e.path() / "scene.json") && std::filesystem::exists(e.path() / "freestyle.png"))
      dirs.push_back(e.path().string());
  std::sort(dirs.begin(), dirs.end());
  const M methods[] = {M::ExplicitEdges, M::BackfaceBias, M::Shell};
  std::printf("%-14s %8s | %-18s | %-18s | %-18s\n", "scene", "tris", "explicit_edges F1/ms", "backface_bias F1/ms",
              "shell F1/ms");
  for (const std::string& d : dirs) {
    const std::string name = std::filesystem::path(d).filename().string();
    auto s = scene::load_scene(d + "/scene.json");
    auto ref = inkwell::gbuffer::read_line_image(d + "/freestyle.png");
    if (!s || !s->camera || !ref) {
      std::printf("%-14s cannot load: %s\n", name.c_str(), !s ? s.status().message().c_str() : "camera or reference");
      continue;
    }
    if (ref->width != 960 || ref->height != 540) {
      std::printf("%-14s skipped: reference is %dx%d, not 960x540\n", name.c_str(), ref->width, ref->height);
      continue;
    }
    const scene::RenderCamera cam = scene::resized(*s->camera, 960, 540);
    std::printf("%-14s %8zu |", name.c_str(), s->triangle_count());
    for (M m : methods) {
      gl::SilhouetteParams p;
      p.method = m;
      gl::SilhouetteResult r;
      std::vector<double> ms;
      bool ok = true;
      for (int i = 0; i < 6 && ok; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        ok = gl::render_silhouettes(**ctx, *s, cam, p, r).ok();
        const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (i > 0) ms.push_back(t);
      }
      inkwell::PlaneF ink = r.lines;
      for (size_t i = 0; i < ink.data.size() && ok; ++i) ink.data[i] = std::max(ink.data[i], r.creases.data[i]);
      inkwell::filters::LineScore sc;
      if (!ok || !inkwell::filters::score_lines(ink, *ref, sc).ok()) {
        std::printf(" %-18s |", "error");
        continue;
      }
      std::printf("  %.3f / %7.1f    |", sc.f1, median(ms));
    }
    std::printf("\n");
  }
  return 0;
}
