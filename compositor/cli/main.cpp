// inkwell: the command-line skin over the compositor library. Each verb is one
// library call (composite_file, info_text, decode_all); this file only parses
// flags, maps Status kinds to exit codes and prints one-line errors.
#include "exit_codes.h"
#include "frame_runner.h"

#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/allocator.h>
#include <inkwell/compositor/frames.h>
#include <inkwell/compositor/node_type.h>
#include <inkwell/gbuffer/exr_io.h>

#include <CLI/CLI.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>

namespace inkwell::cli {
std::function<int()> add_sweep_command(CLI::App& app, CLI::App*& sub);  // sweep_cmd.cpp
std::function<int()> add_render_command(CLI::App& app, CLI::App*& sub);  // render_cmd.cpp
}  // namespace inkwell::cli

namespace {

using namespace inkwell;

const char* kExamples = R"(Examples:
  inkwell composite shot.exr -o inked.png
  inkwell composite shot.exr --camera camera.json -o lines.png --output ink
  inkwell composite shot.exr -o out.exr --set ink.crease_deg=45 --set ink.kernel=sobel5 --trace
  inkwell composite shot.exr -o out.png --ch normal=ViewLayer.Normal --ch depth=ViewLayer.Depth.Z
  inkwell composite shot.####.exr --frames 1-100 -o out.####.png
  inkwell composite shot.exr -o out.png --graph my_graph.json
  inkwell composite shot.exr --camera camera.json -o out.png --backend gl --trace
  inkwell sweep shot.exr --vary ink.crease_deg=30,45,60 -o sheet.png --ref freestyle.png --output ink
  inkwell info shot.exr
  inkwell nodes

Exit codes: 0 ok, 2 usage, 3 bad input, 4 internal error.)";

int fail(const Status& s) {
  std::fprintf(stderr, "inkwell: %s\n", s.message().c_str());
  return cli::exit_code(s);
}

int cmd_composite(const compositor::CompositeRequest& req, const std::string& frames, const std::string& shard,
                  const cli::FrameRunOptions& run, bool trace) {
  if (!frames.empty() || compositor::has_frame_pattern(req.input)) {
    if (frames.empty()) return fail(Status::usage_error(req.input + ": has a frame pattern; give --frames A-B"));
    if (!compositor::has_frame_pattern(req.input) || !compositor::has_frame_pattern(req.output)) {
      return fail(Status::usage_error("--frames needs a pattern (#### or %04d) in both IN and -o OUT"));
    }
    auto list = compositor::parse_frame_list(frames);
    if (!list) return fail(list.status());
    if (Status paths = compositor::check_frame_paths(req.input, req.output, *list); !paths.ok()) return fail(paths);
    std::vector<int> mine = *list;
    if (!shard.empty()) {
      int k = 0, n = 0;
      if (Status s = compositor::parse_shard(shard, k, n); !s.ok()) return fail(s);
      mine = compositor::shard_frames(*list, k, n);
    }
    cli::FrameRunCounts counts;
    Status s = cli::run_frames(req, mine, run, &counts);
    if (!s.ok()) return fail(s);
    std::printf("wrote %zu frames%s: %s\n", counts.written,
                counts.skipped ? (" (" + std::to_string(counts.skipped) + " skipped: already written)").c_str() : "",
                req.output.c_str());
    return cli::kExitOk;
  }
  if (!shard.empty() || run.skip_existing || !run.log_path.empty())
    return fail(Status::usage_error("--shard, --skip-existing and --frame-log need --frames"));
  compositor::Trace t;
  Status s = compositor::composite_file(req, &t);
  if (trace) {
    std::fputs(t.to_text().c_str(), stderr);
  } else {
    for (const std::string& w : t.warnings()) std::fprintf(stderr, "inkwell: %s\n", w.c_str());
  }
  if (!s.ok()) return fail(s);
  std::printf("wrote %s\n", req.output.c_str());
  return cli::kExitOk;
}

int cmd_info(const std::string& path, const std::string& preset, const std::vector<std::string>& ch,
             const std::string& camera, const std::string& layer, bool decode) {
  auto text = compositor::info_text(path, preset, ch, camera, layer);
  if (!text) return fail(text.status());
  std::fputs(text->c_str(), stdout);
  if (decode) {
    auto n = gbuffer::decode_all(path);
    if (!n) return fail(n.status());
    std::printf("decoded: %llu values\n", static_cast<unsigned long long>(*n));
  }
  return cli::kExitOk;
}

int cmd_nodes() {
  for (const auto& name : compositor::node_type_names()) {
    const auto* t = compositor::find_node_type(name);
    std::printf("%s: %s\n", t->name.c_str(), t->doc.c_str());
    for (const auto& p : t->inputs) std::printf("  in  %-16s %-8s %s\n", p.name.c_str(), to_string(p.type), p.doc.c_str());
    for (const auto& p : t->outputs) std::printf("  out %-16s %-8s %s\n", p.name.c_str(), to_string(p.type), p.doc.c_str());
    for (const auto& p : t->params) {
      std::printf("  %-20s = %-10s %s\n", p.key.c_str(), compositor::format_param(p.default_value).c_str(),
                  p.doc.c_str());
    }
  }
  return cli::kExitOk;
}

