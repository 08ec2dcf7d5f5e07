// `inkwell sweep`: flag parsing over compositor::run_sweep (one library call).
#include "exit_codes.h"

#include <inkwell/compositor/sweep.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

namespace inkwell::cli {
namespace {

struct SweepFlags {
  compositor::SweepRequest req;
  std::vector<std::string> vary;
  float tolerance = 2;
  int max_width = 4096;
};

int fail(const Status& s) {
  std::fprintf(stderr, "inkwell: %s\n", s.message().c_str());
  return exit_code(s);
}

int run(SweepFlags& f) {
  compositor::SweepRequest& r = f.req;
  for (const auto& text : f.vary) {
    auto axis = compositor::parse_vary(text);
    if (!axis) return fail(axis.status());
    r.axes.push_back(std::move(*axis));
  }
  if (r.metrics.empty()) r.metrics = std::filesystem::path(r.sheet).replace_extension(".csv").string();
  r.score.tolerance_px = f.tolerance;
  r.sheet_params.max_width_px = f.max_width;
  compositor::SweepStats stats;
  auto rows = compositor::run_sweep(r, nullptr, &stats);
  if (!rows) return fail(rows.status());
  std::printf("swept %zu combinations (G-buffer read %zu time%s, %.0f ms)\n", rows->size(), stats.gbuffer_reads,
              stats.gbuffer_reads == 1 ? "" : "s", stats.prepare_ms);
  std::printf("wrote sheet %s (%dx%d, %d columns)\n", r.sheet.c_str(), stats.sheet.width, stats.sheet.height,
              stats.sheet.columns);
  std::printf("wrote metrics %s\n", r.metrics.c_str());
  return kExitOk;
}

}  // namespace

/// Register `inkwell sweep` on `app`; `sub` gets the subcommand, the returned function runs it.
std::function<int()> add_sweep_command(CLI::App& app, CLI::App*& sub) {
  auto f = std::make_shared<SweepFlags>();
  compositor::SweepRequest& r = f->req;
  sub = app.add_subcommand("sweep", "render every combination of --vary values onto a labelled contact sheet");
  sub->add_option("input", r.base.input, "G-buffer EXR")->required();
  sub->add_option("--vary", f->vary, "node.param=v1,v2,... or node.param=a:b:n (n values from a to b); repeatable, "
                                     "the combinations are the cartesian product")->required();
  sub->add_option("-o,--out", r.sheet, "contact sheet: .png .tif .tiff .exr")->required();
  sub->add_option("--metrics", r.metrics, "metrics table .csv or .json (default: the sheet's path with .csv)");
  sub->add_option("--ref", r.reference, "reference line drawing (e.g. freestyle.png): adds f1, precision, recall");
  sub->add_option("--ref-channel", r.reference_channel, "channel(s) of the reference (default: alpha, else luminance)");
  sub->add_option("--score-output", r.score_output, "graph output scored against --ref (default: --output when it "
                                                    "is a mask, else ink)");
  sub->add_option("--tol", f->tolerance, "line match tolerance for --ref, pixels (default 2)");
  sub->add_option("--output", r.base.output_name, "which graph output goes on the sheet (default: image)");
  sub->add_option("--graph", r.base.graph_file, "graph JSON (default: read -> ink -> over the beauty)");
  sub->add_option("--camera", r.base.camera, "camera.json: brings world-space normals into view space");
  sub->add_option("--preset", r.base.preset, "pass-name preset: blender, arnold, renderman, vray, redshift, karma, nuke, generic (default: auto, plane by plane)");
  sub->add_option("--layer", r.base.layer, "view layer to read (`inkwell info` lists them)");
  sub->add_option("--ch", r.base.channels, "channel override, oiiotool style (repeatable)");
  sub->add_option("--set", r.base.sets, "node.param=value applied to every combination (repeatable)");
  sub->add_option("--max-width", f->max_width, "widest sheet in pixels before tiles are scaled down (default 4096)");
  return [f]() { return run(*f); };
}

}  // namespace inkwell::cli
