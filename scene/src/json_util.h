// Private JSON helpers for the scene loaders: typed reads whose errors carry
// the file and the key path ("trio.json: meshes[1].transform: expected 16 numbers"),
// unknown-key checks with a "did you mean" suggestion (STYLE.md §3), path resolution.
// nlohmann-json stays inside scene/src.
#pragma once

#include <inkwell/gbuffer/suggest.h>
#include <inkwell/scene/scene.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace inkwell::scene::detail {

using nlohmann::json;

/// A place in a JSON file, for messages. `usage`: the file is a spec the user wrote
/// (inkwell's scene JSON) rather than data another program exported (Blender's files).
struct Where {
  std::string file, path;
  bool usage = false;
  Where key(const std::string& k) const { return {file, path.empty() ? k : path + "." + k, usage}; }
  Where at(size_t i) const { return {file, path + "[" + std::to_string(i) + "]", usage}; }
  std::string str() const { return path.empty() ? file : file + ": " + path; }
  Status error(const std::string& what) const {
    const std::string m = str() + ": " + what;
    return usage ? Status::usage_error(m) : Status::input_error(m);
  }
};

/// Parses a JSON file; errors: missing file, syntax (nlohmann's line and column).
Expected<json> read_json(const std::string& path);

using inkwell::suggestion;  // <inkwell/gbuffer/suggest.h>, shared with the compositor's graph errors

/// `j` must be an object whose keys are all in `allowed`.
Status check_keys(const json& j, const std::vector<std::string>& allowed, const Where& w);

/// Member `key` of object `j`, or nullptr.
const json* member(const json& j, const std::string& key);

Expected<double> get_number(const json* j, const Where& w);
Expected<int> get_int(const json* j, const Where& w);
Expected<std::string> get_string(const json* j, const Where& w);
/// Exactly n numbers (n_alt: a second accepted length, 0 = none).
Expected<std::vector<double>> get_numbers(const json* j, const Where& w, size_t n, size_t n_alt = 0);
/// get_numbers, each within [lo, hi]: values that reach pixels (colours, light energy) are
/// checked at load, so that none turns into a float Inf or is clamped without a word.
Expected<std::vector<double>> get_numbers_in(const json* j, const Where& w, size_t n, size_t n_alt, double lo,
                                             double hi);
/// `v` as messages print it (ostream's default: "1e+15", "0.5").
std::string number_text(double v);
/// get_number within [lo, hi].
Expected<double> get_number_in(const json* j, const Where& w, double lo, double hi);
/// The largest light energy accepted (watts in Blender's exports; a float holds it exactly enough).
constexpr double kMaxLightEnergy = 1e9;
/// 4 rows of 4 numbers, or 16 numbers row-major.
Expected<Mat4> get_mat4(const json* j, const Where& w);

/// `relative` against the folder of `json_path` (absolute paths unchanged), normalized.
std::string resolve_path(const std::string& json_path, const std::string& relative);

/// The two scene formats (scene_blender.cpp, scene_inkwell.cpp); `j` is the parsed file.
Expected<Scene> load_blender_scene(const std::string& path, const json& j);
Expected<Scene> load_inkwell_scene(const std::string& path, const json& j, const SceneLimits& limits);

}  // namespace inkwell::scene::detail
