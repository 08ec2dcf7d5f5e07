// Fuzz target: the graph JSON parser, --set assignments, compile() and, for
// graphs that need no GL and no files, run() on a tiny synthetic G-buffer.
//
// Input: graph JSON text, optionally followed by a NUL byte and "node.key=value"
// lines (--set assignments applied before compiling).
// Properties beyond "no crash, no leak, no exception": every failure carries a
// message; a graph that compiles survives graph_to_json -> parse -> compile with
// the same JSON; a graph that runs yields every requested output with a plane
// of the G-buffer's size.
#include "fuzz_check.h"

#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>
#include <inkwell/gbuffer/gbuffer.h>

#include <cstdint>
#include <set>
#include <sstream>
#include <string>

namespace {

using namespace inkwell;
using namespace inkwell::compositor;

constexpr int kWidth = 16, kHeight = 12;

/// A 16x12 G-buffer with every semantic plane: a near square (object 1) in front
/// of a tilted far plane (object 2), a background corner, a known camera.
const gbuffer::GBuffer& synthetic_gbuffer() {
  static const gbuffer::GBuffer gb = [] {
    gbuffer::GBuffer g;
    g.width = kWidth;
    g.height = kHeight;
    PlaneF color(kWidth, kHeight, 4), normal(kWidth, kHeight, 3), depth(kWidth, kHeight, 1);
    PlaneF object(kWidth, kHeight, 1), material(kWidth, kHeight, 1);
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const bool near = x >= 5 && x < 11 && y >= 3 && y < 9;
        const bool background = x < 3 && y < 3;
        depth.at(x, y) = background ? 1e10f : near ? 3.0f : 6.0f + 0.1f * static_cast<float>(x);
        const float n[3] = {near ? 0.0f : 0.6f, 0.0f, near ? 1.0f : 0.8f};
        for (int c = 0; c < 3; ++c) normal.at(x, y, c) = background ? 0.0f : n[c];
        object.at(x, y) = background ? 0.0f : near ? 1.0f : 2.0f;
        material.at(x, y) = background ? 0.0f : (x < 8 ? 1.0f : 2.0f);
        const float a = background ? 0.0f : 1.0f;
        color.at(x, y, 0) = 0.8f * a;
        color.at(x, y, 1) = (near ? 0.2f : 0.5f) * a;
        color.at(x, y, 2) = 0.3f * a;
        color.at(x, y, 3) = a;
      }
    }
    g.planes[gbuffer::kColor] = std::move(color);
    g.planes[gbuffer::kNormal] = std::move(normal);
    g.planes[gbuffer::kDepth] = std::move(depth);
    g.planes[gbuffer::kObjectId] = std::move(object);
    g.planes[gbuffer::kMaterialId] = std::move(material);
    g.normal_space = gbuffer::NormalSpace::View;
    g.intrinsics = {16, 16, kWidth / 2.0, kHeight / 2.0};
    const Status s = gbuffer::finalize_gbuffer(g);
    FUZZ_CHECK(s.ok(), s.message());
    return g;
  }();
  return gb;
}

/// Node types run() may execute here: CPU only, no files, no meshes.
bool runs_on_cpu(const NodeDecl& n) {
  static const std::set<std::string> kCpu = {"gbuffer_input", "pass", "ink_lines", "over",
                                             "multiply",      "mix",  "cel_shade", "gooch_shade"};
  if (!kCpu.count(n.type)) return false;
  auto backend = n.params.find("backend");
  return backend == n.params.end() || backend->second == ParamValue{std::string("cpu")};
}

void check_failure(const Status& s, const char* what) {
  FUZZ_CHECK(!s.message().empty(), what);
  fuzz::note("error", s.message());
}

/// The same graph with every read_exr replaced by a gbuffer_input (so the sample
/// graphs run without files), or false when something in it needs GL or files.
bool cpu_variant(const Graph& g, Graph& out) {
  out = g;
  for (auto& n : out.nodes) {
    if (n.type == "read_exr") {
      n.type = "gbuffer_input";
      n.params.clear();
    }
    if (!runs_on_cpu(n)) return false;
  }
  return true;
}

void run_on_synthetic(const Graph& g) {
  auto plan = compile(g);
  if (!plan) {
    check_failure(plan.status(), "compile of the CPU variant failed without a message");
    return;
  }
  RunInputs inputs;
  for (const auto& step : plan->steps) {
    if (step.type->name == "gbuffer_input") inputs.gbuffers[step.params.text("name")] = &synthetic_gbuffer();
  }
  Trace trace;
  fuzz::note("run", std::to_string(plan->steps.size()) + " steps");
  auto results = run(*plan, inputs, &trace);
  if (!results) {
    check_failure(results.status(), "run failed without a message");
    return;
  }
  for (const auto& [name, src] : plan->outputs) {
    auto it = results->outputs.find(name);
    FUZZ_CHECK(it != results->outputs.end(), "requested output \"" + name + "\" missing from run()'s results");
    const Value& v = it->second;
    if (v.plane) {
      FUZZ_CHECK(v.plane->same_size(kWidth, kHeight), "output \"" + name + "\" is " +
                                                          std::to_string(v.plane->width) + "x" +
                                                          std::to_string(v.plane->height));
    }
  }
  fuzz::note("trace", trace.to_text());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string text = input.substr(0, nul);

  auto graph = parse_graph_json(text, "fuzz.json");
  if (!graph) {
    check_failure(graph.status(), "parse_graph_json failed without a message");
    return 0;
  }
  if (nul != std::string::npos) {
    std::stringstream sets(input.substr(nul + 1));
    std::string line;
    while (std::getline(sets, line)) {
      const Status s = apply_set(*graph, line);
      if (!s.ok()) check_failure(s, "apply_set failed without a message");
    }
  }

  auto plan = compile(*graph);
  if (!plan) {
    check_failure(plan.status(), "compile failed without a message");
  } else {
    fuzz::note("compile", "ok, " + std::to_string(plan->steps.size()) + " steps");
    // Round trip: what compiles serialises to JSON that parses and compiles again, unchanged.
    const std::string json = graph_to_json(*graph);
    auto again = parse_graph_json(json, "fuzz-roundtrip.json");
    FUZZ_CHECK(again.ok(), again.status().message() + "\n" + json);
    FUZZ_CHECK(graph_to_json(*again) == json, "graph_to_json is not a fixed point:\n" + json);
    auto plan2 = compile(*again);
    FUZZ_CHECK(plan2.ok(), plan2.status().message() + "\n" + json);
    // Culling: asking for one output plans a subset of the steps.
    auto one = compile(*graph, {plan->outputs.begin()->first});
    FUZZ_CHECK(one.ok() && one->steps.size() <= plan->steps.size(), "compile of one output failed");
  }

  Graph cpu;
  if (cpu_variant(*graph, cpu)) run_on_synthetic(cpu);
  return 0;
}
