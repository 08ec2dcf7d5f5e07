// write_image / write_exr_layers: encode, write to a temporary file in the
// target folder (anonymous where the file system allows: output_file.h), put it
// at the target on success. A failure, or a kill mid-write, leaves whatever was
// at the target untouched and no temporary file behind.
#include "output_file.h"
#include "srgb8.h"

#include <inkwell/gbuffer/exr_io.h>

#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <new>
#include <set>
#include <type_traits>

namespace inkwell::gbuffer {

namespace {

enum class Format { Exr, Png, Tiff };

struct Target {
  Format format;
  const char* oiio_name;  ///< OIIO plugin; passed explicitly because the temp name has no useful extension
  /// Written through OutputFile's IOProxy (every write checked by us). Not TIFF: OIIO 2.4's TIFF
  /// writer never reads through a proxy, and the TIFFSetDirectory(0) it does after adding the
  /// Exif directory (our sRGB tag) then leaves a file whose first IFD offset is 0 (unreadable,
  /// "missing required ImageLength"). So libtiff writes by name and the result is read back.
  bool through_proxy;
};

Expected<Target> target_for(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".exr") return Target{Format::Exr, "openexr", true};
  if (ext == ".png") return Target{Format::Png, "png", true};
  if (ext == ".tif" || ext == ".tiff") return Target{Format::Tiff, "tiff", false};
  return Status::usage_error(path + ": unknown image extension \"" + ext + "\" (use .exr, .png, .tif or .tiff)");
}

Expected<SampleType> resolve_type(const std::string& path, Format f, SampleType t) {
  const bool exr = f == Format::Exr;
  if (t == SampleType::Auto) return exr ? SampleType::Half : SampleType::U8;
  const bool float_type = t == SampleType::Half || t == SampleType::Float;
  if (exr != float_type) {
    return Status::usage_error(path + (exr ? ": EXR takes half or float samples, not 8/16-bit integers"
                                           : ": PNG/TIFF take 8- or 16-bit samples, not half/float"));
  }
  return t;
}

Status check_folder(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    return Status::input_error(path + ": output folder " + folder.string() + " does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    return Status::input_error(path + ": output folder " + folder.string() + " is not writable (" +
                               std::strerror(errno) + ")");  // EACCES vs EROFS: different fixes
  }
  if (fs::is_directory(path, ec)) return Status::input_error(path + ": is a directory");
  return {};
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? "unknown error" : s;
}

// "PATH: WHAT: CAUSE (OIIO's words)". The errno behind the failure is the cause where one is
// known: OIIO's own message rarely says why ("TIFFWriteScanline failed writing line y=96").
Status write_error(const std::string& path, const char* what, int err, const std::string& oiio) {
  std::string msg = path + ": " + what + ": ";
  if (err == 0) return Status::input_error(msg + one_line(oiio));
  msg += std::strerror(err);
  if (!oiio.empty()) msg += " (" + one_line(oiio) + ")";
  return Status::input_error(msg);
}

// libtiff ignores a failed write inside TIFFClose (the directory and tag data go last) and
// OIIO's close() cannot fail, so a TIFF written by name counts only once it reads back whole:
// its size, channels and every scanline, 64 rows at a time. Cost: one decode of the file.
bool reads_back(const std::string& name, const OIIO::ImageSpec& spec) {
  auto in = OIIO::ImageInput::open(name);
  if (!in) return false;
  const OIIO::ImageSpec& got = in->spec();
  if (got.width != spec.width || got.height != spec.height || got.nchannels != spec.nchannels) return false;
  constexpr int kRows = 64;
  std::vector<unsigned char> rows(spec.scanline_bytes() * kRows);
  for (int y = 0; y < spec.height; y += kRows) {
    const int end = std::min(y + kRows, spec.height);
    if (!in->read_scanlines(0, 0, y, end, 0, 0, spec.nchannels, spec.format, rows.data())) return false;
  }
  return true;
}

Status write_file(const std::string& path, const Target& target, const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
                  const void* data) {
  INKWELL_TRY(check_folder(path));
  Expected<std::unique_ptr<detail::OutputFile>> opened = detail::OutputFile::create(path);
  if (!opened) return opened.status();
  detail::OutputFile& file = **opened;  // not committed on any early return: the temporary goes away
  // The name OIIO is told: the real path where it only labels messages (proxy), else the
  // name of our temporary file.
  const std::string& name = target.through_proxy ? path : file.oiio_name();
  try {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(target.oiio_name);
    if (!out) return Status::internal_error(path + ": OIIO has no " + target.oiio_name + " writer: " + one_line(OIIO::geterror()));
    if (target.through_proxy && !out->set_ioproxy(file.proxy())) {
      return Status::internal_error(path + ": OIIO's " + target.oiio_name + " writer takes no IOProxy");
    }
    if (!out->open(name, spec)) return write_error(path, "cannot write", file.failure_errno(), out->geterror());
    if (!out->write_image(type, data)) {
      const std::string msg = out->geterror();
      out->close();
      return write_error(path, "write failed", file.failure_errno(), msg);
    }
    if (!out->close()) return write_error(path, "write failed on close", file.failure_errno(), out->geterror());
    out.reset();
    if (!target.through_proxy && !reads_back(name, spec)) {
      return write_error(path, "write failed on close", file.failure_errno(), "the file does not read back whole");
    }
  } catch (const std::bad_alloc&) {
    return Status::input_error(path + ": out of memory while writing");
  } catch (const std::exception& e) {
    return write_error(path, "write failed", file.failure_errno(), e.what());
  }
  // A short write OIIO did not notice (its PNG writer ignores them).
  if (file.write_errno() != 0) return write_error(path, "write failed", file.write_errno(), "");
  return file.commit();
}

Status check_plane(const std::string& path, const std::string& what, const PlaneF& plane) {
  if (plane.width <= 0 || plane.height <= 0) return Status::usage_error(path + ": " + what + " is empty");
  if (plane.channels != 1 && plane.channels != 4) {
    return Status::usage_error(path + ": " + what + " has " + std::to_string(plane.channels) +
                               " channels; only 1 (grey) or 4 (RGBA) can be written");
  }
  if (plane.data.size() != plane.pixel_count() * plane.channels) {
    return Status::usage_error(path + ": " + what + " holds the wrong number of values");
  }
  return {};
}

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0

// Integer samples for PNG/TIFF. RGBA: straight alpha, sRGB colour, linear alpha
// (alpha 0 -> colour 0). Grey: a coverage/mask value, written linearly (1 -> max).
template <class T>
std::vector<T> encode_integer(const PlaneF& img) {
  const double max = static_cast<double>(std::numeric_limits<T>::max());
  auto q = [max](double v) { return static_cast<T>(std::lround(v * max)); };
  std::vector<T> out(img.data.size());
  const size_t pixels = img.pixel_count();
  if (img.channels == 1) {
    for (size_t i = 0; i < pixels; ++i) out[i] = q(clamp01(img.data[i]));
    return out;
  }
  for (size_t i = 0; i < pixels; ++i) {
    const float* px = &img.data[i * 4];
    const float a = px[3];
    for (int c = 0; c < 3; ++c) {
      const float straight = (a > 0.0f && std::isfinite(a)) ? px[c] / a : 0.0f;
      if constexpr (std::is_same_v<T, std::uint8_t>) {
        out[i * 4 + c] = detail::srgb8(clamp01(straight));  // the same values, without pow
      } else {
        out[i * 4 + c] = q(detail::srgb_encode(clamp01(straight)));
      }
    }
    out[i * 4 + 3] = q(clamp01(a));
  }
  return out;
}

// Integer samples of straight RGBA floats already encoded for display (an OCIO transform's).
template <class T>
std::vector<T> quantize(const std::vector<float>& encoded) {
  const double max = static_cast<double>(std::numeric_limits<T>::max());
  std::vector<T> out(encoded.size());
  for (size_t i = 0; i < encoded.size(); ++i) out[i] = static_cast<T>(std::lround(clamp01(encoded[i]) * max));
  return out;
}

// Samples as a half EXR can hold them: beyond ±65504 (the largest half) a value would be written
// as Inf (a beauty pass with Blender's 1e10 background in it), so it saturates there. The
// samples come back unchanged when all fit, or in `scratch`, saturated.
constexpr float kHalfMax = 65504.0f;
const float* fitted_to(SampleType type, const std::vector<float>& samples, std::vector<float>& scratch) {
  if (type != SampleType::Half) return samples.data();
  const auto too_big = [](float v) { return !(v >= -kHalfMax && v <= kHalfMax); };
  if (std::none_of(samples.begin(), samples.end(), too_big)) return samples.data();
  scratch.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const float v = samples[i];
    scratch[i] = std::isnan(v) ? 0.0f : std::clamp(v, -kHalfMax, kHalfMax);
  }
  return scratch.data();
}

}  // namespace

