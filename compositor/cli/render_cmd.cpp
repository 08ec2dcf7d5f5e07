// `inkwell render`: flag parsing over compositor::render_file (one library call).
#include "exit_codes.h"

#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>
#include <inkwell/compositor/render.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>
#include <memory>

namespace inkwell::cli {
namespace {

struct RenderFlags {
  compositor::RenderRequest req;
  std::string graph;                // --graph: a graph with a render_toon node; the output is its image
  std::vector<std::string> sets;    // --set node.key=value (with --graph)
  std::string size;
  std::string format = "float32";
  bool trace = false;
};

int fail(const Status& s) {
  std::fprintf(stderr, "inkwell: %s\n", s.message().c_str());
  return exit_code(s);
}

// `render SCENE --graph g.json -o out.png`: the scene goes to the graph's render_toon node and
// the graph's "image" is written (compositor::composite_file, the same call as composite).
int run_graph(RenderFlags& f) {
  const compositor::RenderRequest& r = f.req;
  if (!f.size.empty() || f.format != "float32") {
    return fail(Status::usage_error("render --graph: --size and --format belong to the G-buffer output; set the "
                                    "render_toon node's width/height with --set"));
  }
  compositor::CompositeRequest c;
  c.input = r.scene;
  c.graph_file = f.graph;
  c.output = r.output;
  c.camera = r.camera;
  c.sets = f.sets;
  compositor::Trace t;
  const Status s = compositor::composite_file(c, f.trace ? &t : nullptr);
  if (f.trace) std::fputs(t.to_text().c_str(), stderr);
  if (!s.ok()) return fail(s);
  std::printf("wrote %s\n", r.output.c_str());
  return kExitOk;
}

// `render GRAPH.json -o out.png`: a graph whose scene nodes name their own files (e.g.
// samples/fur_bunny.json: fur, toon shading and inks in one image); -o gets its "image".
int run_graph_file(RenderFlags& f) {
  if (!f.graph.empty())
    return fail(Status::usage_error("render: " + f.req.scene + " is a graph already; drop --graph " + f.graph));
  f.graph = f.req.scene;
  f.req.scene.clear();
  return run_graph(f);
}

int run(RenderFlags& f) {
  if (compositor::is_graph_file(f.req.scene)) return run_graph_file(f);
  if (!f.graph.empty()) return run_graph(f);
  if (!f.sets.empty()) {
    return fail(Status::usage_error("render: --set " + f.sets.front() + " needs --graph (a G-buffer render has no "
                                    "nodes to set)"));
  }
  compositor::RenderRequest& r = f.req;
  if (!f.size.empty()) {
    auto wh = compositor::parse_size(f.size);
    if (!wh) return fail(wh.status());
    r.width = wh->first;
    r.height = wh->second;
  }
  if (!filters::parse_gbuffer_format(f.format, r.format)) {
    return fail(Status::usage_error("--format " + f.format + ": expected float32, rgba16 or rgba8"));
  }
  compositor::RenderReport rep;
  const Status s = compositor::render_file(r, &rep);
  if (f.trace && (s.ok() || rep.width > 0)) std::fputs(rep.to_text().c_str(), stderr);
  if (!s.ok()) return fail(s);
  std::printf("wrote %s (%dx%d, %s, %zu triangles)\n", r.output.c_str(), rep.width, rep.height, f.format.c_str(),
              rep.triangles);
  std::printf("wrote camera %s\n", rep.camera_output.c_str());
  return kExitOk;
}

}  // namespace

/// Register `inkwell render` on `app`; `sub` gets the subcommand, the returned function runs it.
std::function<int()> add_render_command(CLI::App& app, CLI::App*& sub) {
  auto f = std::make_shared<RenderFlags>();
  compositor::RenderRequest& r = f->req;
  sub = app.add_subcommand("render", "rasterise a scene or mesh into a G-buffer EXR (Blender's layout) and a "
                                     "camera.json, on the GPU (OpenGL)");
  sub->add_option("scene", r.scene, "scene JSON (inkwell or Blender export), mesh (.obj .ply .off .stl), or a graph "
                                    "JSON whose scene nodes name their files (then -o gets its image)")->required();
  sub->add_option("-o,--out", r.output, "G-buffer EXR; the camera goes to the same path with .camera.json")->required();
  sub->add_option("--camera", r.camera, "camera.json (Blender's keys) overriding the scene's camera; a mesh without "
                                        "one gets a default look-at framing it");
  sub->add_option("--size", f->size, "output size WxH, e.g. 1920x1080 (default: the camera's; 960x540 for the "
                                     "default camera)");
  sub->add_option("--format", f->format, "render target: float32 (exact), rgba16 or rgba8 (normal in RGB, log "
                                         "depth in alpha, decoded back; default float32)");
  sub->add_option("--graph", f->graph, "a graph with a render_toon node (samples/graphs/toon_scene.json): the scene "
                                       "goes to that node and -o gets the graph's image (.png .tif .exr)");
  sub->add_option("--set", f->sets, "node.param=value for --graph (repeatable), e.g. toon.tones=3");
  sub->add_flag("--trace", f->trace, "print the timings, the renderer and the notes (stderr)");
  return [f]() { return run(*f); };
}

}  // namespace inkwell::cli
