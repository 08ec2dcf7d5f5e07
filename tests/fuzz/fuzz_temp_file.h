// A per-process scratch folder for fuzz targets whose code under test opens a path (the scene
// and camera readers): each input is written there under a fixed name, overwritten by the next.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace inkwell::fuzz {

// The folder's name, in a buffer with no destructor: the exit handler runs after the statics
// made later (the path itself) are gone.
inline char* scratch_name() {
  static char name[4096];
  return name;
}

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("inkwell_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::snprintf(scratch_name(), 4096, "%s", d.c_str());
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_name(), ec);
    });
    return d;
  }();
  return dir;
}

/// Writes `size` bytes to scratch_dir()/name; returns the path.
inline std::string write_scratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace inkwell::fuzz
