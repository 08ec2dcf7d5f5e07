// Private to inkwell_fur: the checks and counters that textures.cpp, strands.cpp and
// load_shell_stack.cpp share.
#pragma once

#include <inkwell/fur/fur_textures.h>

#include <cstdint>
#include <sstream>
#include <string>

namespace inkwell::fur::detail {

/// "field = value: must be in range" as a Usage error (value printed as given, NaN as "nan").
template <class T>
Status out_of_range(const std::string& field, T value, const char* range) {
  std::ostringstream s;
  s << field << " = " << value << ": must be in " << range;
  return Status::usage_error(s.str());
}

/// Usage error unless `s` is a well-formed strand set (sizes agree, every value in its range).
/// Zero strands on a valid tile is fine: bald skin. O(strands).
Status validate_strands(const Strands& s);

/// The counters behind texture_stats(); relaxed atomics, safe from any thread.
void count_shell_levels(std::uint64_t n);
void count_fin_textures(std::uint64_t n);

}  // namespace inkwell::fur::detail
