// "Did you mean ...?" for misspelled keys, node types and ports (private).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace inkwell::compositor::detail {

inline size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// " (did you mean \"x\"?)" when a candidate is within a third of the word's length, else the list.
inline std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = word.size() / 3 + 1;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d <= best_d) {
      best_d = d;
      best = c;
    }
  }
  if (!best.empty()) return " (did you mean \"" + best + "\"?)";
  std::string list;
  for (const auto& c : candidates) list += (list.empty() ? "" : ", ") + c;
  return " (expected one of: " + list + ")";
}

}  // namespace inkwell::compositor::detail
