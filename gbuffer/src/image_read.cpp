// read_line_image: an image file as ink coverage, by ink_score.py's load_ink rule.
//
// The script takes two roads and so do we, to get the same floats bit for bit:
//  - no channel and not .exr: cv2.imread, integer samples divided by 255 / 65535 in
//    float32 (read here in the native integer type and divided the same way);
//  - a channel, or .exr: oiiotool converts to float (OIIO's own conversion, which we
//    get by asking OIIO for float), then cv2 opens that float TIFF.
// OpenCV hands colour over as BGR, so the script's mean of the first 3 channels is
// ((c2 + c1) + c0) / 3 in float32; we sum in that order too.
#include <inkwell/gbuffer/image_read.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <new>
#include <sstream>
#include <vector>

namespace inkwell::gbuffer {
namespace {

constexpr std::uint64_t kMaxValues = 1ull << 31;  // 8 GiB of float samples

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? "unknown error" : s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

float finite_or(float v) {
  if (std::isnan(v)) return 0.0f;
  if (std::isinf(v)) return v > 0 ? 1.0f : 0.0f;
  return v;
}

/// All samples of subimage 0 as float: integers divided in float32 (`divide`), else OIIO's conversion.
Expected<std::vector<float>> read_samples(const std::string& path, OIIO::ImageInput& in, const OIIO::ImageSpec& spec,
                                          bool divide) {
  const size_t n = static_cast<size_t>(spec.width) * spec.height * spec.nchannels;
  std::vector<float> out(n);
  const OIIO::TypeDesc native = spec.format;
  auto fail = [&]() { return Status::input_error(path + ": cannot decode: " + one_line(in.geterror())); };
  if (divide && (native == OIIO::TypeDesc::UINT8 || native == OIIO::TypeDesc::UINT16)) {
    const bool u8 = native == OIIO::TypeDesc::UINT8;
    const float scale = u8 ? 255.0f : 65535.0f;
    if (u8) {
      std::vector<std::uint8_t> raw(n);
      if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) return fail();
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(raw[i]) / scale;
    } else {
      std::vector<std::uint16_t> raw(n);
      if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, raw.data())) return fail();
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(raw[i]) / scale;
    }
    return out;
  }
  if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.data())) return fail();
  return out;
}

/// Channel indices named by `channel` (comma list); Usage error listing the file's channels.
Expected<std::vector<int>> pick_channels(const std::string& path, const OIIO::ImageSpec& spec,
                                         const std::string& channel) {
  std::vector<int> picked;
  std::stringstream ss(channel);
  std::string name;
  while (std::getline(ss, name, ',')) {
    auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), name);
    if (name.empty() || it == spec.channelnames.end()) {
      return Status::usage_error(path + ": no channel \"" + name + "\" (channels: " + join(spec.channelnames) + ")");
    }
    picked.push_back(static_cast<int>(it - spec.channelnames.begin()));
  }
  if (picked.empty()) return Status::usage_error(path + ": empty channel list");
  return picked;
}

}  // namespace

Expected<PlaneF> read_line_image(const std::string& path, const std::string& channel) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return Status::input_error(path + ": cannot open as an image: " + one_line(OIIO::geterror()));
    const OIIO::ImageSpec spec = in->spec();
    const std::uint64_t values = static_cast<std::uint64_t>(spec.width) * spec.height * spec.nchannels;
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || values > kMaxValues) {
      return Status::input_error(path + ": unusable size " + std::to_string(spec.width) + "x" +
                                 std::to_string(spec.height) + "x" + std::to_string(spec.nchannels));
    }
    const bool via_oiiotool = !channel.empty() || ends_with(lower(path), ".exr");
    std::vector<int> chans;
    if (!channel.empty()) {
      auto picked = pick_channels(path, spec, channel);
      if (!picked) return picked.status();
      chans = std::move(*picked);
    } else {
      for (int c = 0; c < spec.nchannels; ++c) chans.push_back(c);
    }
    const bool png = lower(in->format_name()) == "png";
    auto samples = read_samples(path, *in, spec, !via_oiiotool);
    if (!samples) return samples.status();
    in->close();

    // Which samples make the coverage (see image_read.h).
    const int n = static_cast<int>(chans.size());
    int single = -1;  // one channel taken as is
    if (channel.empty() && n == 4) single = chans[3];
    else if (channel.empty() && n == 2) single = png ? chans[1] : chans[0];  // cv2: PNG grey+alpha opens as BGRA
    else if (n < 3) single = chans[0];
    const size_t stride = static_cast<size_t>(spec.nchannels);
    PlaneF out(spec.width, spec.height, 1, 0.0f);
    const std::vector<float>& s = *samples;
    for (size_t i = 0; i < out.data.size(); ++i) {
      const float* px = &s[i * stride];
      const float v = single >= 0 ? px[single] : ((px[chans[2]] + px[chans[1]]) + px[chans[0]]) / 3.0f;
      out.data[i] = finite_or(v);
    }
    return out;
  } catch (const std::bad_alloc&) {
    return Status::input_error(path + ": out of memory while reading");
  } catch (const std::exception& e) {
    return Status::input_error(path + ": cannot read: " + one_line(e.what()));
  }
}

}  // namespace inkwell::gbuffer
