// run_sweep: check and plan everything, read the shared G-buffer once, then run,
// measure, score and draw each combination.
#include "output_path.h"
#include "sweep_internal.h"

#include <inkwell/gbuffer/exr_io.h>
#include <inkwell/gbuffer/image_read.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <filesystem>

namespace inkwell::compositor {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// An output file: known extension, existing writable folder, not one of the inputs.
Status check_output_file(const std::string& flag, const std::string& path, const std::vector<std::string>& exts,
                         const std::vector<detail::NamedInput>& inputs) {
  if (path.empty()) return {};
  const std::string ext = lower_extension(path);
  if (std::find(exts.begin(), exts.end(), ext) == exts.end()) {
    std::string list;
    for (const auto& e : exts) list += (list.empty() ? "" : ", ") + e;
    return Status::usage_error(flag + " " + path + ": unknown extension \"" + ext + "\" (use " + list + ")");
  }
  return detail::check_output(flag, path, inputs);
}

size_t count_ink(const PlaneF& mask) {
  size_t n = 0;
  for (float v : mask.data) n += v > 0.5f;
  return n;
}

std::vector<std::string> label_lines(const std::vector<SweepAxis>& axes, const std::vector<std::string>& values) {
  std::vector<std::string> lines;
  for (size_t i = 0; i < axes.size(); ++i) lines.push_back(axes[i].key + "=" + values[i]);
  if (lines.empty()) lines.push_back("base");
  return lines;
}

const Value* find_output(const Results& res, const std::string& name) {
  auto it = res.outputs.find(name);
  return it == res.outputs.end() ? nullptr : &it->second;
}

}  // namespace

Expected<std::vector<SweepRow>> run_sweep(const SweepRequest& r, std::vector<PlaneF>* tiles, SweepStats* stats) {
  // 1. Everything that can be checked without pixels.
  const size_t n = combination_count(r.axes);
  if (n == 0) return Status::usage_error("--vary: an axis has no values");
  if (n > r.max_combinations) {
    return Status::usage_error("--vary: " + (n == SIZE_MAX ? std::string("too many") : std::to_string(n)) +
                               " combinations; at most " + std::to_string(r.max_combinations) + " are allowed");
  }
  auto base = request_graph(r.base);
  if (!base) return base.status();
  if (auto plain = compile(*base, {r.base.output_name}); !plain) return plain.status();
  INKWELL_TRY(detail::check_axes(*base, r.axes));
  auto outs = detail::add_sweep_outputs(*base, r);
  if (!outs) return outs.status();
  std::vector<detail::Combination> combos;
  std::vector<detail::SharedRead> reads;
  INKWELL_TRY(detail::plan_combinations(*base, r, *outs, combos, reads));
  // The flags first: a message names what the user typed before the node it reached.
  std::vector<detail::NamedInput> inputs = {
      {"G-buffer", r.base.input}, {"--ref", r.reference}, {"--graph", r.base.graph_file}, {"--camera", r.base.camera}};
  for (detail::NamedInput& in : detail::graph_inputs(*base)) inputs.push_back(std::move(in));
  INKWELL_TRY(check_output_file("-o", r.sheet, {".png", ".tif", ".tiff", ".exr"}, inputs));
  INKWELL_TRY(check_output_file("--metrics", r.metrics, {".csv", ".json"}, inputs));
  if (!r.sheet.empty() && !r.metrics.empty() && detail::same_file(r.sheet, r.metrics)) {
    return Status::usage_error("--metrics " + r.metrics + ": is the sheet's path too");
  }
  INKWELL_TRY(filters::validate(r.score));
  PlaneF reference;
  if (!r.reference.empty()) {
    auto ref = gbuffer::read_line_image(r.reference, r.reference_channel);
    if (!ref) return ref.status().with_context("--ref");
    reference = std::move(*ref);
  }

  // 2. The shared inputs, once.
  SweepStats st;
  st.combinations = n;
  const auto t_read = Clock::now();
  auto reads_ran = detail::run_shared_reads(base->source, reads, st.notes);
  if (!reads_ran) return reads_ran.status();
  st.gbuffer_reads = *reads_ran;
  st.prepare_ms = ms_since(t_read);
  RunInputs run_inputs;
  for (const auto& sr : reads) run_inputs.gbuffers[sr.input_name] = sr.gbuffer.get();

  // 3. Each combination.
  std::vector<SweepRow> rows;
  PlaneF sheet;
  filters::ContactSheetParams sp = r.sheet_params;
  sp.label_lines = std::max<int>(1, static_cast<int>(r.axes.size()));
  for (size_t i = 0; i < combos.size(); ++i) {
    const detail::Combination& c = combos[i];
    const std::string where = "--vary combination " + std::to_string(i + 1);
    SweepRow row;
    row.values = c.values;
    Trace trace;
    const auto t0 = Clock::now();
    auto res = run(c.runnable, run_inputs, &trace);
    row.milliseconds = ms_since(t0);
    if (!res) return res.status().with_context(where);
    for (const auto& e : trace.entries) st.gbuffer_reads += e.type == "read_exr";
    const Value* main = find_output(*res, r.base.output_name);
    if (!main || !main->plane) return Status::internal_error(where + ": no plane for output " + r.base.output_name);
    for (const auto& [name, key] : outs->ink) {
      const Value* v = find_output(*res, name);
      if (v && v->plane) row.ink_pixels[key] = count_ink(*v->plane);
    }
    if (!outs->scored.empty()) {
      const Value* v = find_output(*res, outs->scored);
      if (!v || !v->plane) return Status::internal_error(where + ": no plane for output " + outs->scored);
      // Score the coverage as `composite -o x.png` writes it (8 bit, linear): a width-2 line's
      // neighbours carry exactly 0.5, which reads 128/255 > 0.5 in the PNG but not in float, so
      // scoring the float plane would disagree with ink_score.py on the written file.
      PlaneF as_written = *v->plane;
      for (float& c : as_written.data) c = std::round(std::clamp(c, 0.f, 1.f) * 255.f) / 255.f;
      Status s = filters::score_lines(as_written, reference, row.score, r.score);
      if (!s.ok()) return s.with_context("--ref " + r.reference + " vs output \"" + outs->scored + "\"");
      row.scored = true;
    }
    if (!r.sheet.empty()) {
      if (i == 0) {
        auto layout = filters::plan_sheet(static_cast<int>(n), main->plane->width, main->plane->height, sp);
        if (!layout) return layout.status().with_context(r.sheet);
        st.sheet = *layout;
        sheet = filters::blank_sheet(st.sheet);
      }
      Status s = filters::place_tile(sheet, st.sheet, static_cast<int>(i), *main->plane, label_lines(r.axes, c.values));
      if (!s.ok()) return s.with_context(r.sheet + ": " + where);
    }
    if (tiles) tiles->push_back(*main->plane);
    rows.push_back(std::move(row));
  }

  // 4. Files.
  if (!r.sheet.empty()) INKWELL_TRY(gbuffer::write_image(r.sheet, sheet));
  if (!r.metrics.empty()) INKWELL_TRY(write_sweep_metrics(r.metrics, r.axes, rows));
  if (stats) *stats = std::move(st);
  return rows;
}

}  // namespace inkwell::compositor
