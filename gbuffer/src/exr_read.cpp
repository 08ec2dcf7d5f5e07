// read_gbuffer: map channels to semantics, decode only those, scatter the
// data windows of all parts into display-window-sized planes.
#include "exr_common.h"

#include <algorithm>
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

// Reads channels [cb, ce) of one part (as UINT when `as_uint`, because OIIO
// normalises uint to [0,1] when asked for float, which would destroy ids) and
// scatters them into the targets, clipping the data window to the display window.
Status read_run(const std::string& path, OIIO::ImageInput& in, int part, const OIIO::ImageSpec& s, int cb, int ce,
                bool as_uint, const std::map<int, std::vector<Target>>& targets, int ox, int oy, int w, int h) {
  const int n = ce - cb;
  const size_t count = static_cast<size_t>(s.width) * s.height * n;
  std::vector<float> values(as_uint ? 0 : count);
  std::vector<std::uint32_t> uints(as_uint ? count : 0);
  void* data = as_uint ? static_cast<void*>(uints.data()) : static_cast<void*>(values.data());
  const bool ok = in.read_image(part, 0, cb, ce, as_uint ? OIIO::TypeDesc::UINT : OIIO::TypeDesc::FLOAT, data);
  if (!ok || in.has_error()) {
    std::string names;
    for (int c = cb; c < ce; ++c) {
      if (targets.count(c)) names += (names.empty() ? "" : ",") + std::string(s.channel_name(c));
    }
    return Status::input_error(path + ": channel" + (names.find(',') == std::string::npos ? " " : "s ") + names +
                               ": read failed: " + detail::one_line(in.geterror()));
  }
  const int x0 = std::max(s.x, ox), x1 = std::min(s.x + s.width, ox + w);
  const int y0 = std::max(s.y, oy), y1 = std::min(s.y + s.height, oy + h);
  for (const auto& [c, list] : targets) {
    if (c < cb || c >= ce) continue;
    const int k = c - cb;
    for (const Target& t : list) {
      for (int y = y0; y < y1; ++y) {
        const size_t src_row = static_cast<size_t>(y - s.y) * s.width;
        float* dst = t.plane->row(y - oy);
        for (int x = x0; x < x1; ++x) {
          const size_t i = (src_row + (x - s.x)) * n + k;
          dst[static_cast<size_t>(x - ox) * t.plane->channels + t.channel] =
              as_uint ? static_cast<float>(uints[i]) : values[i];
        }
      }
    }
  }
  return {};
}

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

  Expected<PassMapping> mapped = map_passes(names, p.preset, p.overrides);
  if (!mapped) return mapped.status().with_context(path);
  PassMapping& mapping = *mapped;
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
  const int w = frame.full_width, h = frame.full_height, ox = frame.full_x, oy = frame.full_y;

  // Bytes before allocating: the planes plus the largest single read buffer.
  std::uint64_t bytes = static_cast<std::uint64_t>(w) * h;  // valid mask
  for (const std::string& s : wanted) bytes += static_cast<std::uint64_t>(w) * h * semantic_channels(s) * 4;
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

  gb.width = w;
  gb.height = h;
  std::map<int, std::map<int, std::vector<Target>>> targets;  // part -> channel index -> plane channel
  for (const std::string& s : wanted) {
    PlaneF& plane = gb.planes[s] = PlaneF(w, h, semantic_channels(s), 0.0f);
    const std::vector<std::string>& chans = mapping.channels[s];
    for (size_t k = 0; k < chans.size(); ++k) {
      const ChannelRef ref = where[chans[k]];
      targets[ref.part][ref.index].push_back(Target{&plane, static_cast<int>(k)});
    }
  }

  // One read per contiguous run of needed channels of the same kind (uint or not) per part.
  for (const auto& [part, chans] : targets) {
    const OIIO::ImageSpec& s = exr.parts[part].spec;
    if (s.width == 0 || s.height == 0) continue;
    auto is_uint = [&](int c) { return s.channelformat(c) == OIIO::TypeDesc::UINT; };
    auto it = chans.begin();
    while (it != chans.end()) {
      const int cb = it->first;
      int ce = cb + 1;
      for (++it; it != chans.end() && it->first == ce && is_uint(ce) == is_uint(cb); ++it) ++ce;
      INKWELL_TRY(read_run(path, *exr.input, part, s, cb, ce, is_uint(cb), chans, ox, oy, w, h));
    }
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
  if (gb.has(kNormal) && (mapping.preset == "blender" || mapping.preset == "arnold") &&
      !p.overrides.count(kNormal)) {
    gb.normal_space = NormalSpace::World;  // both renderers write world-space shading normals
  }
  gb.notes.insert(gb.notes.begin(), "passes: preset " + mapping.preset + (p.preset.empty() ? " (auto-detected)" : ""));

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
  INKWELL_TRY(check_semantic_names(p.semantics));
  GBuffer gb;
  Status st = detail::guard_exceptions(path, [&] { return read_impl(path, p, gb); });
  if (!st.ok()) return st;
  return gb;
}

}  // namespace inkwell::gbuffer
