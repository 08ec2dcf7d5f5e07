// Graph fuzz: random graphs from the node registry (random node types, params valid, out of range,
// of the wrong type or unknown, connections valid, dangling, self-loops, cycles, type mismatches,
// missing nodes and ports, outputs good and bad). Each graph must either be rejected, by
// compile() or run(), with a message that names a node, port, param or output, or evaluate on a
// 17x9 G-buffer holding background, NaN and Inf pixels (in memory through gbuffer_input, and
// from an EXR file through read_exr) with every float of every output finite and every mask in
// [0, 1]. Scene nodes (NodeType::scene_source: render_gbuffer, render_toon ...) render a tiny cube, in one
// graph of 6. Fixed seed; INKWELL_GRAPH_FUZZ_SEED / _COUNT / _START / _VERBOSE change it.
// Prints the seed, how many graphs were generated, rejected (by reason) and evaluated.
#include <gtest/gtest.h>
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>
#include <inkwell/compositor/node_type.h>
#include <inkwell/gbuffer/exr_io.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <inkwell/test/hard_gbuffer.h>
#include <inkwell/test/scratch_dir.h>

namespace inkwell::stability {
namespace {

using namespace compositor;

constexpr double kInfD = std::numeric_limits<double>::infinity();
constexpr double kNaND = std::numeric_limits<double>::quiet_NaN();

/// SplitMix64 (no std:: distribution: their output is implementation-defined), so a seed gives the
/// same graphs on every platform.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  bool chance(double p) { return uniform() < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(below(static_cast<int>(v.size())))];
  }
};

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

/// Files and inputs the graphs may name.
struct Fixture {
  std::string exr, obj, camera, missing;
  gbuffer::GBuffer gb;  // finalized, for gbuffer_input "frame"
};

/// The 17x9 hard G-buffer (<inkwell/test/hard_gbuffer.h>) with a deterministic beauty, as a
/// renderer might write it (the in-memory one is finalized, as the reader does).
gbuffer::GBuffer hard_planes() {
  const int w = 17, h = 9;
  PlaneF color(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float a = float((x * 7 + y * 3) % 11) / 10.f;
      for (int c = 0; c < 3; ++c) color.at(x, y, c) = a * float((x + c * 5 + y) % 7) / 6.f;
      color.at(x, y, 3) = a;
    }
  return test::hard_wall_gbuffer(std::move(color));
}

void make_fixture(const test::ScratchDir& dir, Fixture& f) {
  gbuffer::GBuffer raw = hard_planes();
  PlaneF n4(raw.width, raw.height, 4, 1.f);
  const PlaneF& n3 = raw.planes[gbuffer::kNormal];
  for (size_t i = 0; i < n3.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) n4.data[i * 4 + k] = n3.data[i * 3 + k];
  gbuffer::WriteParams wp;
  wp.type = gbuffer::SampleType::Float;
  f.exr = dir.file("hard.exr");
  const Status st = gbuffer::write_exr_layers(f.exr,
                                              {{"image", &raw.planes[gbuffer::kColor]},
                                               {"N", &n4},
                                               {"Z", &raw.planes[gbuffer::kDepth]},
                                               {"ID", &raw.planes[gbuffer::kObjectId]}},
                                              wp);
  ASSERT_TRUE(st.ok()) << st.message();
  f.gb = raw;
  ASSERT_TRUE(gbuffer::finalize_gbuffer(f.gb).ok());
  // A cube 2 units wide centred 5 units down -Z (seen by the identity camera and the default look-at).
  std::string obj = "o cube\nusemtl m\n";
  for (int i = 0; i < 8; ++i)
    obj += "v " + std::to_string(i & 1 ? 1 : -1) + " " + std::to_string(i & 2 ? 1 : -1) + " " +
           std::to_string(i & 4 ? -4 : -6) + "\n";
  const int q[6][4] = {{1, 5, 7, 3}, {2, 4, 8, 6}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 3, 4, 2}, {5, 6, 8, 7}};
  for (const auto& fq : q)
    obj += "f " + std::to_string(fq[0]) + " " + std::to_string(fq[1]) + " " + std::to_string(fq[2]) + " " +
           std::to_string(fq[3]) + "\n";
  f.obj = dir.write("cube.obj", obj);
  f.camera =
      dir.write("camera.json",
                "{\"resolution\": [17, 9], \"intrinsics_px\": {\"fx\": 12, \"fy\": 12, \"cx\": 8.5, \"cy\": 4.5},"
                " \"camera_to_world\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],"
                " \"view_matrix\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],"
                " \"clip_start\": 0.1, \"clip_end\": 100}\n");
  f.missing = dir.file("no-such-file.exr");
}

