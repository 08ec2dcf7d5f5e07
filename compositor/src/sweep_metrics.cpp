// The sweep's metrics table: CSV or JSON, written through a temporary file.
#include <inkwell/compositor/sweep.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

namespace inkwell::compositor {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Every ink column of any row, sorted (all rows of one sweep have the same).
std::vector<std::string> ink_columns(const std::vector<SweepRow>& rows) {
  std::set<std::string> keys;
  for (const auto& r : rows)
    for (const auto& [k, n] : r.ink_pixels) keys.insert(k);
  return {keys.begin(), keys.end()};
}

bool any_scored(const std::vector<SweepRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const SweepRow& r) { return r.scored; });
}

/// A value as JSON: a number when the whole text is one, else the text.
nlohmann::json json_value(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (!text.empty() && end && *end == '\0' && std::isfinite(d)) return d;
  return text;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepRow>& rows) {
  const std::vector<std::string> ink = ink_columns(rows);
  const bool scored = any_scored(rows);
  std::string out;
  std::vector<std::string> header;
  for (const auto& a : axes) header.push_back(a.key);
  header.push_back("ms");
  for (const auto& k : ink) header.push_back(k + "_px");
  if (scored) header.insert(header.end(), {"f1", "precision", "recall", "ours_px", "ref_px"});
  for (size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + csv_field(header[i]);
  out += "\n";
  for (const auto& r : rows) {
    std::string line;
    for (size_t i = 0; i < r.values.size(); ++i) line += (i ? "," : "") + csv_field(r.values[i]);
    line += (r.values.empty() ? "" : ",") + fmt("%.3f", r.milliseconds);
    for (const auto& k : ink) {
      auto it = r.ink_pixels.find(k);
      line += "," + (it == r.ink_pixels.end() ? std::string() : std::to_string(it->second));
    }
    if (scored) {
      if (r.scored) {
        line += "," + fmt("%.6f", r.score.f1) + "," + fmt("%.6f", r.score.precision) + "," +
                fmt("%.6f", r.score.recall) + "," + std::to_string(r.score.ours_px) + "," +
                std::to_string(r.score.ref_px);
      } else {
        line += ",,,,,";
      }
    }
    out += line + "\n";
  }
  return out;
}

std::string sweep_json(const std::vector<SweepAxis>& axes, const std::vector<SweepRow>& rows) {
  nlohmann::json doc;
  doc["axes"] = nlohmann::json::array();
  for (const auto& a : axes) doc["axes"].push_back(a.key);
  doc["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row = nlohmann::json::object();
    for (size_t i = 0; i < r.values.size() && i < axes.size(); ++i) row[axes[i].key] = json_value(r.values[i]);
    row["ms"] = r.milliseconds;
    row["ink_pixels"] = nlohmann::json::object();
    for (const auto& [k, n] : r.ink_pixels) row["ink_pixels"][k] = n;
    if (r.scored) {
      row["f1"] = r.score.f1;
      row["precision"] = r.score.precision;
      row["recall"] = r.score.recall;
      row["ours_px"] = r.score.ours_px;
      row["ref_px"] = r.score.ref_px;
    }
    doc["rows"].push_back(std::move(row));
  }
  return doc.dump(2) + "\n";
}

Status write_sweep_metrics(const std::string& path, const std::vector<SweepAxis>& axes,
                           const std::vector<SweepRow>& rows) {
  const std::string ext = lower_extension(path);
  if (ext != ".csv" && ext != ".json") {
    return Status::usage_error(path + ": unknown metrics extension \"" + ext + "\" (use .csv or .json)");
  }
  const std::string text = ext == ".csv" ? sweep_csv(axes, rows) : sweep_json(axes, rows);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Status::input_error(path + ": cannot write: " + std::strerror(errno));
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return Status::input_error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Status::input_error(path + ": cannot rename the temporary file into place: " + why);
  }
  return {};
}

}  // namespace inkwell::compositor
