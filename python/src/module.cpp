// The Python module inkwell._inkwell (python/inkwell/__init__.py re-exports it): the library's
// three entry points for pipeline code. Each is the CLI's path with Python values at the ends:
// the same graphs, node and key names, --set parsing and one-line error messages (raised as
// inkwell.UsageError / InputError / InternalError). The GIL is released while a graph runs.
#include "arrays.h"
#include "errors.h"

#include <inkwell/compositor/composite.h>
#include <inkwell/compositor/evaluate.h>
#include <inkwell/compositor/graph.h>
#include <inkwell/gbuffer/pass_presets.h>

#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace inkwell::python {
namespace py = pybind11;
namespace {

using compositor::Graph;

// "--set"-style text for a Python value: True -> true, 3 -> 3, "sobel5" -> sobel5.
std::string set_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  return py::str(v);
}

// "key=value" items from {"node.key": value} or ["node.key=value", ...].
std::vector<std::string> assignments(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::dict>(set)) {
    for (const auto& item : set.cast<py::dict>()) out.push_back(std::string(py::str(item.first)) + "=" + set_text(item.second));
  } else {
    for (const auto& item : set) out.push_back(py::str(item));
  }
  return out;
}

// A graph from a dict (the graph JSON's form) or a path to a graph file.
Graph load_graph(const py::object& graph) {
  if (py::isinstance<py::dict>(graph)) {
    const std::string text = py::module_::import("json").attr("dumps")(graph).cast<std::string>();
    return take(compositor::parse_graph_json(text, "<python graph>"));
  }
  return take(compositor::load_graph_file(py::str(py::module_::import("os").attr("fspath")(graph))));
}

void warn(const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  py::object warn_fn = py::module_::import("warnings").attr("warn");
  py::object category = py::module_::import("inkwell._inkwell").attr("Warning");
  for (const std::string& w : lines) warn_fn(w, category, 2);
}

// Runs `plan` with the GIL released; warnings go to Python's warnings module.
compositor::Results run_plan(const compositor::Plan& plan, const compositor::RunInputs& inputs,
                             compositor::Trace& trace) {
  Expected<compositor::Results> results = [&] {
    py::gil_scoped_release unlocked;
    return compositor::run(plan, inputs, &trace);
  }();
  warn(trace.warnings());
  return take(std::move(results));
}

py::dict read_gbuffer(const py::object& path, const py::object& layer, const std::map<std::string, std::string>& ch,
                      const py::object& preset, const py::object& camera) {
  compositor::NodeDecl read;
  read.name = "read";
  read.type = "read_exr";
  read.params["file"] = std::string(py::str(py::module_::import("os").attr("fspath")(path)));
  if (!layer.is_none()) read.params["layer"] = std::string(py::str(layer));
  if (!preset.is_none()) read.params["preset"] = std::string(py::str(preset));
  if (!camera.is_none()) read.params["camera"] = std::string(py::str(py::module_::import("os").attr("fspath")(camera)));
  std::vector<std::string> items;
  for (const auto& [semantic, channels] : ch) items.push_back(semantic + "=" + channels);
  if (!items.empty()) {
    take(gbuffer::parse_channel_overrides(items));  // checked as the CLI's --ch is
    std::string joined;
    for (const auto& item : items) joined += (joined.empty() ? "" : ";") + item;
    read.params["channels"] = joined;
  }
  Graph g;
  g.source = "read_gbuffer";
  g.nodes.push_back(read);
  g.outputs["gbuffer"] = {"read", "gbuffer"};
  const compositor::Plan plan = take(compositor::compile(g));
  compositor::Trace trace;
  const compositor::Results results = run_plan(plan, {}, trace);
  return gbuffer_to_dict(results.outputs.at("gbuffer").gbuffer);
}

