// Test helpers: a scratch folder per test and a small EXR writer (through
// OIIO directly) for synthetic files with chosen parts, windows and types.
#pragma once

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/test/scratch_dir.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

namespace inkwell::test {

/// One part of a synthetic EXR. value(channel, x, y) gets absolute data-window coordinates.
struct TestPart {
  std::string name = "part";
  int width = 4, height = 3;        ///< data window size
  int x = 0, y = 0;                 ///< data window origin
  int full_width = -1, full_height = -1, full_x = 0, full_y = 0;  ///< display window (-1 = data window)
  std::vector<std::string> channels = {"R", "G", "B", "A"};
  OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT;  ///< HALF, FLOAT or UINT for all channels
  int tile = 0;                                 ///< tile size, 0 = scanline
  std::string compression = "zip";              ///< OIIO's name: "zip", "dwaa", "b44", "pxr24", ...
  std::vector<std::pair<std::string, std::string>> attributes;  ///< string header attributes
  std::function<float(int c, int x, int y)> value = [](int c, int x, int y) {
    return static_cast<float>(c + 10 * x + 100 * y);
  };
};

/// Writes `parts` as one (multi-part if >1) EXR. Returns "" or the OIIO error.
inline std::string write_exr(const std::string& path, const std::vector<TestPart>& parts) {
  std::vector<OIIO::ImageSpec> specs;
  for (const TestPart& p : parts) {
    OIIO::ImageSpec s(p.width, p.height, static_cast<int>(p.channels.size()), p.type);
    s.channelnames = p.channels;
    s.alpha_channel = -1;
    s.x = p.x;
    s.y = p.y;
    s.full_x = p.full_x;
    s.full_y = p.full_y;
    s.full_width = p.full_width < 0 ? p.width : p.full_width;
    s.full_height = p.full_height < 0 ? p.height : p.full_height;
    if (p.full_width < 0) {
      s.full_x = p.x;
      s.full_y = p.y;
    }
    if (p.tile) {
      s.tile_width = s.tile_height = p.tile;
    }
    s.attribute("oiio:subimagename", p.name);
    s.attribute("name", p.name);
    s.attribute("compression", p.compression);
    for (const auto& [name, value] : p.attributes) s.attribute(name, value);
    specs.push_back(s);
  }
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) return "no openexr writer";
  if (!out->open(path, static_cast<int>(specs.size()), specs.data())) return out->geterror();
  for (size_t i = 0; i < parts.size(); ++i) {
    const TestPart& p = parts[i];
    if (i > 0 && !out->open(path, specs[i], OIIO::ImageOutput::AppendSubimage)) return out->geterror();
    const int n = static_cast<int>(p.channels.size());
    std::vector<float> f(static_cast<size_t>(p.width) * p.height * n);
    std::vector<std::uint32_t> u(f.size());
    for (int y = 0; y < p.height; ++y) {
      for (int x = 0; x < p.width; ++x) {
        for (int c = 0; c < n; ++c) {
          const size_t i2 = (static_cast<size_t>(y) * p.width + x) * n + c;
          f[i2] = p.value(c, p.x + x, p.y + y);
          // Only uint parts use u (ids >= 0); a float part may hold negative values.
          if (p.type == OIIO::TypeDesc::UINT) u[i2] = static_cast<std::uint32_t>(f[i2]);
        }
      }
    }
    const bool ok = p.type == OIIO::TypeDesc::UINT ? out->write_image(OIIO::TypeDesc::UINT, u.data())
                                                    : out->write_image(OIIO::TypeDesc::FLOAT, f.data());
    if (!ok) return out->geterror();
  }
  if (!out->close()) return out->geterror();
  return "";
}

/// The notes of `gb` that are warnings (they start "warning: "; the CLI prints them on stderr).
inline std::vector<std::string> warnings_of(const inkwell::gbuffer::GBuffer& gb) {
  std::vector<std::string> w;
  for (const auto& n : gb.notes)
    if (n.rfind("warning: ", 0) == 0) w.push_back(n);
  return w;
}

/// Sets max.x / max.y of the second "displayWindow" box2i attribute in the file (little endian).
inline bool patch_second_display_window(const std::string& path, int max_x, int max_y) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string key("displayWindow\0box2i\0", 20);
  size_t at = bytes.find(key);
  if (at == std::string::npos) return false;
  at = bytes.find(key, at + 1);
  if (at == std::string::npos) return false;
  const size_t box = at + key.size() + 4;  // skip the int32 size
  if (box + 16 > bytes.size()) return false;
  std::memcpy(&bytes[box + 8], &max_x, 4);
  std::memcpy(&bytes[box + 12], &max_y, 4);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return true;
}

}  // namespace inkwell::test
