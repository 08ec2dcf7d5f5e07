#include <inkwell/compositor/params.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace inkwell::compositor {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::Number: return "number";
    case ParamType::Integer: return "integer";
    case ParamType::Bool: return "bool";
    case ParamType::String: return "string";
    case ParamType::Color: return "color (3 numbers)";
  }
  return "?";
}

std::string format_param(const ParamValue& value) {
  std::ostringstream os;
  if (auto* d = std::get_if<double>(&value)) {
    os << *d;
  } else if (auto* b = std::get_if<bool>(&value)) {
    os << (*b ? "true" : "false");
  } else if (auto* s = std::get_if<std::string>(&value)) {
    os << '"' << *s << '"';
  } else {
    const auto& v = std::get<std::vector<double>>(value);
    for (size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
  }
  return os.str();
}

namespace {

std::string range_text(const ParamSpec& s) {
  std::ostringstream os;
  os << (s.min_exclusive ? "(" : "[") << s.min << ", " << s.max << (s.max_exclusive ? ")" : "]");
  return os.str();
}

bool in_range(const ParamSpec& s, double v) {
  if (!std::isfinite(v)) return false;
  if (s.min_exclusive ? !(v > s.min) : !(v >= s.min)) return false;
  if (s.max_exclusive ? !(v < s.max) : !(v <= s.max)) return false;
  return true;
}

Status type_error(const ParamSpec& s, const ParamValue& v) {
  // An array shows as one ("[45]"): format_param's "45" read as the number it expects.
  const bool array = std::holds_alternative<std::vector<double>>(v);
  const std::string got = array ? "an array [" + format_param(v) + "]" : format_param(v);
  return Status::usage_error("key \"" + s.key + "\" expects a " + to_string(s.type) + ", got " + got);
}

}  // namespace

Status check_param(const ParamSpec& s, const ParamValue& value) {
  switch (s.type) {
    case ParamType::Number:
    case ParamType::Integer: {
      const double* d = std::get_if<double>(&value);
      if (!d) return type_error(s, value);
      if (s.type == ParamType::Integer && std::floor(*d) != *d) return type_error(s, value);
      if (!in_range(s, *d)) {
        return Status::usage_error("key \"" + s.key + "\" = " + format_param(value) + " is outside " + range_text(s));
      }
      return {};
    }
    case ParamType::Bool:
      return std::holds_alternative<bool>(value) ? Status{} : type_error(s, value);
    case ParamType::String: {
      const std::string* t = std::get_if<std::string>(&value);
      if (!t) return type_error(s, value);
      if (s.required && t->empty()) return Status::usage_error("key \"" + s.key + "\" is required");
      if (!s.choices.empty()) {
        for (const auto& c : s.choices)
          if (c == *t) return {};
        std::string list;
        for (const auto& c : s.choices) list += (list.empty() ? "" : ", ") + c;
        return Status::usage_error("key \"" + s.key + "\" = \"" + *t + "\" is not one of: " + list);
      }
      return {};
    }
    case ParamType::Color: {
      const auto* v = std::get_if<std::vector<double>>(&value);
      if (!v || v->size() != 3) return type_error(s, value);
      for (double c : *v)
        if (!in_range(s, c)) {
          return Status::usage_error("key \"" + s.key + "\" = " + format_param(value) +
                                     " has a component outside " + range_text(s));
        }
      return {};
    }
  }
  return Status::internal_error("unknown parameter type");
}

namespace {

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == '\0';
}

}  // namespace

Expected<ParamValue> parse_param_text(const ParamSpec& s, const std::string& text) {
  auto bad = [&]() {
    return Status::usage_error("key \"" + s.key + "\" expects a " + to_string(s.type) + ", got \"" + text + "\"");
  };
  switch (s.type) {
    case ParamType::Number:
    case ParamType::Integer: {
      double d = 0;
      if (!parse_double(text, d)) return bad();
      return ParamValue{d};
    }
    case ParamType::Bool:
      if (text == "true" || text == "1" || text == "on") return ParamValue{true};
      if (text == "false" || text == "0" || text == "off") return ParamValue{false};
      return bad();
    case ParamType::String:
      return ParamValue{text};
    case ParamType::Color: {
      std::vector<double> v;
      std::stringstream ss(text);
      std::string item;
      while (std::getline(ss, item, ',')) {
        double d = 0;
        if (!parse_double(item, d)) return bad();
        v.push_back(d);
      }
      return ParamValue{v};
    }
  }
  return bad();
}

ParamSpec field_spec(const char* key, gbuffer::FieldType type, const gbuffer::FieldRange& range, const char* unit,
                     const char* doc, const std::vector<gbuffer::FieldChoice>& choices, ParamValue default_value) {
  using gbuffer::FieldType;
  ParamSpec s;
  s.key = key;
  s.default_value = std::move(default_value);
  s.doc = doc;
  if (*unit) s.doc += std::string(", ") + unit;
  switch (type) {
    case FieldType::Number: s.type = ParamType::Number; break;
    case FieldType::Integer: s.type = ParamType::Integer; break;
    case FieldType::Bool: s.type = ParamType::Bool; break;
    case FieldType::Choice: s.type = ParamType::String; break;
    case FieldType::Color: s.type = ParamType::Color; break;
    case FieldType::Text: s.type = ParamType::String; break;
  }
  if (type == FieldType::Number || type == FieldType::Integer || type == FieldType::Color) {
    s.min = range.min;
    s.max = range.max;
    s.min_exclusive = range.min_open;
    s.max_exclusive = range.max_open;
    if (type != FieldType::Color && (std::isfinite(range.min) || std::isfinite(range.max))) s.doc += "; " + range.text();
  }
  for (const auto& c : choices) s.choices.emplace_back(c.name);
  return s;
}

const ParamValue& ParamSet::get(const std::string& key) const {
  auto it = m_values.find(key);
  INKWELL_CHECK(it != m_values.end(), "parameter '" + key + "' was not resolved");
  return it->second;
}

double ParamSet::number(const std::string& key) const {
  const auto* d = std::get_if<double>(&get(key));
  INKWELL_CHECK(d, "parameter '" + key + "' is not a number");
  return *d;
}

bool ParamSet::flag(const std::string& key) const {
  const auto* b = std::get_if<bool>(&get(key));
  INKWELL_CHECK(b, "parameter '" + key + "' is not a bool");
  return *b;
}

const std::string& ParamSet::text(const std::string& key) const {
  const auto* s = std::get_if<std::string>(&get(key));
  INKWELL_CHECK(s, "parameter '" + key + "' is not a string");
  return *s;
}

const std::vector<double>& ParamSet::color(const std::string& key) const {
  const auto* v = std::get_if<std::vector<double>>(&get(key));
  INKWELL_CHECK(v, "parameter '" + key + "' is not a color");
  return *v;
}

}  // namespace inkwell::compositor
