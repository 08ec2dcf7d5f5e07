// Opening EXR files safely: limits first, then OIIO's openexr plugin only.
#include "exr_common.h"

#include <OpenEXR/ImfHeader.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <new>
#include <sstream>

namespace inkwell::gbuffer {

const FieldTable<ReadLimits>& read_limits_fields() {
  using P = ReadLimits;
  static const FieldTable<P> table = {
      number_field("max_pixels", &P::max_pixels, closed(1, 1e15), "", "refuse files declaring more pixels than this"),
      number_field("max_bytes", &P::max_bytes, closed(1, 9007199254740992.0), "bytes",
                   "largest allocation of one decode (all decoded channels as float)"),
  };
  return table;
}

namespace {
// Per-dimension ceilings handed to OpenEXR. They are process-wide (OpenEXR
// keeps them in statics), so they are fixed and generous; the per-call
// ReadLimits are checked on top. 2^24 px rejects memory_DOS_2.1's
// 100663297-wide data window inside Imf's header check instead of letting
// OIIO allocate for it, yet keeps long N x 1 strips readable.
constexpr int kMaxImageDimension = 1 << 24;
// No real renderer writes tiles this large; bigger tiles would be one huge allocation.
constexpr int kMaxTileDimension = 1 << 12;
}  // namespace

// Set through Imf::Header so that absurd headers fail inside OpenEXR's open instead of
// allocating (OIIO 2.4 ignores limits:imagesize_MB).
void install_exr_limits() {
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::Header::setMaxImageSize(kMaxImageDimension, kMaxImageDimension);
    Imf::Header::setMaxTileSize(kMaxTileDimension, kMaxTileDimension);
  });
}

namespace detail {

std::string one_line(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  std::string out;
  out.reserve(message.size());
  for (char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "; ";
    } else if (u < 0x20 || u >= 0x7f) {
      out += '?';  // damaged files put raw bytes into channel names; keep messages printable
    } else {
      out += c;
    }
  }
  return out.empty() ? std::string("unknown error") : out;
}

std::string type_name(OIIO::TypeDesc t) {
  if (t == OIIO::TypeDesc::HALF) return "half";
  if (t == OIIO::TypeDesc::FLOAT) return "float";
  if (t == OIIO::TypeDesc::UINT) return "uint";
  return t.c_str();
}

std::vector<CryptomatteLayer> cryptomattes_of(const OpenExr& exr, const std::string& path) {
  std::map<std::string, std::string> attributes, types;
  for (const Part& part : exr.parts) {
    for (const OIIO::ParamValue& a : part.spec.extra_attribs) {
      if (a.type() == OIIO::TypeDesc::STRING) attributes.emplace(a.name().string(), a.get_string());
    }
    for (int c = 0; c < part.spec.nchannels; ++c) {
      types.emplace(part.spec.channel_name(c), type_name(part.spec.channelformat(c)));
    }
  }
  return find_cryptomattes(attributes, types, path);
}

std::string window_text(int width, int height, int x, int y) {
  std::ostringstream s;
  s << width << "x" << height << (x < 0 ? "" : "+") << x << (y < 0 ? "" : "+") << y;
  return s.str();
}

Status check_exr_path(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return Status::input_error(path + ": no such file");
  if (ec) return Status::input_error(path + ": cannot access: " + ec.message());
  if (st.type() == fs::file_type::directory) return Status::input_error(path + ": is a directory, not an EXR file");
  if (st.type() != fs::file_type::regular) return Status::input_error(path + ": not a regular file");

  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Status::input_error(path + ": cannot open: " + std::strerror(errno));
  unsigned char magic[4] = {0, 0, 0, 0};
  const size_t got = std::fread(magic, 1, 4, f);
  // OpenEXR magic number 20000630, little endian. Checking it here keeps OIIO
  // from trying every other format plugin on a text or PNG file.
  const unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
  Status header;
  if (got != 4 || std::memcmp(magic, kMagic, 4) != 0) {
    header = Status::input_error(path + ": not an OpenEXR file");
  } else {
    header = check_exr_header_sizes(path, f, static_cast<std::uint64_t>(fs::file_size(path, ec)));
  }
  std::fclose(f);
  return header;
}

Status guard_exceptions(const std::string& path, const std::function<Status()>& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return Status::input_error(path + ": out of memory while reading (damaged or oversized file)");
  } catch (const std::exception& e) {  // includes Iex::BaseExc in OpenEXR 3
    return Status::input_error(path + ": " + one_line(e.what()));
  } catch (...) {
    return Status::input_error(path + ": unknown exception while reading");
  }
}

namespace {

Status check_pixels(const std::string& where, const char* what, int w, int h, const ReadLimits& limits) {
  if (w < 0 || h < 0) {
    return Status::input_error(where + ": invalid " + what + " " + std::to_string(w) + "x" + std::to_string(h));
  }
  const std::uint64_t pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
  if (pixels > limits.max_pixels) {
    return Status::input_error(where + ": declared size " + std::to_string(w) + "x" + std::to_string(h) +
                               " exceeds the pixel limit " + std::to_string(limits.max_pixels) +
                               " (ReadLimits.max_pixels)");
  }
  return {};
}

}  // namespace

Expected<OpenExr> open_exr(const std::string& path, const ReadLimits& limits) {
  install_exr_limits();
  INKWELL_TRY(check_exr_path(path));

  OpenExr exr;
  exr.input = OIIO::ImageInput::create("openexr");
  if (!exr.input) return Status::internal_error(path + ": OIIO has no openexr reader: " + one_line(OIIO::geterror()));
  if (exr.input->format_name() != std::string("openexr")) {
    return Status::input_error(path + ": not an OpenEXR file (reader " + exr.input->format_name() + ")");
  }
  OIIO::ImageSpec first;
  if (!exr.input->open(path, first)) {
    return Status::input_error(path + ": cannot open: " + one_line(exr.input->geterror()));
  }
  const int count = first.get_int_attribute("oiio:subimages", 1);
  if (count < 1) return Status::input_error(path + ": no parts");
  for (int s = 0; s < count; ++s) {
    Part part;
    if (s == 0) {
      part.spec = first;
    } else {
      part.spec = exr.input->spec(s, 0);
      if (exr.input->has_error() || part.spec.nchannels == 0) {
        return Status::input_error(path + ": part " + std::to_string(s) + ": cannot read header: " +
                                   one_line(exr.input->geterror()));
      }
    }
    part.name = part.spec.get_string_attribute("name", part.spec.get_string_attribute("oiio:subimagename"));
    if (part.name.empty()) part.name = "part " + std::to_string(s);
    const std::string where = count > 1 ? path + ": part \"" + part.name + "\"" : path;
    if (part.spec.deep) return Status::input_error(where + ": deep EXR not supported");
    INKWELL_TRY(check_pixels(where, "display window", part.spec.full_width, part.spec.full_height, limits));
    INKWELL_TRY(check_pixels(where, "data window", part.spec.width, part.spec.height, limits));
    if (part.spec.full_width == 0 || part.spec.full_height == 0) {
      return Status::input_error(where + ": empty display window");
    }
    if (part.spec.depth > 1) return Status::input_error(where + ": volume images (depth > 1) not supported");
    exr.parts.push_back(std::move(part));
  }
  return exr;
}

}  // namespace detail
}  // namespace inkwell::gbuffer
