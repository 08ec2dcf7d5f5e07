// A sample scene of the repository (samples/scenes/, with its camera) and an offscreen context
// to draw it on, for the GL benches that need no ../shared data.
#pragma once

#include <inkwell/gl/context.h>
#include <inkwell/scene/scene.h>

#include <cstdio>
#include <memory>
#include <string>

#ifndef INKWELL_BENCH_SOURCE_DIR
#define INKWELL_BENCH_SOURCE_DIR "."
#endif

namespace inkwell::bench {

struct Sample {
  std::string file;
  scene::Scene scene;  // has a camera
  std::unique_ptr<gl::Context> ctx;
};

/// samples/scenes/<name> and an offscreen context; false (with the reason on stderr) when either fails.
inline bool load_sample(const std::string& name, Sample& out) {
  out.file = std::string(INKWELL_BENCH_SOURCE_DIR) + "/samples/scenes/" + name;
  auto s = scene::load_scene(out.file);
  if (!s || !s->camera) {
    std::fprintf(stderr, "cannot load %s: %s\n", out.file.c_str(), s ? "no camera" : s.status().message().c_str());
    return false;
  }
  auto ctx = gl::create_offscreen_context();
  if (!ctx) {
    std::fprintf(stderr, "%s\n", ctx.status().message().c_str());
    return false;
  }
  out.scene = std::move(*s);
  out.ctx = std::move(*ctx);
  return true;
}

}  // namespace inkwell::bench