int real_main(int argc, char** argv) {
  CLI::App app{"inkwell: ink lines and NPR compositing on renderer G-buffers"};
  app.footer(kExamples);
  app.require_subcommand(1);

  compositor::CompositeRequest req;
  std::string frames, shard;
  cli::FrameRunOptions run;
  bool trace = false;
  auto* comp = app.add_subcommand("composite", "G-buffer EXR in, inked image out");
  comp->add_option("input", req.input, "G-buffer EXR (a frame pattern like shot.####.exr with --frames)")->required();
  comp->add_option("-o,--out", req.output, "output image: .png .tif .tiff .exr")->required();
  comp->add_option("--graph", req.graph_file, "graph JSON (default: read -> ink -> over the beauty)");
  comp->add_option("--output", req.output_name, "which graph output to write: a name, \"a,b\" or \"all\" (EXR "
                                                "layers); default graph: image, ink, ink.silhouette, "
                                                "ink.border, ink.crease, ink.material, ink.object, beauty");
  comp->add_option("--preset", req.preset, "pass-name preset: blender, arnold, renderman, vray, redshift, karma, nuke, generic (default: auto, plane by plane)");
  comp->add_option("--layer", req.layer, "view layer to read (`inkwell info` lists them; default: the one with "
                                         "the most planes)");
  comp->add_option("--ch", req.channels, "channel override, oiiotool style: normal=Layer.N, depth=Z (repeatable)");
  comp->add_option("--camera", req.camera, "camera.json: brings world-space normals into view space");
  comp->add_option("--set", req.sets, "node.param=value (repeatable), e.g. ink.crease_deg=45");
  comp->add_option("--frames", frames, "frame list for a pattern input: 1-100, 1,5,9-12");
  comp->add_option("--shard", shard, "K/N: only the K-th of N contiguous chunks of --frames (a farm's array task)");
  comp->add_flag("--skip-existing", run.skip_existing,
                 "with --frames: skip frames whose output exists (outputs are written whole, then renamed)");
  comp->add_option("--frame-log", run.log_path,
                   "with --frames: append one JSON line per frame (frame, input, output, status, seconds, error)");
  comp->add_option("--bits", req.bit_depth, "8 or 16 (PNG/TIFF), 16 or 32 (EXR); default 8 / 16");
  comp->add_option("--png-compression", req.png_compression,
                   "PNG: zlib level 0..9; default 1, the fastest (6, OIIO's default, is ~10 % smaller and slower)");
  comp->add_option("--backend", req.backend, "ink backend of every ink_lines node: cpu (default) or gl (GLSL on an "
                                             "offscreen OpenGL context, same lines)")
      ->check(CLI::IsMember({"cpu", "gl"}));
  comp->add_option("--ocio", req.color.config, "OpenColorIO config for --display/--view/--colorspace (default: $OCIO)");
  comp->add_option("--display", req.color.display, "PNG/TIFF: the config's display to show the image on (with --view)");
  comp->add_option("--view", req.color.view, "PNG/TIFF: the display's view (default: the display's default view)");
  comp->add_option("--colorspace", req.color.colorspace, "PNG/TIFF: encode into this colour space of the config "
                                                         "instead (default without either: sRGB)");
  comp->add_option("--working", req.color.working, "colour space the beauty is in (default: the config's "
                                                   "scene_linear role)");
  comp->add_flag("--trace", trace, "print each node that ran, its time and memory (stderr)");

  std::string info_path, info_preset, info_camera, info_layer;
  std::vector<std::string> info_ch;
  bool decode = false;
  auto* info = app.add_subcommand("info", "channels, preset, mapping and what each node needs");
  info->add_option("input", info_path, "EXR file")->required();
  info->add_option("--preset", info_preset, "pass-name preset (default: auto)");
  info->add_option("--ch", info_ch, "channel override (repeatable)");
  info->add_option("--layer", info_layer, "view layer to map");
  info->add_option("--camera", info_camera, "camera.json to check");
  info->add_flag("--decode", decode, "also decode every pixel of every channel (a full read check)");

  auto* nodes = app.add_subcommand("nodes", "list node types, ports and parameters");

  CLI::App* sweep = nullptr;
  const std::function<int()> run_sweep = cli::add_sweep_command(app, sweep);
  CLI::App* render = nullptr;
  const std::function<int()> run_render = cli::add_render_command(app, render);

  // CLI11 answers an unknown first word with "A subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == word;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) return fail(Status::usage_error("unknown command \"" + word + "\" (commands: " + names + ")"));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return cli::kExitUsage;
  }
  run.trace = trace;
  if (comp->parsed()) return cmd_composite(req, frames, shard, run, trace);
  if (info->parsed()) return cmd_info(info_path, info_preset, info_ch, info_camera, info_layer, decode);
  if (nodes->parsed()) return cmd_nodes();
  if (sweep->parsed()) return run_sweep();
  if (render->parsed()) return run_render();
  return cli::kExitUsage;
}

}  // namespace

// A report to stdout that did not arrive (`inkwell nodes > /dev/full`) is a failed command.
int checked_stdout(int code) {
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return code;
  std::fprintf(stderr, "inkwell: writing to standard output failed: %s\n", std::strerror(errno));
  return code == inkwell::cli::kExitOk ? inkwell::cli::kExitInput : code;
}

int main(int argc, char** argv) {
  inkwell::compositor::keep_large_buffers_in_heap();  // 1440p+ planes: no fresh pages per plane
  // Past a file size limit (ulimit -f) a write fails with EFBIG, which the writers report with
  // the file's name, instead of the process dying of SIGXFSZ without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return checked_stdout(real_main(argc, argv));
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "inkwell: out of memory\n");
    return inkwell::cli::kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "inkwell: internal error: %s\n", e.what());
    return inkwell::cli::kExitInternal;
  }
}
