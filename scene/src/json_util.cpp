// Typed JSON reads with located errors; unknown keys get <inkwell/gbuffer/suggest.h>'s
// "did you mean" (the same helper as the compositor's graph errors).
#include "json_util.h"

#include <inkwell/gbuffer/json_text.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace inkwell::scene::detail {

Expected<json> read_json(const std::string& path) {
  auto text = gbuffer::read_json_file_text(path);
  if (!text) return text.status();
  INKWELL_TRY(gbuffer::check_json_text(*text, path, ErrorKind::Input));
  try {
    return json::parse(*text);
  } catch (const json::exception& e) {  // checked above; kept for what check_json_text misses
    return Status::input_error(path + ": not valid JSON: " + e.what());
  }
}

Status check_keys(const json& j, const std::vector<std::string>& allowed, const Where& w) {
  if (!j.is_object()) return w.error(std::string("expected an object, got ") + j.type_name());
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      return w.error("unknown key \"" + it.key() + "\"" + suggestion(it.key(), allowed));
    }
  }
  return {};
}

const json* member(const json& j, const std::string& key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

Expected<double> get_number(const json* j, const Where& w) {
  if (!j) return w.error("missing");
  if (!j->is_number()) return w.error(std::string("expected a number, got ") + j->type_name());
  const double v = j->get<double>();
  if (!std::isfinite(v)) return w.error("not a finite number");
  return v;
}

Expected<int> get_int(const json* j, const Where& w) {
  auto v = get_number(j, w);
  if (!v) return v.status();
  if (*v != std::floor(*v) || std::abs(*v) > 2e9) return w.error("expected an integer, got " + j->dump());
  return static_cast<int>(*v);
}

Expected<std::string> get_string(const json* j, const Where& w) {
  if (!j) return w.error("missing");
  if (!j->is_string()) return w.error(std::string("expected a string, got ") + j->type_name());
  return j->get<std::string>();
}

Expected<std::vector<double>> get_numbers(const json* j, const Where& w, size_t n, size_t n_alt) {
  if (!j) return w.error("missing");
  const std::string want = std::to_string(n) + (n_alt ? " or " + std::to_string(n_alt) : "") + " numbers";
  if (!j->is_array()) return w.error("expected " + want + ", got " + j->type_name());
  if (j->size() != n && (n_alt == 0 || j->size() != n_alt)) {
    return w.error("expected " + want + " (got " + std::to_string(j->size()) + ")");
  }
  std::vector<double> v;
  for (size_t i = 0; i < j->size(); ++i) {
    auto x = get_number(&(*j)[i], w.at(i));
    if (!x) return x.status();
    v.push_back(*x);
  }
  return v;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Expected<double> get_number_in(const json* j, const Where& w, double lo, double hi) {
  auto v = get_number(j, w);
  if (!v) return v.status();
  if (*v < lo || *v > hi)
    return w.error(number_text(*v) + " is outside [" + number_text(lo) + ", " + number_text(hi) + "]");
  return v;
}

Expected<std::vector<double>> get_numbers_in(const json* j, const Where& w, size_t n, size_t n_alt, double lo,
                                             double hi) {
  auto v = get_numbers(j, w, n, n_alt);
  if (!v) return v.status();
  for (size_t i = 0; i < v->size(); ++i) {
    if ((*v)[i] < lo || (*v)[i] > hi)
      return w.at(i).error(number_text((*v)[i]) + " is outside [" + number_text(lo) + ", " + number_text(hi) + "]");
  }
  return v;
}

Expected<Mat4> get_mat4(const json* j, const Where& w) {
  if (!j) return w.error("missing");
  std::vector<double> flat;
  if (j->is_array() && j->size() == 4 && (*j)[0].is_array()) {
    for (size_t r = 0; r < 4; ++r) {
      auto row = get_numbers(&(*j)[r], w.at(r), 4);
      if (!row) return row.status();
      flat.insert(flat.end(), row->begin(), row->end());
    }
  } else {
    auto v = get_numbers(j, w, 16);
    if (!v) return Status(v.status());
    flat = *v;
  }
  Mat4 m{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m[r][c] = flat[static_cast<size_t>(r * 4 + c)];
  }
  return m;
}

std::string resolve_path(const std::string& json_path, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(json_path).parent_path() / p).lexically_normal().string();
}

}  // namespace inkwell::scene::detail