py::object run(const py::object& graph_arg, const py::dict& inputs, const std::vector<std::string>& outputs,
               const py::object& set, const py::object& backend, bool trace_text) {
  Graph g = load_graph(graph_arg);
  // Inputs: a dict of planes goes to the gbuffer_input node of that name; a path to the
  // read_exr node of that name (its file).
  std::vector<std::unique_ptr<gbuffer::GBuffer>> owned;
  compositor::RunInputs run_inputs;
  for (const auto& item : inputs) {
    const std::string name = py::str(item.first);
    if (py::isinstance<py::dict>(item.second)) {
      owned.push_back(std::make_unique<gbuffer::GBuffer>(
          gbuffer_from_dict(item.second.cast<py::dict>(), g.source + ": input \"" + name + "\"")));
      run_inputs.gbuffers[name] = owned.back().get();
      continue;
    }
    compositor::NodeDecl* node = g.find(name);
    if (!node || node->type != "read_exr") {
      check(Status::usage_error(g.source + ": input \"" + name +
                                "\" is a path, so it needs a read_exr node of that name (a dict of planes goes to "
                                "a gbuffer_input node's name)"));
    }
    node->params["file"] = std::string(py::str(py::module_::import("os").attr("fspath")(item.second)));
  }
  if (!backend.is_none())
    for (auto& n : g.nodes)
      if (n.type == "ink_lines") n.params["backend"] = std::string(py::str(backend));
  for (const std::string& a : assignments(set)) check(compositor::apply_set(g, a));
  const compositor::Plan plan = take(compositor::compile(g, outputs));
  compositor::Trace trace;
  const compositor::Results results = run_plan(plan, run_inputs, trace);
  py::dict out;
  for (const auto& [name, value] : results.outputs) out[py::str(name)] = value_to_python(value);
  if (trace_text) return py::make_tuple(out, trace.to_text());
  return out;
}

std::string composite(const py::object& input, const py::object& output, const py::object& graph,
                      const std::string& output_name, const py::object& camera, const py::object& preset,
                      const py::object& layer, const std::map<std::string, std::string>& ch, const py::object& set,
                      const py::object& backend, int bits, int png_compression) {
  auto path = [](const py::object& p) { return std::string(py::str(py::module_::import("os").attr("fspath")(p))); };
  compositor::CompositeRequest r;
  r.input = path(input);
  r.output = path(output);
  if (!graph.is_none()) r.graph_file = path(graph);
  r.output_name = output_name;
  if (!camera.is_none()) r.camera = path(camera);
  if (!preset.is_none()) r.preset = py::str(preset);
  if (!layer.is_none()) r.layer = py::str(layer);
  for (const auto& [semantic, channels] : ch) r.channels.push_back(semantic + "=" + channels);
  r.sets = assignments(set);
  if (!backend.is_none()) r.backend = py::str(backend);
  r.bit_depth = bits;
  r.png_compression = png_compression;
  compositor::Trace trace;
  Status s;
  {
    py::gil_scoped_release unlocked;
    s = compositor::composite_file(r, &trace);
  }
  warn(trace.warnings());
  check(s);
  return trace.to_text();
}

}  // namespace
}  // namespace inkwell::python

PYBIND11_MODULE(_inkwell, m) {
  namespace py = pybind11;
  using namespace inkwell::python;
  m.doc() = "inkwell: ink lines and NPR compositing on renderer G-buffers (the C++ library's Python binding)";
  register_errors(m);
  m.def("read_gbuffer", &read_gbuffer, py::arg("path"), py::arg("layer") = py::none(),
        py::arg("ch") = std::map<std::string, std::string>{}, py::arg("preset") = py::none(),
        py::arg("camera") = py::none(),
        "Read a G-buffer EXR as read_exr reads it (the same presets, --ch overrides, camera): a dict of NumPy "
        "views of its planes (no copies; read-only), 'valid', 'normal_space', 'intrinsics' and 'notes'.");
  m.def("run", &run, py::arg("graph"), py::arg("inputs") = py::dict(), py::arg("outputs") = std::vector<std::string>{},
        py::arg("set") = py::none(), py::arg("backend") = py::none(), py::arg("trace") = false,
        "Run a graph (a dict in the graph JSON's form, or a path) for `outputs` (empty: all). inputs: "
        "{gbuffer_input name: dict of planes} and {read_exr node: path}; set: {'node.key': value} as --set. "
        "Returns {output: array} (images (H, W, 4) linear premultiplied, masks (H, W)), with the trace text "
        "as a second item when trace=True.");
  m.def("composite", &composite, py::arg("input"), py::arg("output"), py::arg("graph") = py::none(),
        py::arg("output_name") = "image", py::arg("camera") = py::none(), py::arg("preset") = py::none(),
        py::arg("layer") = py::none(), py::arg("ch") = std::map<std::string, std::string>{},
        py::arg("set") = py::none(), py::arg("backend") = py::none(), py::arg("bits") = 0,
        py::arg("png_compression") = 1,
        "`inkwell composite INPUT -o OUTPUT` with the CLI's options as keywords (output_name is --output). "
        "Writes the file (atomically, as the CLI does) and returns the trace text.");
}