bool is_scene_node(const std::string& type) {
  const compositor::NodeType* t = compositor::find_node_type(type);
  return t && t->scene_source;
}

/// One random graph. `m` is its mutation rate: 0 gives a graph every part of which is valid
/// (it may still fail at run time: files, sizes), larger rates corrupt params and wiring.
class Generator {
 public:
  Generator(Rng& rng, const Fixture& fx, bool scene_nodes) : m_rng(rng), m_fx(fx), m_scene(scene_nodes) {
    // Params and wiring are corrupted apart: compile() checks every node's params before any
    // connection, so a graph with both reports only the former. 40 % of graphs are clean.
    const double rates[] = {0.03, 0.1, 0.3};
    const int mode = m_rng.below(20);
    if (mode >= 8 && mode < 12) m_param_rate = rates[m_rng.below(3)];
    if (mode >= 12 && mode < 17) m_wire_rate = rates[m_rng.below(3)];
    if (mode >= 17) m_param_rate = m_wire_rate = rates[m_rng.below(3)];
    for (const auto& name : node_type_names())
      if (m_scene || !is_scene_node(name)) m_types.push_back(name);
  }

  Graph make() {
    Graph g;
    g.source = "fuzz.json";
    const int n = 1 + m_rng.below(7);
    std::vector<std::string> types;
    for (int i = 0; i < n; ++i) {
      NodeDecl d;
      d.name = "nd" + std::to_string(i);
      d.type = pick_type(types);
      types.push_back(d.type);
      g.nodes.push_back(d);
    }
    for (int i = 0; i < n; ++i) {
      NodeDecl& d = g.nodes[static_cast<size_t>(i)];
      if (const NodeType* t = find_node_type(d.type)) {
        params(*t, d);
        connect(g, i, *t);
      }
    }
    // Close the cycles: each back edge's producer reads, on every input it can, from the node
    // that reads it.
    for (const auto& [producer, consumer] : m_back_edges) {
      NodeDecl* p = g.find(producer);
      const NodeType* pt = find_node_type(p->type);
      const NodeType* ct = find_node_type(g.find(consumer)->type);
      for (const PortSpec& pin : pt->inputs)
        for (const auto& o : ct->outputs)
          if (o.type == pin.type) p->inputs[pin.name] = {consumer, o.name};
    }
    outputs(g);
    return g;
  }

  std::vector<std::string> requested(const Graph& g) {
    std::vector<std::string> r;
    if (!miswire()) return r;  // all outputs
    for (const auto& [name, src] : g.outputs)
      if (m_rng.chance(0.5)) r.push_back(name);
    if (r.empty() || m_rng.chance(0.3)) r.push_back("no_such_output");
    return r;
  }

 private:
  bool bad() { return m_rng.chance(m_param_rate); }
  bool miswire() { return m_rng.chance(m_wire_rate); }

  // A type whose inputs earlier nodes can feed (clean), or any (corrupt: unknown names too).
  std::string pick_type(const std::vector<std::string>& earlier) {
    if (bad() && m_rng.chance(0.2)) return m_rng.chance(0.5) ? "inkk_lines" : "";
    if (miswire()) return m_rng.pick(m_types);
    std::set<ValueType> have;
    for (const auto& e : earlier)
      if (const NodeType* t = find_node_type(e))
        for (const auto& o : t->outputs) have.insert(o.type);
    std::vector<std::string> ok;
    for (const auto& name : m_types) {
      bool fed = true;
      for (const auto& in : find_node_type(name)->inputs) fed = fed && have.count(in.type);
      if (fed) ok.push_back(name);
    }
    return m_rng.pick(ok);  // the G-buffer sources have no inputs: never empty
  }

