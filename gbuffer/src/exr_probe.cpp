// probe_exr (headers only) and decode_all (every pixel of every part).
#include "exr_common.h"

#include <algorithm>

namespace inkwell::gbuffer {

namespace {

// Decodes one part in bands of rows so that memory stays bounded by the band,
// not by what a (possibly damaged) header declares. The pixels are read in the
// file's own channel types (TypeUnknown): OIIO then hands our buffer straight to
// OpenEXR. Asking for float instead makes OIIO allocate its own conversion buffer
// sized from the header, which a damaged header can make any size (24 GiB for
// Damaged/clusterfuzz-...-4755804284649472, a 2^24 x 1 data window).
Status decode_part(const std::string& path, OIIO::ImageInput& in, int s, const OIIO::ImageSpec& spec,
                   std::uint64_t& values) {
  const int nch = spec.nchannels;
  if (spec.width == 0 || spec.height == 0 || nch == 0) return {};
  const std::uint64_t row_values = static_cast<std::uint64_t>(spec.width) * nch;
  const std::uint64_t row_bytes = static_cast<std::uint64_t>(spec.width) * spec.pixel_bytes(true);
  constexpr std::uint64_t kBandBytes = 64u << 20;
  int band = static_cast<int>(std::clamp<std::uint64_t>(kBandBytes / std::max<std::uint64_t>(1, row_bytes), 1,
                                                        static_cast<std::uint64_t>(spec.height)));
  if (spec.tile_width > 0) {
    // Tiled reads must start on a tile row.
    const int th = std::max(1, spec.tile_height);
    band = std::max(th, band / th * th);
  }
  const int depth = std::max(1, spec.depth);
  std::vector<unsigned char> buffer(static_cast<size_t>(row_bytes) * std::min(band, spec.height) * depth);
  for (int y = spec.y; y < spec.y + spec.height; y += band) {
    const int yend = std::min(y + band, spec.y + spec.height);
    bool ok = false;
    if (spec.tile_width > 0) {
      ok = in.read_tiles(s, 0, spec.x, spec.x + spec.width, y, yend, spec.z, spec.z + depth, 0, nch,
                         OIIO::TypeUnknown, buffer.data());
    } else {
      ok = in.read_scanlines(s, 0, y, yend, spec.z, 0, nch, OIIO::TypeUnknown, buffer.data());
    }
    if (!ok || in.has_error()) {
      return Status::input_error(path + ": part " + std::to_string(s) + ": rows " + std::to_string(y) + ".." +
                                 std::to_string(yend - 1) + ": read failed: " + detail::one_line(in.geterror()));
    }
    values += row_values * static_cast<std::uint64_t>(yend - y);
  }
  return {};
}

}  // namespace

std::vector<std::string> ExrInfo::channel_names() const {
  std::vector<std::string> names;
  names.reserve(channels.size());
  for (const ChannelInfo& c : channels) names.push_back(c.name);
  return names;
}

Expected<ExrInfo> probe_exr(const std::string& path, const ReadLimits& limits) {
  ExrInfo info;
  Status st = detail::guard_exceptions(path, [&]() -> Status {
    Expected<detail::OpenExr> exr = detail::open_exr(path, limits);
    if (!exr) return exr.status();
    const OIIO::ImageSpec& first = exr->parts.front().spec;
    info.path = path;
    info.width = first.full_width;
    info.height = first.full_height;
    info.display_x = first.full_x;
    info.display_y = first.full_y;
    info.parts = static_cast<int>(exr->parts.size());
    for (size_t p = 0; p < exr->parts.size(); ++p) {
      const OIIO::ImageSpec& spec = exr->parts[p].spec;
      info.tiled = info.tiled || spec.tile_width > 0;
      for (int c = 0; c < spec.nchannels; ++c) {
        info.channels.push_back({std::string(spec.channel_name(c)), detail::type_name(spec.channelformat(c)), static_cast<int>(p)});
      }
    }
    info.cryptomattes = detail::cryptomattes_of(*exr, path);
    return {};
  });
  if (!st.ok()) return st;
  return info;
}

Expected<std::uint64_t> decode_all(const std::string& path, const ReadLimits& limits) {
  std::uint64_t values = 0;
  Status st = detail::guard_exceptions(path, [&]() -> Status {
    Expected<detail::OpenExr> exr = detail::open_exr(path, limits);
    if (!exr) return exr.status();
    for (size_t p = 0; p < exr->parts.size(); ++p) {
      const OIIO::ImageSpec& spec = exr->parts[p].spec;
      const std::uint64_t bytes = static_cast<std::uint64_t>(spec.width) * spec.height * spec.nchannels * 4;
      if (bytes > limits.max_bytes) {
        return Status::input_error(path + ": part " + std::to_string(p) + " decodes to " + std::to_string(bytes) +
                                   " bytes, more than the limit " + std::to_string(limits.max_bytes) +
                                   " (ReadLimits.max_bytes)");
      }
      INKWELL_TRY(decode_part(path, *exr->input, static_cast<int>(p), spec, values));
    }
    return {};
  });
  if (!st.ok()) return st;
  return values;
}

}  // namespace inkwell::gbuffer
