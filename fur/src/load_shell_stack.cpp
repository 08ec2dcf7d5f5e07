// load_shell_stack: shell textures painted or rendered elsewhere, one image file per level.
//
// gbuffer's image reader (image_read.h) returns one coverage channel, and shells need RGBA, so
// this file talks to OpenImageIO itself (PRIVATE to inkwell_fur), by the same rules as that
// reader: first subimage, data window, integer samples scaled to [0, 1] with no colour decode
// (values are taken as stored), NaN/Inf -> 0. Alpha comes out straight: PNG is opened with
// oiio:UnassociatedAlpha (OIIO would premultiply it otherwise), and a file that declares
// associated alpha (EXR, most TIFF) is divided by its alpha.
#include "fur_internal.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <new>

namespace inkwell::fur {

namespace {

constexpr int kMaxSide = 4096;          // as StrandParams.texture_size: guards absurd headers
constexpr std::size_t kMaxLevels = 513; // the skin + shell_stack's 512 shells

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? "unknown error" : s;
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

float finite_or_zero(float v) { return std::isfinite(v) ? v : 0.0f; }

/// One level as straight RGBA; `side` = 0 for level 0 (any square size), else the size it must have.
Expected<PlaneF> read_level(const std::string& path, int side, const std::string& first) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) return Status::input_error(path + ": cannot open as an image: " + one_line(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  const int w = spec.width, h = spec.height, nch = spec.nchannels;
  if (w <= 0 || h <= 0 || nch <= 0 || w > kMaxSide || h > kMaxSide)
    return Status::input_error(path + ": unusable size " + size_text(w, h) + "x" + std::to_string(nch) +
                               " (shell textures are at most " + std::to_string(kMaxSide) + " texels a side)");
  if (w != h) return Status::input_error(path + ": " + size_text(w, h) + " is not square (shells are square tiles)");
  if (side != 0 && w != side)
    return Status::input_error(path + ": " + size_text(w, h) + ", expected " + size_text(side, side) +
                               " as level 0 (" + first + ")");
  std::vector<float> raw(static_cast<size_t>(w) * h * nch);
  if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, raw.data()))
    return Status::input_error(path + ": cannot decode: " + one_line(in->geterror()));
  in->close();

  // Colour channels: the first (up to 3) that are not alpha; one colour channel is grey.
  const int alpha = spec.alpha_channel >= 0 && spec.alpha_channel < nch ? spec.alpha_channel : -1;
  int colour[3] = {0, 0, 0}, ncolour = 0;
  for (int c = 0; c < nch && ncolour < 3; ++c)
    if (c != alpha) colour[ncolour++] = c;
  const bool premultiplied = alpha >= 0 && spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 0;

  PlaneF out(w, h, 4);
  for (size_t p = 0; p < out.pixel_count(); ++p) {
    const float* src = &raw[p * static_cast<size_t>(nch)];
    float* dst = &out.data[p * 4];
    float a = alpha >= 0 ? finite_or_zero(src[alpha]) : 1.0f;
    a = std::clamp(a, 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c) {
      float v = ncolour == 0 ? 1.0f : finite_or_zero(src[colour[ncolour >= 3 ? c : 0]]);
      if (premultiplied) v = a > 0 ? v / a : 0.0f;
      dst[c] = finite_or_zero(v);
    }
    dst[3] = a;
  }
  return out;
}

}  // namespace

Status load_shell_stack(const std::vector<std::string>& files, std::vector<PlaneF>& out) {
  if (files.size() < 2 || files.size() > kMaxLevels)
    return Status::usage_error("load_shell_stack: " + std::to_string(files.size()) +
                               " files given, need 2 to 513 (level 0 = the skin, then one per shell)");
  try {
    std::vector<PlaneF> stack;
    stack.reserve(files.size());
    for (const std::string& path : files) {
      auto level = read_level(path, stack.empty() ? 0 : stack.front().width, files.front());
      if (!level) return level.status();
      stack.push_back(std::move(*level));
    }
    out = std::move(stack);
  } catch (const std::bad_alloc&) {
    return Status::input_error("load_shell_stack: out of memory while reading " + std::to_string(files.size()) +
                               " levels");
  } catch (const std::exception& e) {
    return Status::input_error("load_shell_stack: " + one_line(e.what()));
  }
  detail::count_shell_levels(files.size());
  return {};
}

}  // namespace inkwell::fur