  double number_in(const ParamSpec& s, bool integer) {
    double v;
    if (std::isfinite(s.min) && std::isfinite(s.max)) {
      // The ends when they belong to the range (an exclusive end is an out-of-range probe).
      const int k = m_rng.below(4);
      v = k == 0 && !s.min_exclusive   ? s.min
          : k == 1 && !s.max_exclusive ? s.max
                                       : s.min + (0.001 + 0.998 * m_rng.uniform()) * (s.max - s.min);
    } else {
      // Unbounded above: mostly ordinary values, some beyond float (1e39) and near DBL_MAX.
      const std::vector<double> big = {0, 0.5, 1, 3, 100, 1e6, 1e30, 1e39, 1.7e308};
      v = m_rng.chance(0.8) ? m_rng.pick(std::vector<double>{0.25, 0.5, 1, 2}) : m_rng.pick(big);
      if (std::isfinite(s.min) && v < s.min) v = s.min;
    }
    if (integer) v = std::floor(v);
    return v;
  }

  ParamValue valid_value(const NodeType& t, const ParamSpec& s) {
    const std::string& k = s.key;
    const bool scene = is_scene_node(t.name);
    switch (s.type) {
      case ParamType::Bool:
        return m_rng.chance(0.5);
      case ParamType::Number:
      case ParamType::Integer: {
        // Keep the scene nodes cheap: tiny renders, few shells, sparse strands.
        if (scene && (k == "width" || k == "height")) return m_rng.pick(std::vector<double>{1, 2, 9, 17});
        if (k == "shells") return double(1 + m_rng.below(8));
        if (k == "density") return 0.01 + 0.49 * m_rng.uniform();
        if (k == "thickness") return 0.1 + 1.9 * m_rng.uniform();
        return number_in(s, s.type == ParamType::Integer);
      }
      case ParamType::String: {
        if (!s.choices.empty()) return m_rng.pick(s.choices);
        if (k == "file") {
          if (t.name == "read_exr") return m_rng.chance(0.9) ? m_fx.exr : m_fx.obj;
          return m_rng.chance(0.9) ? m_fx.obj : m_fx.exr;
        }
        if (k == "camera") return m_rng.chance(0.5) ? std::string() : m_fx.camera;
        if (k == "channels") return m_rng.pick(std::vector<std::string>{"", "", "normal=N", "depth=Z"});
        if (k == "name") return m_rng.chance(0.95) ? std::string("frame") : std::string("other");
        return std::string();
      }
      case ParamType::Color: {
        std::vector<double> c(3);
        const bool vector = !std::isfinite(s.min);  // a direction (to_light): any sign
        for (double& x : c) {
          if (vector) {
            x = m_rng.pick(std::vector<double>{-1, -0.5, 0, 0.5, 1, 1e30, -1e39});
          } else if (std::isfinite(s.max)) {
            x = m_rng.chance(0.85)  ? m_rng.uniform() * std::min(1.0, s.max)
                : m_rng.chance(0.5) ? s.max
                                    : s.min + m_rng.uniform() * (s.max - s.min);
          } else {  // unbounded above: some beyond float (1e39, DBL_MAX)
            x = m_rng.chance(0.85) ? m_rng.uniform() : m_rng.pick(std::vector<double>{10, 1e30, 1e39, 1.7e308});
          }
        }
        return c;
      }
    }
    return 0.0;
  }

  ParamValue out_of_range(const ParamSpec& s) {
    switch (s.type) {
      case ParamType::Number:
      case ParamType::Integer: {
        std::vector<double> c = {kNaND, kInfD, -kInfD};
        if (std::isfinite(s.min)) c.push_back(s.min - 1);
        if (std::isfinite(s.max)) c.push_back(s.max + 1);
        if (s.min_exclusive) c.push_back(s.min);
        if (s.type == ParamType::Integer) c.push_back(2.5);
        return m_rng.pick(c);
      }
      case ParamType::Bool:
        return 2.0;
      case ParamType::String:
        return s.required ? std::string() : std::string("bogus value");
      case ParamType::Color: {
        std::vector<double> c = {0.5, 0.5, 0.5};
        c[static_cast<size_t>(m_rng.below(3))] = m_rng.pick(std::vector<double>{kNaND, kInfD, -1});
        return c;
      }
    }
    return 0.0;
  }

