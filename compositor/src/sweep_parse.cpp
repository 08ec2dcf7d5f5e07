// --vary parsing and the combination order of a sweep.
#include <inkwell/compositor/sweep.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace inkwell::compositor {
namespace {

constexpr long kMaxRangeValues = 100000;

bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && errno == 0 && std::isfinite(out);
}

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", v == 0 ? 0.0 : v);  // no "-0"
  return buf;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> items;
  std::string item;
  std::stringstream ss(text);
  while (std::getline(ss, item, sep)) items.push_back(item);
  if (!text.empty() && text.back() == sep) items.emplace_back();
  return items;
}

Expected<std::vector<std::string>> parse_range(const std::string& where, const std::vector<std::string>& parts) {
  double a = 0, b = 0, n = 0;
  if (!parse_number(parts[0], a) || !parse_number(parts[1], b)) {
    return Status::usage_error(where + ": range a:b:n expects numbers a and b, got \"" + parts[0] + "\" and \"" +
                               parts[1] + "\"");
  }
  if (!parse_number(parts[2], n) || std::floor(n) != n || n < 1 || n > kMaxRangeValues) {
    return Status::usage_error(where + ": range a:b:n expects a whole count n in [1, " +
                               std::to_string(kMaxRangeValues) + "], got \"" + parts[2] + "\"");
  }
  const long count = static_cast<long>(n);
  std::vector<std::string> values;
  for (long k = 0; k < count; ++k) {
    const double v = k == 0 ? a : (k == count - 1 ? b : a + (b - a) * static_cast<double>(k) / (count - 1));
    values.push_back(format_number(v));
  }
  return values;
}

}  // namespace

Expected<SweepAxis> parse_vary(const std::string& text) {
  const std::string where = "--vary " + text;
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
    return Status::usage_error(where + ": expects node.param=v1,v2,... or node.param=a:b:n");
  }
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  axis.text = text;
  const std::string rhs = text.substr(eq + 1);
  if (rhs.empty()) return Status::usage_error(where + ": no values after '='");
  const std::vector<std::string> colon = split(rhs, ':');
  if (rhs.find(',') == std::string::npos && colon.size() == 3) {
    auto values = parse_range(where, colon);
    if (!values) return values.status();
    axis.values = std::move(*values);
    return axis;
  }
  if (colon.size() > 1 && rhs.find(',') == std::string::npos) {
    return Status::usage_error(where + ": a range is a:b:n (three parts), got \"" + rhs + "\"");
  }
  for (const std::string& v : split(rhs, ',')) {
    if (v.empty()) return Status::usage_error(where + ": empty value in the list \"" + rhs + "\"");
    axis.values.push_back(v);
  }
  return axis;
}

size_t combination_count(const std::vector<SweepAxis>& axes) {
  size_t n = 1;
  for (const auto& a : axes) {
    const size_t k = a.values.size();
    if (k == 0) return 0;
    if (n > std::numeric_limits<size_t>::max() / k) return std::numeric_limits<size_t>::max();
    n *= k;
  }
  return n;
}

std::vector<std::string> combination_values(const std::vector<SweepAxis>& axes, size_t index) {
  std::vector<std::string> values(axes.size());
  for (size_t i = axes.size(); i-- > 0;) {
    const size_t k = axes[i].values.size();
    INKWELL_CHECK(k > 0, "axis " + axes[i].key + " has no values");
    values[i] = axes[i].values[index % k];
    index /= k;
  }
  return values;
}

}  // namespace inkwell::compositor
