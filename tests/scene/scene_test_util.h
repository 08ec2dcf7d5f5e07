// Test helpers for the scene module: a scratch folder per test and text files in it.
#pragma once

#include <inkwell/test/scratch_dir.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace inkwell::test {

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace inkwell::test