  ParamValue wrong_type(const ParamSpec& s) {
    const std::vector<ParamValue> all = {ParamValue{1.0},
                                         ParamValue{true},
                                         ParamValue{std::string("1")},
                                         ParamValue{std::vector<double>{1, 2}},
                                         ParamValue{std::vector<double>{1, 2, 3, 4}},
                                         ParamValue{std::vector<double>{}}};
    std::vector<ParamValue> c;
    for (const auto& v : all) {
      const bool same =
          (s.type == ParamType::Bool && std::holds_alternative<bool>(v)) ||
          ((s.type == ParamType::Number || s.type == ParamType::Integer) && std::holds_alternative<double>(v)) ||
          (s.type == ParamType::String && std::holds_alternative<std::string>(v));
      if (!same) c.push_back(v);
    }
    return m_rng.pick(c);
  }

  void params(const NodeType& t, NodeDecl& d) {
    const bool scene = is_scene_node(t.name);
    for (const ParamSpec& s : t.params) {
      const bool tiny_size = scene && (s.key == "width" || s.key == "height");
      const bool required = s.required || tiny_size || (s.key == "shells" && scene);
      if (!required && !m_rng.chance(0.4)) continue;
      if (bad()) {
        d.params[s.key] = m_rng.chance(0.5) ? out_of_range(s) : wrong_type(s);
      } else {
        d.params[s.key] = valid_value(t, s);
      }
    }
    if (bad()) d.params[m_rng.chance(0.5) ? "widht" : "crease_degs"] = 1.0;
  }

  void connect(Graph& g, int i, const NodeType& t) {
    NodeDecl& d = g.nodes[static_cast<size_t>(i)];
    const int n = static_cast<int>(g.nodes.size());
    auto producers = [&](ValueType type, bool earlier_only) {
      std::vector<Source> out;
      for (int j = 0; j < n; ++j) {
        if ((earlier_only && j >= i) || j == i) continue;
        const NodeType* pt = find_node_type(g.nodes[static_cast<size_t>(j)].type);
        if (!pt) continue;
        for (const auto& o : pt->outputs)
          if (o.type == type) out.push_back({g.nodes[static_cast<size_t>(j)].name, o.name});
      }
      return out;
    };
    for (const PortSpec& in : t.inputs) {
      if (!miswire()) {
        const std::vector<Source> ok = producers(in.type, true);
        if (!ok.empty()) d.inputs[in.name] = m_rng.pick(ok);
        continue;
      }
      switch (m_rng.below(9)) {
        case 0:
          break;   // dangling: not connected
        case 1: {  // self-loop
          const NodeType* self = find_node_type(d.type);
          d.inputs[in.name] = {d.name, self->outputs.empty() ? "image" : m_rng.pick(self->outputs).name};
          break;
        }
        case 2: {  // any node (later ones too: cycles), a port of the right type
          const std::vector<Source> any = producers(in.type, false);
          if (!any.empty()) d.inputs[in.name] = m_rng.pick(any);
          break;
        }
        case 3: {  // any node, any port: type mismatches
          const NodeDecl& p = g.nodes[static_cast<size_t>(m_rng.below(n))];
          const NodeType* pt = find_node_type(p.type);
          d.inputs[in.name] = {p.name, pt && !pt->outputs.empty() ? m_rng.pick(pt->outputs).name : "image"};
          break;
        }
        case 4:
          d.inputs[in.name] = {"ghost", "image"};
          break;
        case 5:
          d.inputs[in.name] = {g.nodes[static_cast<size_t>(m_rng.below(n))].name, "nope"};
          break;
        case 6:
          d.inputs["extra_port"] = {g.nodes[0].name, "gbuffer"};
          break;
        default: {  // a later node of the right type, then wire it back here: a cycle
          const std::vector<Source> any = producers(in.type, false);
          if (any.empty()) break;
          const Source src = m_rng.pick(any);
          d.inputs[in.name] = src;
          m_back_edges.push_back({src.node, d.name});  // applied once every node is wired
          break;
        }
      }
    }
  }

