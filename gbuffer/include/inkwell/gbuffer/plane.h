// Plane<T>: a dense 2D image of `channels` interleaved values per pixel.
//
// Row 0 is the top row (the EXR/PNG convention). Pixel (x, y) channel c lives
// at data[(y * width + x) * channels + c]. Planes own their memory; a 0x0 plane
// is "absent". No OpenCV or OIIO type appears here so that a renderer can fill
// planes from its own buffers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace inkwell {

template <class T>
struct Plane {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Plane() = default;
  Plane(int w, int h, int c = 1, T fill = T{})
      : width(w), height(h), channels(c), data(static_cast<size_t>(w) * h * c, fill) {}

  bool empty() const { return data.empty(); }
  size_t pixel_count() const { return static_cast<size_t>(width) * height; }
  size_t bytes() const { return data.size() * sizeof(T); }
  bool same_size(int w, int h) const { return width == w && height == h; }

  T* row(int y) { return data.data() + static_cast<size_t>(y) * width * channels; }
  const T* row(int y) const { return data.data() + static_cast<size_t>(y) * width * channels; }
  T& at(int x, int y, int c = 0) { return data[(static_cast<size_t>(y) * width + x) * channels + c]; }
  const T& at(int x, int y, int c = 0) const {
    return data[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

using PlaneF = Plane<float>;
using Mask = Plane<std::uint8_t>;  ///< 1 channel, 0 or 1

}  // namespace inkwell
