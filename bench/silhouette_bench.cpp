// gl::render_silhouettes per public scene at 960x540: F1 against Blender Freestyle
// (filters::score_lines, ink_score.py's metric, 2 px) and the time of one call, median of 5
// after one warm-up (which builds the programs and targets), for each method side by side.
// Time = the whole call (CPU prepare incl. the edge census, draws, readback, plane split).
// Every method is scored on what it draws: lines + creases + materials (only explicit_edges and
// image_space draw creases and material boundaries). Columns: total, then the phases of SilhouetteTimings (medians each).
// Scenes: argv[1] or INKWELL_SHARED_DATA or the path compiled in, + "/scenes/<name>"; a scene
// whose reference is not 960x540 (suzanne_trio_1080p) is skipped: same geometry as suzanne_trio.
// Per scene also the price of explicit_edges' intersection curves: toon::find_intersections alone,
// its segments, triangle pairs tested and time (median of 5).
// Prints figures only; nothing is asserted (STYLE.md §7).
#include <inkwell/filters/line_score.h>
#include <inkwell/gbuffer/image_read.h>
#include <inkwell/gl/context.h>
#include <inkwell/gl/silhouette_pass.h>
#include <inkwell/scene/scene.h>
#include <inkwell/toon/intersections.h>

#include "bench_util.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <utility>
#include <string>
#include <vector>

namespace {

namespace gl = inkwell::gl;
namespace gbuffer = inkwell::gbuffer;
namespace scene = inkwell::scene;
using M = gl::SilhouetteMethod;

using inkwell::bench::median;

}  // namespace

int main(int argc, char** argv) {
  const std::string root = inkwell::bench::shared_data_root(argc > 1 ? argv[1] : nullptr) + "/scenes";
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
  const M methods[] = {M::SurfaceAngle, M::BackfaceBias, M::Shell, M::EdgeExpansion, M::ImageSpace, M::ExplicitEdges};
  std::printf("%-14s %-15s %8s %6s %6s %6s %9s %9s %9s %9s %9s\n", "scene", "method", "tris", "F1", "P", "R", "ms",
              "prep_ms", "draw_ms", "read_ms", "ink_ms");
  // Markdown table at the end (README and report): one row per scene, "F1 / ms" per method.
  std::vector<std::pair<std::string, std::vector<std::string>>> table;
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
    const gbuffer::Camera cam = gbuffer::resized(*s->camera, 960, 540);
    table.push_back({name, {}});
    for (M m : methods) {
      gl::SilhouetteParams p;
      p.method = m;
      gl::SilhouetteResult r;
      std::vector<double> ms, prep, draw, read, ink;
      bool ok = true;
      for (int i = 0; i < 6 && ok; ++i) {
        gl::SilhouetteTimings t;
        const auto t0 = inkwell::bench::Clock::now();
        ok = gl::render_silhouettes(**ctx, *s, cam, p, r, &t).ok();
        const double total = inkwell::bench::ms_since(t0);
        if (i == 0) continue;
        ms.push_back(total), prep.push_back(t.prepare_ms), draw.push_back(t.draw_ms);
        read.push_back(t.readback_ms), ink.push_back(t.ink_ms);
      }
      inkwell::PlaneF lines = r.lines;
      for (size_t i = 0; i < lines.data.size() && ok; ++i)
        lines.data[i] = std::max({lines.data[i], r.creases.data[i], r.materials.data[i]});
      inkwell::filters::LineScore sc;
      if (!ok || !inkwell::filters::score_lines(lines, *ref, sc).ok()) {
        std::printf("%-14s %-15s error\n", name.c_str(), gl::to_string(m));
        table.back().second.push_back("error");
        continue;
      }
      std::printf("%-14s %-15s %8zu %6.3f %6.3f %6.3f %9.1f %9.1f %9.1f %9.1f %9.1f\n", name.c_str(), gl::to_string(m),
                  s->triangle_count(), sc.f1, sc.precision, sc.recall, median(ms), median(prep), median(draw),
                  median(read), median(ink));
      char cell[64];
      std::snprintf(cell, sizeof(cell), "%.3f / %.1f ms", sc.f1, median(ms));
      table.back().second.push_back(cell);
    }
    std::vector<double> xms;
    inkwell::toon::Intersections x;
    for (int i = 0; i < 5; ++i) {
      const auto t0 = inkwell::bench::Clock::now();
      if (!inkwell::toon::find_intersections(*s, x).ok()) break;
      xms.push_back(inkwell::bench::ms_since(t0));
    }
    if (!xms.empty())
      std::printf("%-14s %-15s %8zu segments, %zu triangle pairs tested, %.2f ms\n", name.c_str(), "intersections",
                  x.segments.size(), x.pairs_tested, median(xms));
  }
  std::printf("\n| scene |");
  for (M m : methods) std::printf(" %s |", gl::to_string(m));
  std::printf("\n|---|");
  for (size_t i = 0; i < std::size(methods); ++i) std::printf("---|");
  std::printf("\n");
  for (const auto& [name, cells] : table) {
    std::printf("| %s |", name.c_str());
    for (const std::string& c : cells) std::printf(" %s |", c.c_str());
    std::printf("\n");
  }
  return 0;
}