  void outputs(Graph& g) {
    if (miswire() && m_rng.chance(0.2)) return;  // no outputs at all
    const int k = 1 + m_rng.below(3);
    for (int o = 0; o < k; ++o) {
      const std::string name = "o" + std::to_string(o);
      const NodeDecl& p = g.nodes[static_cast<size_t>(m_rng.below(static_cast<int>(g.nodes.size())))];
      const NodeType* pt = find_node_type(p.type);
      if (miswire()) {
        g.outputs[name] = m_rng.chance(0.5) ? Source{"ghost", "image"} : Source{p.name, "nope"};
      } else if (pt && !pt->outputs.empty()) {
        g.outputs[name] = {p.name, m_rng.pick(pt->outputs).name};
      }
    }
  }

  Rng& m_rng;
  const Fixture& m_fx;
  bool m_scene;
  double m_param_rate = 0, m_wire_rate = 0;
  std::vector<std::pair<std::string, std::string>> m_back_edges;  // (producer, consumer)
  std::vector<std::string> m_types;
};

/// The reason class of a rejection message (for the counts).
std::string reason_of(const std::string& msg) {
  const std::pair<const char*, const char*> classes[] = {
      {"unknown node type", "unknown node type"},
      {"is not a parameter of", "unknown param key"},
      {"\" expects a ", "param of the wrong type"},
      {" is outside ", "param out of range"},
      {"has a component outside", "param out of range"},
      {"is not one of", "param not a choice"},
      {"\" is required", "required param missing"},
      {") is not connected", "input not connected"},
      {": cycle: ", "cycle"},
      {"\" expects ", "port type mismatch"},
      {"which does not exist", "missing node"},
      {" has no output ", "missing port"},
      {"does not produce", "missing port"},
      {"is not an input of", "unknown input port"},
      {"declares no outputs", "no outputs"},
      {": no output \"", "unknown requested output"},
  };
  for (const auto& [needle, name] : classes)
    if (msg.find(needle) != std::string::npos) return name;
  // A node type's own validate (cross-field rules, its module's ranges): prefixed with the node.
  return msg.find(": node \"") != std::string::npos ? "node validate (cross-field)" : "other";
}

/// True when `msg` names one of g's nodes (as a whole token), a quoted output, or (for a graph
/// without outputs) the graph itself.
bool names_something(const std::string& msg, const Graph& g) {
  for (const auto& n : g.nodes) {
    for (size_t at = msg.find(n.name); at != std::string::npos; at = msg.find(n.name, at + 1)) {
      const size_t end = at + n.name.size();
      const bool starts = at == 0 || !std::isalnum(static_cast<unsigned char>(msg[at - 1]));
      const bool ends = end >= msg.size() || !std::isdigit(static_cast<unsigned char>(msg[end]));
      if (starts && ends) return true;
    }
  }
  for (const auto& [name, src] : g.outputs)
    if (msg.find("\"" + name + "\"") != std::string::npos) return true;
  if (msg.find("\"no_such_output\"") != std::string::npos) return true;
  return msg.rfind(g.source, 0) == 0 && msg.find("declares no outputs") != std::string::npos;
}

/// "" when every float of v is finite (and a mask's in [0, 1]), else what is wrong.
std::string value_problem(const Value& v) {
  auto plane_problem = [](const PlaneF& p, bool mask) -> std::string {
    if (p.data.size() != p.pixel_count() * static_cast<size_t>(p.channels)) return "plane size mismatch";
    for (size_t i = 0; i < p.data.size(); ++i) {
      if (!std::isfinite(p.data[i]))
        return "non-finite value " + std::to_string(p.data[i]) + " at " + std::to_string(i);
      if (mask && !(p.data[i] >= 0.f && p.data[i] <= 1.f)) return "mask value " + std::to_string(p.data[i]);
    }
    return "";
  };
  if (v.type == ValueType::GBuffer) {
    if (!v.gbuffer) return "no G-buffer";
    for (const auto& [name, p] : v.gbuffer->planes) {
      const std::string s = plane_problem(p, false);
      if (!s.empty()) return name + ": " + s;
    }
    return "";
  }
  if (!v.plane) return "no plane";
  if (v.plane->channels != (v.type == ValueType::Mask ? 1 : 4)) return "wrong channel count";
  return plane_problem(*v.plane, v.type == ValueType::Mask);
}

