// Parameter descriptors: one table per parameter struct, one line per field (key, range, unit,
// doc; the default is the struct's own member initializer), read by everything that needs to
// know a parameter: the struct's validate() (validate_fields), a node's parameter specs, JSON
// and --set parsing, `inkwell nodes` (compositor's param_specs / fill_params). STYLE.md §9.
//
// A table is a FieldTable<S>: built once (a function-local static), each Field reaching its
// member through a member pointer (or two, for a member of a member). Values cross the table as
// FieldValue: numbers (Number, Integer) as double, Bool as bool, Choice (an enum) and Text as
// the string, Color as 3 doubles. Ranges are checked in double (NaN and +-Inf never pass).
#pragma once

#include <inkwell/gbuffer/status.h>

#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace inkwell::gbuffer {

enum class FieldType { Number, Integer, Bool, Choice, Color, Text };

/// Number/Integer -> double, Bool -> bool, Choice/Text -> std::string, Color -> 3 doubles.
using FieldValue = std::variant<double, bool, std::string, std::vector<double>>;

/// An interval of finite values; each end open or closed (an infinite end: no bound).
struct FieldRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  /// Finite and inside (NaN and +-Inf are outside every range).
  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (min_open ? !(v > min) : !(v >= min)) return false;
    return max_open ? v < max : v <= max;
  }
  /// "[0.5, 64]", "(0, 10]", "[0, 1e30)".
  std::string text() const;
};
inline constexpr FieldRange closed(double lo, double hi) { return {lo, hi, false, false}; }
inline constexpr FieldRange open(double lo, double hi) { return {lo, hi, true, true}; }
inline constexpr FieldRange open_closed(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
inline constexpr FieldRange closed_open(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)

/// Largest colour component a parameter accepts (the largest half float: what a half EXR holds).
/// A bound, not only finiteness: a product of two accepted colours (light x k_d) stays finite,
/// and Inf x coverage 0 would be NaN.
inline constexpr double kMaxColor = 65504;
/// The range of every colour component: [0, kMaxColor].
inline constexpr FieldRange kColorRange = closed(0, kMaxColor);

/// A value as messages print it: ostream's default form ("0.25", "1e+30", "nan").
inline std::string field_number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A range end as written in a range: "1e30", not "1e+30".
inline std::string field_bound_text(double v) {
  std::string s = field_number_text(v);
  if (std::isfinite(v) && std::stod(s) != v) {  // 6 digits lose it: as many as it takes
    std::ostringstream exact;
    exact.precision(17);
    exact << v;
    s = exact.str();
  }
  const auto e = s.find("e+");
  if (e != std::string::npos) {
    size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') ++digits;
    s = s.substr(0, e + 1) + s.substr(digits);
  }
  return s;
}

inline std::string FieldRange::text() const {
  return (min_open ? "(" : "[") + field_bound_text(min) + ", " + field_bound_text(max) + (max_open ? ")" : "]");
}

/// One enum value and its name.
struct FieldChoice {
  const char* name;
  int value;
};

/// The choices of enum values that have a to_string(E) (found by argument-dependent lookup).
template <class E>
std::vector<FieldChoice> choices_of(std::initializer_list<E> values) {
  std::vector<FieldChoice> out;
  for (E e : values) out.push_back({to_string(e), static_cast<int>(e)});
  return out;
}

template <class S>
struct Field {
  const char* key = "";
  FieldType type = FieldType::Number;
  FieldRange range;                  ///< Number, Integer, and each Color component
  const char* unit = "";             ///< "px", "degrees", ...; "" = none (or in the doc)
  const char* doc = "";              ///< one line, without the range and unit (they are added)
  std::vector<FieldChoice> choices;  ///< Choice: the names, in the order they are listed
  std::function<FieldValue(const S&)> get;         ///< Choice: "" for a value outside the choices
  std::function<void(S&, const FieldValue&)> set;  ///< a value of get's kind (checked by the caller)
  std::function<int(const S&)> raw;                ///< Choice: the enum's integer (for messages)
};
template <class S>
using FieldTable = std::vector<Field<S>>;

namespace detail {

// ref(s): the field inside s, for a const or a mutable s.
template <class S, class T, class Ref>
Field<S> field_of(const char* key, FieldType type, FieldRange range, const char* unit, const char* doc, Ref ref) {
  Field<S> f;
  f.key = key;
  f.type = type;
  f.range = range;
  f.unit = unit;
  f.doc = doc;
  if constexpr (std::is_same_v<T, bool>) {
    f.get = [ref](const S& s) { return FieldValue{ref(s)}; };
    f.set = [ref](S& s, const FieldValue& v) { ref(s) = std::get<bool>(v); };
  } else if constexpr (std::is_arithmetic_v<T>) {
    f.get = [ref](const S& s) { return FieldValue{static_cast<double>(ref(s))}; };
    f.set = [ref](S& s, const FieldValue& v) { ref(s) = static_cast<T>(std::get<double>(v)); };
  } else if constexpr (std::is_same_v<T, std::string>) {
    f.get = [ref](const S& s) { return FieldValue{ref(s)}; };
    f.set = [ref](S& s, const FieldValue& v) { ref(s) = std::get<std::string>(v); };
  } else {  // std::array<float or double, 3>
    f.get = [ref](const S& s) {
      const auto& c = ref(s);
      return FieldValue{std::vector<double>{c[0], c[1], c[2]}};
    };
    f.set = [ref](S& s, const FieldValue& v) {
      const auto& c = std::get<std::vector<double>>(v);
      auto& out = ref(s);
      for (size_t i = 0; i < 3; ++i) out[i] = static_cast<typename T::value_type>(c[i]);
    };
  }
  return f;
}

template <class S, class T>
auto member_ref(T S::*m) {
  return [m](auto& s) -> auto& { return s.*m; };
}
template <class S, class M, class T>
auto member_ref(M S::*outer, T M::*inner) {
  return [outer, inner](auto& s) -> auto& { return (s.*outer).*inner; };
}

template <class S, class E, class Ref>
Field<S> choice_of(const char* key, std::vector<FieldChoice> choices, const char* doc, Ref ref) {
  Field<S> f;
  f.key = key;
  f.type = FieldType::Choice;
  f.doc = doc;
  f.choices = choices;
  f.get = [ref, choices](const S& s) {
    for (const auto& c : choices)
      if (c.value == static_cast<int>(ref(s))) return FieldValue{std::string(c.name)};
    return FieldValue{std::string()};
  };
  f.set = [ref, choices](S& s, const FieldValue& v) {
    for (const auto& c : choices)
      if (std::get<std::string>(v) == c.name) ref(s) = static_cast<E>(c.value);
  };
  f.raw = [ref](const S& s) { return static_cast<int>(ref(s)); };
  return f;
}

}  // namespace detail

/// A float, double or integer field (integers: Integer, whole numbers only).
template <class S, class T>
Field<S> number_field(const char* key, T S::*m, FieldRange range, const char* unit, const char* doc) {
  const FieldType type = std::is_integral_v<T> ? FieldType::Integer : FieldType::Number;
  return detail::field_of<S, T>(key, type, range, unit, doc, detail::member_ref(m));
}
/// A number inside a member struct: number_field("seed", &FurPassParams::strands, &StrandParams::seed, ...).
template <class S, class M, class T>
Field<S> number_field(const char* key, M S::*outer, T M::*inner, FieldRange range, const char* unit,
                      const char* doc) {
  const FieldType type = std::is_integral_v<T> ? FieldType::Integer : FieldType::Number;
  return detail::field_of<S, T>(key, type, range, unit, doc, detail::member_ref(outer, inner));
}
template <class S>
Field<S> bool_field(const char* key, bool S::*m, const char* doc) {
  return detail::field_of<S, bool>(key, FieldType::Bool, {}, "", doc, detail::member_ref(m));
}
template <class S, class M>
Field<S> bool_field(const char* key, M S::*outer, bool M::*inner, const char* doc) {
  return detail::field_of<S, bool>(key, FieldType::Bool, {}, "", doc, detail::member_ref(outer, inner));
}
/// An enum field named by strings: the names and values it may take.
template <class S, class E>
Field<S> choice_field(const char* key, E S::*m, std::vector<FieldChoice> choices, const char* doc) {
  return detail::choice_of<S, E>(key, std::move(choices), doc, detail::member_ref(m));
}
/// A std::array<float, 3> (or double) colour or direction; each component in `range`.
template <class S, class C>
Field<S> color_field(const char* key, C S::*m, FieldRange range, const char* doc) {
  return detail::field_of<S, C>(key, FieldType::Color, range, "", doc, detail::member_ref(m));
}
template <class S, class M, class C>
Field<S> color_field(const char* key, M S::*outer, C M::*inner, FieldRange range, const char* doc) {
  return detail::field_of<S, C>(key, FieldType::Color, range, "", doc, detail::member_ref(outer, inner));
}
template <class S>
Field<S> text_field(const char* key, std::string S::*m, const char* doc) {
  return detail::field_of<S, std::string>(key, FieldType::Text, {}, "", doc, detail::member_ref(m));
}

/// An inner struct's field as a field of the struct that holds it in `outer` (same key).
template <class S, class M>
Field<S> nested_field(M S::*outer, const Field<M>& f) {
  Field<S> g;
  g.key = f.key, g.type = f.type, g.range = f.range, g.unit = f.unit, g.doc = f.doc, g.choices = f.choices;
  g.get = [outer, get = f.get](const S& s) { return get(s.*outer); };
  g.set = [outer, set = f.set](S& s, const FieldValue& v) { set(s.*outer, v); };
  if (f.raw) g.raw = [outer, raw = f.raw](const S& s) { return raw(s.*outer); };
  return g;
}

/// The fields of an inner table as fields of the struct that holds it in `outer` (same keys).
template <class S, class M>
FieldTable<S> nested_fields(M S::*outer, const FieldTable<M>& inner) {
  FieldTable<S> out;
  for (const Field<M>& f : inner) out.push_back(nested_field(outer, f));
  return out;
}

/// The field of `table` with this key (a node exposing some of a struct's fields).
template <class S>
const Field<S>& pick_field(const FieldTable<S>& table, const char* key) {
  for (const Field<S>& f : table)
    if (std::string(f.key) == key) return f;
  INKWELL_CHECK(false, std::string("pick_field: no field ") + key);
  return table.front();
}

/// The fields of `table` named in `keys`, in that order.
template <class S>
FieldTable<S> pick_fields(const FieldTable<S>& table, std::initializer_list<const char*> keys) {
  FieldTable<S> out;
  for (const char* key : keys) out.push_back(pick_field(table, key));
  return out;
}

/// `f` under another key (and doc, when given): a node's name for a struct's field.
template <class S>
Field<S> renamed(Field<S> f, const char* key, const char* doc = nullptr) {
  f.key = key;
  if (doc) f.doc = doc;
  return f;
}

/// "a, b, c": the names of a Choice field.
template <class S>
std::string choice_names(const Field<S>& f) {
  std::string s;
  for (const auto& c : f.choices) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

/// Every field of s against its table: a Usage error "<prefix><key> = <value> is outside
/// <range>" (Choice: "... is not one of a, b"; Color: "<key> = (r, g, b) has a component outside
/// <range>") for the first field that fails, in table order. Bool and Text always pass. O(fields).
template <class S>
Status validate_fields(const S& s, const FieldTable<S>& table, const std::string& prefix) {
  for (const Field<S>& f : table) {
    const std::string name = prefix + f.key;
    switch (f.type) {
      case FieldType::Number:
      case FieldType::Integer: {
        const double v = std::get<double>(f.get(s));
        if (!f.range.contains(v)) {
          const std::string value = f.type == FieldType::Integer && std::isfinite(v)
                                        ? std::to_string(static_cast<long long>(v))
                                        : field_number_text(v);
          return Status::usage_error(name + " = " + value + " is outside " + f.range.text());
        }
        break;
      }
      case FieldType::Choice:
        if (std::get<std::string>(f.get(s)).empty())
          return Status::usage_error(name + " = " + std::to_string(f.raw(s)) + " is not one of " + choice_names(f));
        break;
      case FieldType::Color: {
        const auto c = std::get<std::vector<double>>(f.get(s));
        for (double v : c) {
          if (!f.range.contains(v)) {
            return Status::usage_error(name + " = (" + field_number_text(c[0]) + ", " + field_number_text(c[1]) + ", " +
                                       field_number_text(c[2]) + ") has a component outside " + f.range.text());
          }
        }
        break;
      }
      case FieldType::Bool:
      case FieldType::Text: break;
    }
  }
  return {};
}

}  // namespace inkwell::gbuffer
