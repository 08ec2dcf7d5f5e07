// gl::render_toon time per step (upload / draw / readback / decode) for cel and Gooch shading on
// the sample trio (samples/scenes/trio.json, in the repository) at 960x540: best of 5 after a
// warm-up that builds the programs. Prints figures only; nothing is asserted (STYLE.md §7).
#include <inkwell/gl/toon_pass.h>

#include "bench_sample.h"

#include <cstdio>
#include <string>

namespace gl = inkwell::gl;
namespace scene = inkwell::scene;

int main() {
  inkwell::bench::Sample sample;
  if (!inkwell::bench::load_sample("trio.json", sample)) return 1;
  const scene::Scene& s = sample.scene;
  gl::Context& ctx = *sample.ctx;
  const inkwell::gbuffer::Camera cam = inkwell::gbuffer::resized(*s.camera, 960, 540);
  std::printf("renderer: %s; scene %s at 960x540\n", ctx.renderer().c_str(), sample.file.c_str());
  std::printf("%-6s %9s %9s %9s %11s %9s %9s\n", "shade", "triangles", "upload_ms", "draw_ms", "readback_ms",
              "decode_ms", "total_ms");
  for (gl::ToonShading sh : {gl::ToonShading::Cel, gl::ToonShading::Gooch}) {
    gl::ToonPassParams p;
    p.shading = sh;
    p.gooch.highlight = true;
    gl::ToonResult r;
    gl::ToonPassTimings t, best;
    double best_total = 1e300;
    for (int i = 0; i <= 5; ++i) {  // run 0 is the warm-up
      const inkwell::Status st = gl::render_toon(ctx, s, cam, p, r, &t);
      if (!st.ok()) {
        std::fprintf(stderr, "render_toon: %s\n", st.message().c_str());
        return 1;
      }
      const double total = t.upload_ms + t.draw_ms + t.readback_ms + t.decode_ms;
      if (i > 0 && total < best_total) {
        best_total = total;
        best = t;
      }
    }
    std::printf("%-6s %9zu %9.2f %9.2f %11.2f %9.2f %9.2f\n", gl::to_string(sh), best.triangles, best.upload_ms,
                best.draw_ms, best.readback_ms, best.decode_ms, best_total);
  }
  return 0;
}