// The graph being evaluated, for the crash handler (async-signal-safe: preformatted text).
char g_crash_text[256] = "";

extern "C" void on_crash(int sig) {
  const ssize_t n = ::write(2, g_crash_text, std::strlen(g_crash_text));
  (void)n;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

TEST(GraphFuzz, RandomGraphsAreRejectedWithAMessageOrEvaluateFinite) {
  const std::uint64_t seed = env_u64("INKWELL_GRAPH_FUZZ_SEED", 20260801);
  const std::uint64_t count = env_u64("INKWELL_GRAPH_FUZZ_COUNT", 5000);
  const std::uint64_t start = env_u64("INKWELL_GRAPH_FUZZ_START", 0);
  const bool verbose = env_u64("INKWELL_GRAPH_FUZZ_VERBOSE", 0) != 0;
  std::printf("graph fuzz: seed %llu, graphs %llu..%llu (INKWELL_GRAPH_FUZZ_SEED / _COUNT / _START / _VERBOSE)\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(start),
              static_cast<unsigned long long>(start + count - 1));
  test::ScratchDir dir;
  Fixture fx;
  make_fixture(dir, fx);
  ASSERT_FALSE(HasFatalFailure());
  RunInputs inputs;
  inputs.gbuffers["frame"] = &fx.gb;
  inputs.gbuffers["gbuffer"] = &fx.gb;  // gbuffer_input's default name

  std::map<std::string, size_t> compile_rejects, run_rejects, failures;
  std::map<std::string, std::string> first_message;  // one example per reason
  std::map<std::string, size_t> node_runs;           // nodes that ran, by type (rejected runs included)
  size_t evaluated = 0, outputs_checked = 0, floats_checked = 0, scene_graphs = 0;
  std::vector<std::string> examples;
  auto fail = [&](const std::string& what, const std::string& detail, const Graph& g, std::uint64_t index) {
    ++failures[what];
    if (examples.size() < 8)
      examples.push_back("graph #" + std::to_string(index) + ": " + what + ": " + detail + "\n" + graph_to_json(g));
  };
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS}) std::signal(sig, on_crash);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t index = start; index < start + count; ++index) {
    std::snprintf(g_crash_text, sizeof g_crash_text,
                  "graph fuzz: crashed on graph #%llu (seed %llu): rerun with INKWELL_GRAPH_FUZZ_START=%llu "
                  "INKWELL_GRAPH_FUZZ_COUNT=1 INKWELL_GRAPH_FUZZ_VERBOSE=1\n",
                  static_cast<unsigned long long>(index), static_cast<unsigned long long>(seed),
                  static_cast<unsigned long long>(index));
    Rng rng{seed ^ ((index + 1) * 0xD1B54A32D192ED03ull)};
    rng.next();
    const bool scene = rng.below(6) == 0;
    scene_graphs += scene;
    Generator gen(rng, fx, scene);
    const Graph g = gen.make();
    const std::vector<std::string> requested = gen.requested(g);
    if (verbose) std::printf("graph #%llu:\n%s\n", static_cast<unsigned long long>(index), graph_to_json(g).c_str());
    try {
      auto plan = compile(g, requested);
      if (!plan) {
        const Status& s = plan.status();
        const std::string why = reason_of(s.message());
        if (++compile_rejects[why] == 1) first_message[why] = s.message();
        if (s.message().empty() || !names_something(s.message(), g))
          fail("vague compile message", s.message(), g, index);
        if (s.kind() == ErrorKind::Internal) fail("internal error at compile", s.message(), g, index);
        if (verbose) std::printf("  rejected: %s\n", s.message().c_str());
        continue;
      }
      Trace trace;
      auto res = run(*plan, inputs, &trace);
      for (const TraceEntry& e : trace.entries) ++node_runs[e.type];
      if (!res) {
        const Status& s = res.status();
        const std::string why = s.kind() == ErrorKind::Input   ? "input"
                                : s.kind() == ErrorKind::Usage ? "usage"
                                                               : "internal";
        if (++run_rejects[why] == 1) first_message["run " + why] = s.message();
        if (s.message().empty() || !names_something(s.message(), g)) fail("vague run message", s.message(), g, index);
        if (s.kind() == ErrorKind::Internal) fail("internal error at run", s.message(), g, index);
        if (verbose) std::printf("  run failed: %s\n", s.message().c_str());
        continue;
      }
      ++evaluated;
      for (const auto& [name, v] : res->outputs) {
        ++outputs_checked;
        floats_checked += v.plane ? v.plane->data.size() : 0;
        const std::string problem = value_problem(v);
        if (!problem.empty()) {
          const NodeDecl* producer = g.find(plan->outputs.at(name).node);
          fail(std::string("output of ") + (producer ? producer->type : "?") + " not finite / in range",
               name + " (" + plan->outputs.at(name).str() + "): " + problem, g, index);
        }
      }
    } catch (const std::exception& e) {
      fail("exception", e.what(), g, index);
    }
  }
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS}) std::signal(sig, SIG_DFL);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  size_t rejected_compile = 0, rejected_run = 0, failed = 0;
  for (const auto& [k, n] : compile_rejects) rejected_compile += n;
  for (const auto& [k, n] : run_rejects) rejected_run += n;
  for (const auto& [k, n] : failures) failed += n;
  std::printf(
      "graph fuzz: %llu generated (%zu with scene nodes), %zu rejected by compile, %zu rejected by run, "
      "%zu evaluated (%zu outputs, %zu floats checked), %.1f s\n",
      static_cast<unsigned long long>(count), scene_graphs, rejected_compile, rejected_run, evaluated, outputs_checked,
      floats_checked, seconds);
  for (const auto& [k, n] : compile_rejects)
    std::printf("  rejected by compile: %-28s %5zu  e.g. %s\n", k.c_str(), n, first_message[k].c_str());
  for (const auto& [k, n] : run_rejects)
    std::printf("  rejected by run:     %-28s %5zu  e.g. %s\n", (k + " error").c_str(), n,
                first_message["run " + k].c_str());
  std::string ran;
  for (const auto& [type, n] : node_runs) ran += (ran.empty() ? "" : ", ") + type + " " + std::to_string(n);
  std::printf("  node runs by type: %s\n", ran.c_str());
  for (const auto& [k, n] : failures) std::printf("  FAILED:              %-26s %zu\n", k.c_str(), n);
  for (const auto& e : examples) std::printf("--- %s\n", e.c_str());
  EXPECT_EQ(failed, 0u) << "graphs that escaped with NaN/Inf, a vague message, an internal error or an exception";
  EXPECT_GT(evaluated, count / 10) << "too few graphs got through to evaluation to mean anything";
}

