// "Did you mean ...?" for misspelled keys, node types, ports and OBJ groups: one helper for
// every module's error messages (header-only, no dependencies).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace inkwell {

/// Levenshtein distance (insert, delete, substitute cost 1). O(|a| |b|).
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

/// " (did you mean \"x\"?)" for the closest candidate within a third of the word's length
/// (a candidate that starts with a word of 3+ letters wins: "fov" -> "fov_y_deg", not
/// "far"), else " (expected one of: a, b, c)".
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
  if (word.size() >= 3) {
    for (const auto& c : candidates) {
      if (c.size() > word.size() && c.compare(0, word.size(), word) == 0) {
        best = c;
        break;
      }
    }
  }
  if (!best.empty()) return " (did you mean \"" + best + "\"?)";
  std::string list;
  for (const auto& c : candidates) list += (list.empty() ? "" : ", ") + c;
  return " (expected one of: " + list + ")";
}

}  // namespace inkwell
