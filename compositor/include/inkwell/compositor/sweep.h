// Parameter sweeps: render a graph for every combination of some parameter
// values, once the shared inputs are loaded, and lay the results out as a
// labelled contact sheet with a metrics table (`inkwell sweep`).
//
// Axes are "node.param" keys with a list of values: "ink.crease_deg=30,45,60"
// (taken literally; strings allowed: "ink.kernel=sobel3,sobel5") or a range
// "ink.crease_deg=30:60:4" (4 values evenly spaced from 30 to 60 inclusive).
// Combinations are the cartesian product in axis order, the last axis varying
// fastest (as Python's itertools.product); row i of the result is combination i.
// Invariants:
//  - every combination is compiled (every key, value and cross-field rule checked)
//    before any pixel is read; at most max_combinations are accepted;
//  - each read_exr node's work (decode, background, camera rotation) runs once per
//    distinct reader configuration, with the union of the planes every combination
//    needs; the combinations then run on that G-buffer through a gbuffer_input node
//    (SweepStats::gbuffer_reads counts every read_exr run of the whole sweep);
//  - nothing is written unless `sheet` / `metrics` name a file (tests pass neither);
//    files go through a temporary file and a rename.
#pragma once

#include <inkwell/compositor/composite.h>
#include <inkwell/filters/contact_sheet.h>
#include <inkwell/filters/line_score.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace inkwell::compositor {

struct SweepAxis {
  std::string key;                  ///< "node.param"
  std::vector<std::string> values;  ///< parameter values as text, in sweep order
  std::string text;                 ///< as the user wrote it ("ink.crease_deg=30:60:4"), for messages
};

/// Parse one --vary: "node.param=v1,v2,..." or "node.param=a:b:n" (n >= 1 numbers from a to b,
/// formatted with up to 15 significant digits). Usage error naming the text. O(text + n).
Expected<SweepAxis> parse_vary(const std::string& text);

/// Number of combinations of `axes` (1 for none), saturating at SIZE_MAX. O(axes).
size_t combination_count(const std::vector<SweepAxis>& axes);

/// The axis values of combination `index` (0 <= index < combination_count), product order. O(axes).
std::vector<std::string> combination_values(const std::vector<SweepAxis>& axes, size_t index);

struct SweepRequest {
  CompositeRequest base;            ///< input, graph, output_name, camera, preset, --ch, --set; base.output unused
  std::vector<SweepAxis> axes;
  std::string reference;            ///< line drawing to score each combination against ("" = no scores)
  std::string reference_channel;    ///< channel of the reference (see read_line_image; "" = alpha/luminance)
  /// Graph output scored against the reference; "" = output_name when it is a mask, else the output "ink".
  std::string score_output;
  filters::LineScoreParams score;   ///< tolerance and level of the scorer
  std::string sheet;                ///< contact sheet .png/.tif/.exr ("" = none)
  std::string metrics;              ///< table .csv or .json ("" = none)
  filters::ContactSheetParams sheet_params;  ///< label_lines is set from the number of axes
  size_t max_combinations = 1000;   ///< refuse larger sweeps (Usage error)
};

struct SweepRow {
  std::vector<std::string> values;           ///< one per axis, as set
  double milliseconds = 0;                   ///< wall time of this combination's run(), ms
  std::map<std::string, size_t> ink_pixels;  ///< "node.port" of every Mask output of each ink_lines node -> pixels > 0.5
  bool scored = false;                       ///< score holds a value (a reference was given)
  filters::LineScore score;
};

struct SweepStats {
  size_t combinations = 0;
  size_t gbuffer_reads = 0;     ///< read_exr node runs in the whole sweep (1 when no reader param varies)
  double prepare_ms = 0;        ///< wall time of the shared reads, ms
  std::vector<std::string> notes;  ///< what the shared reads said (file, planes, camera)
  filters::SheetLayout sheet;   ///< layout of the contact sheet (count 0 when none was drawn)
};

/// Run the sweep. `tiles` (optional) receives the requested output of each combination (a Mask
/// or an Image plane), in row order. Errors name the --vary text, the key and the value.
/// Cost: one shared G-buffer read plus, per combination, one run() of the graph, one scoring
/// (when a reference is given) and one tile on the sheet.
Expected<std::vector<SweepRow>> run_sweep(const SweepRequest& r, std::vector<PlaneF>* tiles = nullptr,
                                          SweepStats* stats = nullptr);

/// The metrics as CSV: header (axis keys, ms, <node.port>_px..., then f1, precision, recall,
/// ours_px, ref_px when scored) and one line per row. O(rows).
std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRow>& rows);
/// The same as JSON: {"axes": [...], "rows": [{key: value, "ms": ..., "ink_pixels": {...}, "f1": ...}]}.
std::string sweep_json(const std::vector<SweepAxis>& axes, const std::vector<SweepRow>& rows);
/// Write sweep_csv or sweep_json by the extension of `path` (.csv / .json), temp file + rename.
Status write_sweep_metrics(const std::string& path, const std::vector<SweepAxis>& axes,
                           const std::vector<SweepRow>& rows);

}  // namespace inkwell::compositor