// Minimal repros of what the fuzz found, held to the fuzz's own contract (rejected with a message
// naming the node, or every output finite), so a fix may either refuse these params or keep the
// arithmetic finite. Found: colour params are declared [0, +inf) (compositor/src/node_helpers.h
// color_param), so a valid colour may exceed FLT_MAX or overflow float once multiplied; the float
// image then holds Inf, and colorize's Inf x coverage 0 a NaN.
namespace {

/// Returns the number of outputs that evaluated (0 when the graph was rejected properly).
size_t expect_rejected_or_finite(const Graph& g, const RunInputs& in = {}) {
  auto plan = compile(g);
  if (!plan) {
    EXPECT_TRUE(names_something(plan.status().message(), g)) << plan.status().message();
    EXPECT_NE(plan.status().kind(), ErrorKind::Internal) << plan.status().message();
    return 0;
  }
  auto res = run(*plan, in);
  if (!res) {
    EXPECT_TRUE(names_something(res.status().message(), g)) << res.status().message();
    EXPECT_NE(res.status().kind(), ErrorKind::Internal) << res.status().message();
    return 0;
  }
  for (const auto& [name, v] : res->outputs) EXPECT_EQ(value_problem(v), "") << "output " << name;
  return res->outputs.size();
}

/// gbuffer_input "frame" (the fuzz's 17x9 G-buffer) -> one node of `type` -> output "image".
Graph one_node(const std::string& type, std::map<std::string, ParamValue> params) {
  Graph g;
  g.source = "repro.json";
  g.nodes.push_back({"in", "gbuffer_input", {{"name", std::string("frame")}}, {}});
  g.nodes.push_back({"n", type, std::move(params), {{"gbuffer", {"in", "gbuffer"}}}});
  g.outputs["image"] = {"n", "image"};
  return g;
}

struct Frame {
  gbuffer::GBuffer gb = hard_planes();
  RunInputs in;
  Frame() {
    EXPECT_TRUE(gbuffer::finalize_gbuffer(gb).ok());
    in.gbuffers["frame"] = &gb;
  }
};

}  // namespace

