// Node parameters: typed values, their declared specs, and the resolved set a
// node's run function reads.
//
// A graph carries raw values (from JSON, from --set, or set in code); compile()
// checks each against its node type's ParamSpec (known key, right type, in range)
// and fills every missing key from its default, so a node never sees an unknown
// or out-of-range value.
#pragma once

#include <inkwell/gbuffer/fields.h>
#include <inkwell/gbuffer/status.h>

#include <limits>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace inkwell::compositor {

enum class ParamType { Number, Integer, Bool, String, Color };
const char* to_string(ParamType type);

/// Number/Integer -> double, Bool -> bool, String -> std::string, Color -> 3 doubles.
using ParamValue = gbuffer::FieldValue;

/// Human-readable form, as a user would type it (for messages and --help).
std::string format_param(const ParamValue& value);

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::Number;
  ParamValue default_value = 0.0;
  std::string doc;  ///< one line with the unit and the range
  double min = -std::numeric_limits<double>::infinity();  ///< numbers: allowed range
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  ///< strings: allowed values (empty = any)
  bool required = false;             ///< strings: must be set and non-empty
};

/// Check `value` against `spec`; the message names the key, the value and what was expected.
Status check_param(const ParamSpec& spec, const ParamValue& value);

/// Parse a --set value string as the spec's type ("0.5", "true", "sobel5", "0,0,0").
Expected<ParamValue> parse_param_text(const ParamSpec& spec, const std::string& text);

/// The resolved parameters of one node: every declared key present, all checked.
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(std::map<std::string, ParamValue> values) : m_values(std::move(values)) {}
  double number(const std::string& key) const;
  bool flag(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  const std::vector<double>& color(const std::string& key) const;
  const ParamValue& value(const std::string& key) const { return get(key); }
  const std::map<std::string, ParamValue>& values() const { return m_values; }

 private:
  const ParamValue& get(const std::string& key) const;
  std::map<std::string, ParamValue> m_values;
};

/// The spec of one descriptor field (gbuffer/fields.h): its key and type (Choice and Text are
/// strings), the default read from `defaults`, the range, the choices, and the doc line
/// "<doc>[, <unit>][; <range>]" that `inkwell nodes` prints.
ParamSpec field_spec(const char* key, gbuffer::FieldType type, const gbuffer::FieldRange& range, const char* unit,
                     const char* doc, const std::vector<gbuffer::FieldChoice>& choices, ParamValue default_value);

/// The specs of every field of `table`, in its order; defaults from `defaults`.
template <class S>
std::vector<ParamSpec> param_specs(const gbuffer::FieldTable<S>& table, const S& defaults = S{}) {
  std::vector<ParamSpec> out;
  for (const auto& f : table)
    out.push_back(field_spec(f.key, f.type, f.range, f.unit, f.doc, f.choices, f.get(defaults)));
  return out;
}

/// `s` with every field of `table` set from `p` (compile() resolved and checked each key).
template <class S>
S fill_params(const ParamSet& p, const gbuffer::FieldTable<S>& table, S s = S{}) {
  for (const auto& f : table) f.set(s, p.value(f.key));
  return s;
}

}  // namespace inkwell::compositor
