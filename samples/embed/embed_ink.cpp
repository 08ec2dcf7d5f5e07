// embed_ink: how a renderer uses inkwell without files. It fills a G-buffer from
// its own memory (here: a sphere in front of a wall, computed analytically), runs
// a graph with a gbuffer_input node, and reads the ink coverage back.
// Only inkwell's public headers are used: no OpenCV or OIIO type appears.
//
// Prints: "embed_ink: WxH, ink pixels N (silhouette S, crease C)" and exits 0,
// or exits 1 with the error.
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>

#include <cmath>
#include <cstdio>

using namespace inkwell;

namespace {

/// A unit sphere at distance 4 seen by a pinhole camera, in front of a wall at depth 8.
gbuffer::GBuffer render_sphere(int w, int h) {
  gbuffer::GBuffer gb;
  gb.width = w;
  gb.height = h;
  PlaneF color(w, h, 4), normal(w, h, 3), depth(w, h, 1);
  const double f = 1.2 * w;  // focal length in pixels
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Ray through the pixel centre, camera looking down -z.
      const double dx = (x + 0.5 - w / 2.0) / f, dy = -(y + 0.5 - h / 2.0) / f;
      const double len = std::sqrt(dx * dx + dy * dy + 1);
      const double rx = dx / len, ry = dy / len, rz = -1 / len;
      // Sphere centre (0, 0, -4), radius 1: solve |t r - c|^2 = 1.
      const double b = rz * -4.0, c = 16.0 - 1.0, disc = b * b - c;
      float* col = &color.at(x, y);
      if (disc >= 0) {
        const double t = b - std::sqrt(disc);
        const double px = t * rx, py = t * ry, pz = t * rz;
        normal.at(x, y, 0) = static_cast<float>(px);
        normal.at(x, y, 1) = static_cast<float>(py);
        normal.at(x, y, 2) = static_cast<float>(pz + 4.0);
        depth.at(x, y) = static_cast<float>(-pz);
        col[0] = 0.8f, col[1] = 0.3f, col[2] = 0.2f, col[3] = 1.0f;
      } else {
        normal.at(x, y, 2) = 1.0f;  // the wall faces the camera
        depth.at(x, y) = 8.0f;
        col[0] = col[1] = col[2] = 0.5f, col[3] = 1.0f;
      }
    }
  }
  gb.planes[gbuffer::kColor] = std::move(color);
  gb.planes[gbuffer::kNormal] = std::move(normal);
  gb.planes[gbuffer::kDepth] = std::move(depth);
  return gb;
}

}  // namespace

int main() {
  gbuffer::GBuffer gb = render_sphere(160, 120);
  if (Status s = gbuffer::finalize_gbuffer(gb); !s.ok()) {
    std::fprintf(stderr, "embed_ink: %s\n", s.message().c_str());
    return 1;
  }

  compositor::Graph g;
  g.source = "embed_ink";
  g.nodes.push_back({"in", "gbuffer_input", {{"name", std::string("frame")}}, {}});
  g.nodes.push_back({"ink", "ink_lines", {{"crease_deg", 45.0}}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.outputs["ink"] = {"ink", "coverage"};
  g.outputs["silhouette"] = {"ink", "silhouette"};
  g.outputs["crease"] = {"ink", "crease"};

  auto plan = compositor::compile(g);
  if (!plan) {
    std::fprintf(stderr, "embed_ink: %s\n", plan.status().message().c_str());
    return 1;
  }
  compositor::RunInputs inputs;
  inputs.gbuffers["frame"] = &gb;
  auto results = compositor::run(*plan, inputs);
  if (!results) {
    std::fprintf(stderr, "embed_ink: %s\n", results.status().message().c_str());
    return 1;
  }
  auto count = [&](const char* name) {
    size_t n = 0;
    for (float v : results->outputs.at(name).plane->data) n += v > 0.5f;
    return n;
  };
  std::printf("embed_ink: %dx%d, ink pixels %zu (silhouette %zu, crease %zu)\n", gb.width, gb.height, count("ink"),
              count("silhouette"), count("crease"));
  return count("silhouette") > 0 ? 0 : 1;
}