TEST(GraphFuzzRepro, InkColourAboveFloatMax) {
  // crease_color 1e39 passes check_param (max +inf); float(1e39) = Inf; colorize: Inf * 0 = NaN
  // on every pixel without crease ink (fuzz seed 20260801, graph #64 and others).
  Frame f;
  expect_rejected_or_finite(one_node("ink_lines", {{"crease_color", std::vector<double>{1e39, 0, 0}}}), f.in);
}

TEST(GraphFuzzRepro, CelColoursWhoseProductOverflows) {
  // light 1e30 and base_color 1e30 are each finite in float (toon::validate passes); their
  // product 1e60 is Inf (fuzz graph #42).
  Frame f;
  expect_rejected_or_finite(one_node("cel_shade", {{"light", std::vector<double>{1e30, 1e30, 1e30}},
                                                   {"base_color", std::vector<double>{1e30, 1e30, 1e30}}}),
                            f.in);
}

TEST(GraphFuzzRepro, MultiplyOfLargeFiniteImages) {
  // A finite cel image of 1e6 (light 1000 x base 1000), squared by multiply three times: 1e12,
  // 1e24, then 1e48 = Inf (graph #116 did it in one step with 8e29). Finite inputs, Inf output:
  // bounding the colours alone does not stop a chain of multiplies.
  Frame f;
  Graph g = one_node("cel_shade", {{"tones", 1.0},
                                   {"light", std::vector<double>{1000, 1000, 1000}},
                                   {"base_color", std::vector<double>{1000, 1000, 1000}}});
  g.nodes.push_back({"m1", "multiply", {}, {{"a", {"n", "image"}}, {"b", {"n", "image"}}}});
  g.nodes.push_back({"m2", "multiply", {}, {{"a", {"m1", "image"}}, {"b", {"m1", "image"}}}});
  g.nodes.push_back({"m3", "multiply", {}, {{"a", {"m2", "image"}}, {"b", {"m2", "image"}}}});
  g.outputs["product"] = {"m3", "image"};
  expect_rejected_or_finite(g, f.in);
}

#ifdef INKWELL_STABILITY_HAVE_GL
TEST(GraphFuzzRepro, SilhouetteLineColourAboveFloatMax) {
  // render_silhouettes line_color 1.7e308: float(1 * 1.7e308) = Inf on every line pixel (graph
  // #1188 of seed 20260801). 17x9 render of a cube.
  test::ScratchDir dir;
  Fixture fx;
  make_fixture(dir, fx);
  Graph g;
  g.source = "repro.json";
  g.nodes.push_back(
      {"lines",
       "render_silhouettes",
       {{"file", fx.obj}, {"width", 17.0}, {"height", 9.0}, {"line_color", std::vector<double>{1.7e308, 0, 0}}},
       {}});
  g.outputs["image"] = {"lines", "image"};
  expect_rejected_or_finite(g);
}
#endif

}  // namespace inkwell::stability
