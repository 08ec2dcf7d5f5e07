// read_gbuffer: map channels to semantics, decode only those, scatter the
// data windows of all parts into display-window-sized planes.
#include "exr_common.h"

#include <Imath/half.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>

namespace inkwell::gbuffer {

namespace {

struct ChannelRef {
  int part = 0;
  int index = 0;  ///< channel index inside the part
};

// One plane channel that a file channel feeds.
struct Target {
  PlaneF* plane;
  int channel;
};

std::string display_text(const OIIO::ImageSpec& s) {
  return detail::window_text(s.full_width, s.full_height, s.full_x, s.full_y);
}

Status check_semantic_names(const std::vector<std::string>& semantics) {
  const auto& names = semantic_names();
  for (const std::string& s : semantics) {
    const bool other = s.size() > 6 && s.compare(0, 6, "other:") == 0;
    if (!other && std::find(names.begin(), names.end(), s) == names.end()) {
      std::string known;
      for (const std::string& n : names) known += n + ", ";
      return Status::usage_error("ReadParams.semantics: unknown semantic \"" + s + "\" (known: " + known +
                                 "other:<name>)");
    }
  }
  return {};
}

// Marks the display pixels that the part's data window covers.
void mark_coverage(const OIIO::ImageSpec& s, int ox, int oy, Mask& covered) {
  const int x0 = std::max(s.x, ox), x1 = std::min(s.x + s.width, ox + covered.width);
  const int y0 = std::max(s.y, oy), y1 = std::min(s.y + s.height, oy + covered.height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) covered.at(x - ox, y - oy) = 1;
  }
}

// File channel value -> float. UINT stays a count (ids): OIIO would normalise it to [0,1]
// if asked for float. HALF and FLOAT convert exactly; EXR has no other channel type, but
// anything else goes through OIIO's conversion as before.
float native_to_float(const unsigned char* p, OIIO::TypeDesc type) {
  switch (type.basetype) {
    case OIIO::TypeDesc::HALF: {
      Imath::half v;
      std::memcpy(&v, p, sizeof v);
      return static_cast<float>(v);
    }
    case OIIO::TypeDesc::FLOAT: {
      float v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case OIIO::TypeDesc::UINT: {
      std::uint32_t v;
      std::memcpy(&v, p, sizeof v);
      return static_cast<float>(v);
    }
    default: {
      float v = 0.0f;
      OIIO::convert_pixel_values(type, p, OIIO::TypeDesc::FLOAT, &v, 1);
      return v;
    }
  }
}

// Rows per read of a scanline part: a multiple of every EXR compression's chunk height
// (1, 16 or 32 lines; DWAB 256), so that no chunk is decompressed twice, and small enough
// that the strip buffer stays a few MiB instead of a copy of the whole part.
int strip_rows(const OIIO::ImageSpec& s) {
  return s.get_string_attribute("compression") == "dwab" ? 256 : 64;
}

// The display window: the pixels of the G-buffer, in the file's pixel coordinates.
struct Window {
  int x = 0, y = 0, width = 0, height = 0;
};

// Reads channels [cb, ce) of one part in their file types (one decompression of each chunk
// for all of them) and scatters the display-window rows into the targets. Scanline parts go
// strip by strip; tiled parts in one read.
Status read_channels(const std::string& path, OIIO::ImageInput& in, int part, const OIIO::ImageSpec& s, int cb,
                     int ce, const std::map<int, std::vector<Target>>& targets, const Window& display) {
  const int ox = display.x, oy = display.y;
  const int x0 = std::max(s.x, ox), x1 = std::min(s.x + s.width, ox + display.width);
  const int y0 = std::max(s.y, oy), y1 = std::min(s.y + s.height, oy + display.height);
  if (x0 >= x1 || y0 >= y1) return {};
  std::vector<size_t> offset(ce - cb + 1, 0);  // byte offset of each channel inside a native pixel
  for (int c = cb; c < ce; ++c) offset[c - cb + 1] = offset[c - cb] + s.channelformat(c).size();
  const size_t pixel_bytes = offset.back(), row_bytes = pixel_bytes * s.width;
  const bool tiled = s.tile_width > 0;
  const int rows = tiled ? s.height : strip_rows(s);
  std::vector<unsigned char> buffer(row_bytes * rows);

  auto fail = [&] {
    std::string names;
    for (int c = cb; c < ce; ++c) {
      if (targets.count(c)) names += (names.empty() ? "" : ",") + std::string(s.channel_name(c));
    }
    return Status::input_error(path + ": channel" + (names.find(',') == std::string::npos ? " " : "s ") + names +
                               ": read failed: " + detail::one_line(in.geterror()));
  };
  // Strips start on chunk boundaries, which count from the data window's top row.
  const int first = tiled ? s.y : s.y + (y0 - s.y) / rows * rows;
  for (int strip = first; strip < y1; strip += rows) {
    const int strip_end = std::min(strip + rows, s.y + s.height);
    const bool ok = tiled ? in.read_image(part, 0, cb, ce, OIIO::TypeDesc::UNKNOWN, buffer.data())
                          : in.read_scanlines(part, 0, strip, strip_end, 0, cb, ce, OIIO::TypeDesc::UNKNOWN,
                                              buffer.data());
    if (!ok || in.has_error()) return fail();
    for (const auto& [c, list] : targets) {
      if (c < cb || c >= ce) continue;
      const OIIO::TypeDesc type = s.channelformat(c);
      for (const Target& t : list) {
        for (int y = std::max(strip, y0); y < std::min(strip_end, y1); ++y) {
          const unsigned char* src = buffer.data() + (y - strip) * row_bytes + offset[c - cb];
          float* dst = t.plane->row(y - oy) + t.channel;
          for (int x = x0; x < x1; ++x) {
            dst[static_cast<size_t>(x - ox) * t.plane->channels] =
                native_to_float(src + static_cast<size_t>(x - s.x) * pixel_bytes, type);
          }
        }
      }
    }
  }
  return {};
}

Status decode_planes(const std::string& path, const ReadParams& p, detail::OpenExr& exr, PassMapping& mapping,
                     std::map<std::string, ChannelRef>& where, const std::vector<std::string>& wanted,
                     const std::set<int>& used_parts, int frame_part, const std::vector<CryptomatteLayer>& cryptos,
                     GBuffer& gb);

Status read_impl(const std::string& path, const ReadParams& p, GBuffer& gb) {
  Expected<detail::OpenExr> opened = detail::open_exr(path, p.limits);
  if (!opened) return opened.status();
  detail::OpenExr& exr = *opened;

  // Channel names of all parts in file order; a name in several parts is taken from the first.
  std::vector<std::string> names;
  std::map<std::string, ChannelRef> where;
  for (size_t part = 0; part < exr.parts.size(); ++part) {
    const OIIO::ImageSpec& s = exr.parts[part].spec;
    for (int c = 0; c < s.nchannels; ++c) {
      if (where.emplace(std::string(s.channel_name(c)), ChannelRef{static_cast<int>(part), c}).second) {
        names.push_back(std::string(s.channel_name(c)));
      }
    }
  }

  // A depth read from a position pass: --ch depth=NAME names the 3-channel pass, not a channel.
  const bool position = is_position(p.depth.convention);
  std::map<std::string, std::string> overrides = p.overrides;
  if (position) overrides.erase(kDepth);
  const std::vector<CryptomatteLayer> cryptos = detail::cryptomattes_of(exr, path);
  const std::map<std::string, std::string> chosen_crypto = take_cryptomatte_overrides(overrides, cryptos);
  // No layer chosen: the one with the most planes, Cryptomatte ids counted (said below, as any guess).
  const std::string layer = p.layer.empty() ? layer_counting_cryptomatte(names, p.preset, cryptos) : p.layer;
  Expected<PassMapping> mapped = map_passes(names, p.preset, overrides, layer);
  if (!mapped) return mapped.status().with_context(path);
  PassMapping& mapping = *mapped;
  if (position) {
    mapping.channels.erase(kDepth);
    mapping.matched.erase(kDepth);
    const auto given = p.overrides.find(kDepth);
    std::vector<std::string> tried;
    const std::vector<std::string> pos =
        find_position_pass(names, layer, given == p.overrides.end() ? "" : given->second, &tried);
    if (pos.empty()) {
      std::string list;
      for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
      return Status::input_error(path + ": read.depth=" + to_string(p.depth.convention) +
                                 ": no position pass (looked for " + list + "; --ch depth=NAME names it)");
    }
    mapping.channels[kDepth] = pos;
    mapping.matched[kDepth].preset = "position";
    mapping.matched[kDepth].pass = pos.front().substr(0, pos.front().rfind('.'));
  }
  std::vector<std::string> considered = p.semantics.empty() ? semantic_names() : p.semantics;
  considered.insert(considered.end(), p.optional_semantics.begin(), p.optional_semantics.end());
  const std::vector<std::string> crypto_notes = map_cryptomattes(mapping, cryptos, chosen_crypto, path, considered);
  gb.notes.insert(gb.notes.end(), crypto_notes.begin(), crypto_notes.end());
  std::vector<std::string> wanted = p.semantics;
  if (wanted.empty()) {
    for (const std::string& s : semantic_names()) {
      if (mapping.channels.count(s)) wanted.push_back(s);
    }
  }
  for (const std::string& s : wanted) {
    // "other:<name>" reads the file channel <name> unless an override said otherwise.
    if (s.compare(0, 6, "other:") == 0 && !mapping.channels.count(s) && where.count(s.substr(6))) {
      mapping.channels[s] = {s.substr(6)};
    }
  }
  INKWELL_TRY(require_semantics(path, mapping, names, wanted));
  const std::vector<std::string> layer_notes =
      detail::layer_warnings(path, mapping, wanted, std::set<std::string>(names.begin(), names.end()), p);
  gb.notes.insert(gb.notes.end(), layer_notes.begin(), layer_notes.end());
  for (const std::string& s : p.optional_semantics) {
    if (mapping.channels.count(s) && std::find(wanted.begin(), wanted.end(), s) == wanted.end()) wanted.push_back(s);
  }

  // The frame is the display window; every part we read from must agree on it.
  std::set<int> used_parts;
  for (const std::string& s : wanted) {
    for (const std::string& ch : mapping.channels[s]) used_parts.insert(where[ch].part);
  }
  const int frame_part = used_parts.empty() ? 0 : *used_parts.begin();
  const OIIO::ImageSpec& frame = exr.parts[frame_part].spec;
  for (int part : used_parts) {
    const OIIO::ImageSpec& s = exr.parts[part].spec;
    if (s.full_x != frame.full_x || s.full_y != frame.full_y || s.full_width != frame.full_width ||
        s.full_height != frame.full_height) {
      return Status::input_error(path + ": parts \"" + exr.parts[frame_part].name + "\" (part " +
                                 std::to_string(frame_part) + ") and \"" + exr.parts[part].name + "\" (part " +
                                 std::to_string(part) + ") have different display windows (" + display_text(frame) +
                                 " vs " + display_text(s) + ")");
    }
  }
  const int w = frame.full_width, h = frame.full_height;

  // Bytes before allocating: the planes plus the largest single read buffer.
  std::uint64_t bytes = static_cast<std::uint64_t>(w) * h;  // valid mask
  for (const std::string& s : wanted) {
    const bool crypto = mapping.matched[s].preset == "cryptomatte";
    bytes += static_cast<std::uint64_t>(w) * h * (crypto ? mapping.channels[s].size() : semantic_channels(s)) * 4;
  }
  std::uint64_t largest_read = 0;
  for (int part : used_parts) {
    const OIIO::ImageSpec& s = exr.parts[part].spec;
    largest_read = std::max<std::uint64_t>(largest_read, static_cast<std::uint64_t>(s.width) * s.height * s.nchannels * 4);
  }
  if (bytes + largest_read > p.limits.max_bytes) {
    return Status::input_error(path + ": decoding needs " + std::to_string(bytes + largest_read) +
                               " bytes, more than the limit " + std::to_string(p.limits.max_bytes) +
                               " (ReadLimits.max_bytes)");
  }

  try {
    return decode_planes(path, p, exr, mapping, where, wanted, used_parts, frame_part, cryptos, gb);
  } catch (const std::bad_alloc&) {
    // Within ReadLimits but more than this process may allocate (ulimit -v, a small container).
    return Status::input_error(path + ": out of memory for a " + std::to_string(w) + "x" + std::to_string(h) +
                               " G-buffer (" + std::to_string(bytes + largest_read) + " bytes to decode " +
                               std::to_string(wanted.size()) + " planes)");
  }
}

// The depth plane as planar depth: the convention read.depth names, else the one the matched
// pass name documents, else planar unless the values cannot be. Every convention not given
// by the user is said; a normalised depth without its two depths is refused.
Status read_depth_as_planar(const std::string& path, const ReadParams& p, PassMapping& mapping, PlaneF& depth,
                            GBuffer& gb) {
  const PlaneMatch& m = mapping.matched[kDepth];
  std::string channels;
  for (const std::string& c : mapping.channels[kDepth]) channels += (channels.empty() ? "" : ",") + c;
  DepthConvention c = p.depth.convention;
  if (is_position(c)) {
    Expected<PlaneF> planar = depth_from_position(depth, c, p.camera ? &p.camera->view : nullptr);
    if (!planar) return planar.status().with_context(path);
    depth = std::move(*planar);
    gb.notes.push_back(std::string("depth: planar depth from the ") + (c == DepthConvention::Position ? "world" : "camera") +
                       "-space position pass " + m.pass + " (" + channels + "); (0, 0, 0) is background");
    return {};
  }
  if (c == DepthConvention::Auto) {
    std::string guess;
    const DepthConvention named = convention_named(m.preset == "override" ? "" : m.depth);
    c = resolve_depth_convention(depth, named, p.background.depth_cutoff, &guess);
    if (!guess.empty()) {
      gb.notes.push_back("warning: " + path + ": " + guess);
    } else if (c == DepthConvention::Normalized && p.depth.at_0 == p.depth.at_1) {
      return Status::input_error(path + ": depth (" + channels + ") is " + m.preset + "'s " + m.pass +
                                 ", a 0-1 ramp between two depths the file does not give: --set read.depth_at_0=D0 "
                                 "read.depth_at_1=D1 (V-Ray: zdepth max and min), or read.depth=planar to read the "
                                 "values as they are");
    } else if (c != DepthConvention::Planar) {
      gb.notes.push_back("warning: " + path + ": depth (" + channels + ") read as " + to_string(c) + " depth, what " +
                         m.preset + "'s " + m.pass + " holds; --set read.depth=planar reads the values as they are");
    } else if (m.depth.empty()) {
      gb.notes.push_back("depth (" + channels + "): planar camera depth assumed (the name does not say; "
                         "--set read.depth=ray_distance or inverse if it is not)");
    }
  }
  if (c == DepthConvention::Planar) return {};
  const Intrinsics k = p.camera ? Intrinsics{p.camera->fx, p.camera->fy, p.camera->cx, p.camera->cy} : Intrinsics{};
  INKWELL_TRY(to_planar_depth(depth, c, p.depth, k).with_context(path));
  gb.notes.push_back(std::string("depth: ") + to_string(c) + " values converted to planar depth");
  return {};
}

// The planes of `wanted`, decoded and scattered into gb; the checks above have passed.
Status decode_planes(const std::string& path, const ReadParams& p, detail::OpenExr& exr, PassMapping& mapping,
                     std::map<std::string, ChannelRef>& where, const std::vector<std::string>& wanted,
                     const std::set<int>& used_parts, int frame_part, const std::vector<CryptomatteLayer>& cryptos,
                     GBuffer& gb) {
  const OIIO::ImageSpec& frame = exr.parts[frame_part].spec;
  const int w = frame.full_width, h = frame.full_height, ox = frame.full_x, oy = frame.full_y;
  gb.width = w;
  gb.height = h;
  std::map<int, std::map<int, std::vector<Target>>> targets;  // part -> channel index -> plane channel
  for (const std::string& s : wanted) {
    // A depth from a position pass is decoded as the 3-vector it is, then turned into depth.
    // So is a Cryptomatte id plane, as its (id, coverage) pairs.
    const bool crypto = mapping.matched[s].preset == "cryptomatte";
    const int n = s == kDepth && is_position(p.depth.convention) ? 3
                  : crypto                                       ? static_cast<int>(mapping.channels[s].size())
                                                                 : semantic_channels(s);
    PlaneF& plane = gb.planes[s] = PlaneF(w, h, n, 0.0f);
    const std::vector<std::string>& chans = mapping.channels[s];
    for (size_t k = 0; k < chans.size(); ++k) {
      const ChannelRef ref = where[chans[k]];
      targets[ref.part][ref.index].push_back(Target{&plane, static_cast<int>(k)});
    }
  }

  // One pass per part over the span of its needed channels: each chunk is decompressed once.
  for (const auto& [part, chans] : targets) {
    const OIIO::ImageSpec& s = exr.parts[part].spec;
    if (s.width == 0 || s.height == 0) continue;
    INKWELL_TRY(read_channels(path, *exr.input, part, s, chans.begin()->first, chans.rbegin()->first + 1, chans,
                              Window{ox, oy, w, h}));
  }

  for (const char* s : {kObjectId, kMaterialId}) {
    if (!gb.has(s) || mapping.matched[s].preset != "cryptomatte") continue;
    // The id covering most of each pixel, as labels 1, 2, ... before anything treats the plane as ids.
    const CryptomatteLayer& layer = *find_cryptomatte(cryptos, mapping.matched[s].pass);
    PlaneF& ids = gb.planes[s] = cryptomatte_top_ids(gb.planes[s]);
    gb.notes.push_back(std::string(s) + ": " + describe_labels(layer, cryptomatte_ids_to_labels(ids, layer)));
  }

  // Coverage of the part that decides validity (depth, else normal, else color, else all parts read).
  Mask covered(w, h, 1, 0);
  std::set<int> coverage_parts = used_parts;
  for (const char* key : {kDepth, kNormal, kColor}) {
    if (gb.has(key)) {
      coverage_parts = {where[mapping.channels[key].front()].part};
      break;
    }
  }
  if (coverage_parts.empty()) coverage_parts = {frame_part};
  for (int part : coverage_parts) mark_coverage(exr.parts[part].spec, ox, oy, covered);

  if (PlaneF* color = gb.has(kColor) ? &gb.planes[kColor] : nullptr) {
    const std::vector<std::string>& chans = mapping.channels[kColor];
    if (chans.size() == 3) {
      Mask color_covered(w, h, 1, 0);
      mark_coverage(exr.parts[where[chans.front()].part].spec, ox, oy, color_covered);
      for (size_t i = 0; i < color->pixel_count(); ++i) color->data[i * 4 + 3] = color_covered.data[i] ? 1.0f : 0.0f;
      gb.notes.push_back("color: no alpha channel in the file, alpha = 1 assumed");
    }
  }
  if (PlaneF* normal = gb.has(kNormal) ? &gb.planes[kNormal] : nullptr) {
    // The space the renderer writes under the matched name (none for --ch: the user knows).
    const std::string& space = mapping.matched[kNormal].normal_space;
    if (space == "world") gb.normal_space = NormalSpace::World;
    if (space == "view" || space == "view_left_handed") gb.normal_space = NormalSpace::View;
    if (space == "view_left_handed") {
      // RenderMan's camera space looks down +Z; inkwell's view space looks down -Z.
      for (size_t i = 0; i < normal->pixel_count(); ++i) normal->data[i * 3 + 2] = -normal->data[i * 3 + 2];
      gb.notes.push_back("normal: camera space with +Z away from the viewer (RenderMan): Z negated");
    }
  }
  if (PlaneF* depth = gb.has(kDepth) ? &gb.planes[kDepth] : nullptr) INKWELL_TRY(read_depth_as_planar(path, p, mapping, *depth, gb));
  std::vector<std::string> described;
  for (const std::string& line : describe_mapping(mapping)) {
    const std::string semantic = line.substr(0, line.find(' '));
    if (std::find(wanted.begin(), wanted.end(), semantic) != wanted.end()) described.push_back("passes: " + line);
  }
  gb.notes.insert(gb.notes.begin(), described.begin(), described.end());
  const std::vector<std::string> guesses = mapping_warnings(path, mapping, wanted);
  gb.notes.insert(gb.notes.end(), guesses.begin(), guesses.end());
  // A plane lines are drawn from, decoded from lossily stored channels, is approximate: say so
  // (one line per plane). Colour is left out: a beauty is what DWA is made for, and no line
  // is found in it.
  for (const std::string& s : wanted) {
    if (s == kColor) continue;
    std::string lossy, channels;
    for (const std::string& ch : mapping.channels[s]) {
      const ChannelRef ref = where[ch];
      const OIIO::ImageSpec& spec = exr.parts[ref.part].spec;
      const std::string kind =
          detail::lossy_storage(spec.get_string_attribute("compression"), spec.channelformat(ref.index), ch);
      if (kind.empty()) continue;
      if (lossy.empty()) lossy = kind;
      channels += (channels.empty() ? "" : ", ") + ch;
    }
    if (lossy.empty()) continue;
    const char* why = lossy[0] == 'D'  ? "OpenEXR's default DWA rules compress channels named *.R, *.G, *.B, *.Y lossily"
                      : lossy[0] == 'P' ? "PXR24 rounds float channels to 24 bits"
                                        : "B44 quantises half channels in 4x4 blocks";
    gb.notes.push_back("warning: " + path + ": " + s + " (" + channels + ") is stored with lossy " + lossy +
                       " compression: its values are approximate and lines drawn from it can move (" + why +
                       "); ZIP or PIZ keep them exact");
  }
  INKWELL_TRY(finalize_gbuffer(gb, p.background).with_context(path));
  size_t uncovered = 0;
  for (size_t i = 0; i < gb.valid.data.size(); ++i) {
    if (!covered.data[i]) {
      gb.valid.data[i] = 0;
      ++uncovered;
    }
  }
  if (uncovered) {
    gb.notes.push_back(std::to_string(uncovered) + " display pixels outside the data window: background");
  }
  return {};
}

}  // namespace

Expected<GBuffer> read_gbuffer(const std::string& path, const ReadParams& p) {
  INKWELL_TRY(validate(p.background));
  INKWELL_TRY(validate(p.depth));
  INKWELL_TRY(check_semantic_names(p.semantics));
  GBuffer gb;
  Status st = detail::guard_exceptions(path, [&] { return read_impl(path, p, gb); });
  if (!st.ok()) return st;
  return gb;
}

}  // namespace inkwell::gbuffer