Status write_image(const std::string& path, const PlaneF& image, const WriteParams& p) {
  Expected<Target> target = target_for(path);
  if (!target) return target.status();
  Expected<SampleType> type = resolve_type(path, target->format, p.type);
  if (!type) return type.status();
  INKWELL_TRY(check_plane(path, "image", image));

  const int nch = image.channels;
  if (target->format == Format::Exr && p.color.active()) {
    return Status::usage_error(path + ": an EXR output stays scene-linear; --display, --view and --colorspace apply "
                               "to PNG and TIFF outputs");
  }
  if (target->format == Format::Exr) {
    OIIO::ImageSpec spec(image.width, image.height, nch,
                         *type == SampleType::Float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
    spec.channelnames = nch == 1 ? std::vector<std::string>{"Y"} : std::vector<std::string>{"R", "G", "B", "A"};
    spec.alpha_channel = nch == 4 ? 3 : -1;
    spec.attribute("compression", "zip");
    for (const auto& [name, value] : p.attributes)
      if (!name.empty()) spec.attribute(name, value);
    std::vector<float> fitted;
    return write_file(path, *target, spec, OIIO::TypeDesc::FLOAT, fitted_to(*type, image.data, fitted));
  }
  if (p.png_compression < 0 || p.png_compression > 9) {
    return Status::usage_error(path + ": PNG compression " + std::to_string(p.png_compression) +
                               " is outside 0..9 (zlib's levels)");
  }
  const bool u16 = *type == SampleType::U16;
  OIIO::ImageSpec spec(image.width, image.height, nch, u16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
  if (target->format == Format::Png) spec.attribute("png:compressionLevel", p.png_compression);
  if (nch == 4) {
    spec.alpha_channel = 3;
    spec.attribute("oiio:ColorSpace", "sRGB");
    // Our samples are already straight; without this OIIO's PNG writer would
    // un-premultiply a second time and TIFF would be tagged associated.
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  try {
    if (nch == 4 && p.color.active()) {
      Expected<std::vector<float>> encoded = apply_color_output(image, p.color);
      if (!encoded) return encoded.status().with_context(path);
      spec.attribute("oiio:ColorSpace", p.color.colorspace.empty() ? p.color.display + "/" + p.color.view
                                                                   : p.color.colorspace);
      if (u16) {
        const std::vector<std::uint16_t> data = quantize<std::uint16_t>(*encoded);
        return write_file(path, *target, spec, OIIO::TypeDesc::UINT16, data.data());
      }
      const std::vector<std::uint8_t> data = quantize<std::uint8_t>(*encoded);
      return write_file(path, *target, spec, OIIO::TypeDesc::UINT8, data.data());
    }
    if (u16) {
      const std::vector<std::uint16_t> data = encode_integer<std::uint16_t>(image);
      return write_file(path, *target, spec, OIIO::TypeDesc::UINT16, data.data());
    }
    const std::vector<std::uint8_t> data = encode_integer<std::uint8_t>(image);
    return write_file(path, *target, spec, OIIO::TypeDesc::UINT8, data.data());
  } catch (const std::bad_alloc&) {
    return Status::input_error(path + ": out of memory while encoding");
  }
}

Status write_exr_layers(const std::string& path, const std::vector<std::pair<std::string, const PlaneF*>>& layers,
                        const WriteParams& p) {
  Expected<Target> target = target_for(path);
  if (!target) return target.status();
  if (target->format != Format::Exr) return Status::usage_error(path + ": write_exr_layers writes EXR only (.exr)");
  if (p.color.active()) {
    return Status::usage_error(path + ": an EXR output stays scene-linear; --display, --view and --colorspace apply "
                               "to PNG and TIFF outputs");
  }
  Expected<SampleType> type = resolve_type(path, target->format, p.type);
  if (!type) return type.status();
  if (layers.empty()) return Status::usage_error(path + ": no layers to write");

  std::vector<std::string> names;
  std::set<std::string> seen;
  int width = 0, height = 0;
  for (const auto& [name, plane] : layers) {
    if (name.empty()) return Status::usage_error(path + ": a layer has an empty name");
    if (!plane) return Status::usage_error(path + ": layer " + name + " has no plane");
    INKWELL_TRY(check_plane(path, "layer " + name, *plane));
    if (width == 0) {
      width = plane->width;
      height = plane->height;
    } else if (!plane->same_size(width, height)) {
      return Status::usage_error(path + ": layer " + name + " is " + std::to_string(plane->width) + "x" +
                                 std::to_string(plane->height) + ", the first layer is " + std::to_string(width) +
                                 "x" + std::to_string(height));
    }
    const std::vector<std::string> chans =
        plane->channels == 1 ? std::vector<std::string>{name}
        : name == "image"    ? std::vector<std::string>{"R", "G", "B", "A"}  // the main image: what viewers show
                             : std::vector<std::string>{name + ".R", name + ".G", name + ".B", name + ".A"};
    for (const std::string& c : chans) {
      if (!seen.insert(c).second) return Status::usage_error(path + ": channel " + c + " would be written twice");
      names.push_back(c);
    }
  }

  const int total = static_cast<int>(names.size());
  std::vector<float> data;
  try {
    data.resize(static_cast<size_t>(width) * height * total);
  } catch (const std::bad_alloc&) {
    return Status::input_error(path + ": out of memory while interleaving layers");
  }
  int offset = 0;
  for (const auto& [name, plane] : layers) {
    const int c = plane->channels;
    for (size_t i = 0; i < plane->pixel_count(); ++i) {
      for (int k = 0; k < c; ++k) data[i * total + offset + k] = plane->data[i * c + k];
    }
    offset += c;
  }
  OIIO::ImageSpec spec(width, height, total, *type == SampleType::Float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF);
  spec.channelnames = names;
  spec.attribute("compression", "zip");
  for (const auto& [name, value] : p.attributes)
    if (!name.empty()) spec.attribute(name, value);
  std::vector<float> fitted;
  return write_file(path, *target, spec, OIIO::TypeDesc::FLOAT, fitted_to(*type, data, fitted));
}

}  // namespace inkwell::gbuffer
