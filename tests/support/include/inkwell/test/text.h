// Text checks for error-message tests.
#pragma once

#include <string>

namespace inkwell::test {

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace inkwell::test
