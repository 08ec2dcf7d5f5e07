// Small G-buffers and graphs shared by the compositor tests.
#pragma once

#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>

namespace inkwell::test {

/// A w x h G-buffer: a square of depth 2 (normal +z) on a background wall at depth 4,
/// whose right half is tilted 90 degrees (normal +x): one silhouette, one crease.
inline gbuffer::GBuffer square_gbuffer(int w = 32, int h = 24) {
  gbuffer::GBuffer gb;
  gb.width = w;
  gb.height = h;
  PlaneF color(w, h, 4, 0.5f), normal(w, h, 3), depth(w, h, 1, 4.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      normal.at(x, y, x < w / 2 ? 2 : 0) = 1.0f;
      if (x >= w / 4 && x < 3 * w / 4 && y >= h / 4 && y < 3 * h / 4) {
        depth.at(x, y) = 2.0f;
        normal.at(x, y, 0) = 0, normal.at(x, y, 1) = 0, normal.at(x, y, 2) = 1.0f;
      }
    }
  }
  gb.planes[gbuffer::kColor] = color;
  gb.planes[gbuffer::kNormal] = normal;
  gb.planes[gbuffer::kDepth] = depth;
  INKWELL_CHECK(gbuffer::finalize_gbuffer(gb).ok(), "square_gbuffer");
  return gb;
}

/// in (gbuffer_input "frame") -> ink -> over pass(color).
inline compositor::Graph memory_graph() {
  compositor::Graph g;
  g.source = "test.json";
  g.nodes.push_back({"in", "gbuffer_input", {{"name", std::string("frame")}}, {}});
  g.nodes.push_back({"beauty", "pass", {}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.nodes.push_back({"ink", "ink_lines", {}, {{"gbuffer", {"in", "gbuffer"}}}});
  g.nodes.push_back({"comp", "over", {}, {{"fg", {"ink", "image"}}, {"bg", {"beauty", "image"}}}});
  g.outputs["image"] = {"comp", "image"};
  g.outputs["ink"] = {"ink", "coverage"};
  g.outputs["beauty"] = {"beauty", "image"};
  return g;
}

}  // namespace inkwell::test
