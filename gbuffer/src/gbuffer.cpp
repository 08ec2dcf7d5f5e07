// GBuffer invariants: sizes, NaN/Inf replacement, the validity mask.
#include <inkwell/gbuffer/gbuffer.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace inkwell::gbuffer {

int semantic_channels(const std::string& semantic) {
  if (semantic == kColor) return 4;
  if (semantic == kNormal) return 3;
  return 1;
}

const std::vector<std::string>& semantic_names() {
  static const std::vector<std::string> names = {kColor, kNormal, kDepth, kObjectId, kMaterialId};
  return names;
}

const char* to_string(NormalSpace space) {
  switch (space) {
    case NormalSpace::World: return "world";
    case NormalSpace::View: return "view";
    case NormalSpace::Unknown: break;
  }
  return "unknown";
}

size_t GBuffer::bytes() const {
  size_t total = valid.bytes();
  for (const auto& [name, plane] : planes) total += plane.bytes();
  return total;
}

const FieldTable<BackgroundParams>& background_fields() {
  static const FieldTable<BackgroundParams> table = {
      number_field("depth_cutoff", &BackgroundParams::depth_cutoff, open(0, std::numeric_limits<double>::infinity()),
                   "scene units", "depth at or above this is background (Blender writes 1e10, Arnold 1e30)"),
  };
  return table;
}

Status validate(const BackgroundParams& p) { return validate_fields(p, background_fields(), "BackgroundParams."); }

namespace {

struct NonFinite {
  std::uint64_t nan = 0, inf = 0;
};

std::string note_for(const std::string& name, const NonFinite& n, const char* how) {
  return name + ": " + std::to_string(n.nan) + " NaN, " + std::to_string(n.inf) + " Inf replaced by 0" + how;
}

// Replaces NaN/Inf by 0. A normal with any bad component becomes the zero
// vector: a half-valid direction would be worse than "no normal".
NonFinite scrub(PlaneF& plane, bool whole_pixel) {
  NonFinite n;
  const size_t pixels = plane.pixel_count();
  const int c = plane.channels;
  for (size_t i = 0; i < pixels; ++i) {
    float* px = plane.data.data() + i * c;
    bool bad = false;
    for (int k = 0; k < c; ++k) {
      if (std::isnan(px[k])) {
        ++n.nan;
        bad = true;
        px[k] = 0.0f;
      } else if (std::isinf(px[k])) {
        ++n.inf;
        bad = true;
        px[k] = 0.0f;
      }
    }
    if (bad && whole_pixel) {
      for (int k = 0; k < c; ++k) px[k] = 0.0f;
    }
  }
  return n;
}

}  // namespace

Status finalize_gbuffer(GBuffer& gb, const BackgroundParams& p) {
  INKWELL_TRY(validate(p));
  if ((gb.width == 0 || gb.height == 0) && !gb.planes.empty()) {
    gb.width = gb.planes.begin()->second.width;
    gb.height = gb.planes.begin()->second.height;
  }
  if (gb.width <= 0 || gb.height <= 0) {
    return Status::usage_error("GBuffer: size " + std::to_string(gb.width) + "x" + std::to_string(gb.height) +
                               " is empty; set width/height or add a plane");
  }
  for (const auto& [name, plane] : gb.planes) {
    if (!plane.same_size(gb.width, gb.height)) {
      return Status::usage_error("GBuffer: plane " + name + " is " + std::to_string(plane.width) + "x" +
                                 std::to_string(plane.height) + ", the G-buffer is " + std::to_string(gb.width) +
                                 "x" + std::to_string(gb.height));
    }
    if (plane.channels != semantic_channels(name)) {
      return Status::usage_error("GBuffer: plane " + name + " has " + std::to_string(plane.channels) +
                                 " channels, expected " + std::to_string(semantic_channels(name)));
    }
    if (plane.data.size() != plane.pixel_count() * static_cast<size_t>(plane.channels)) {
      return Status::usage_error("GBuffer: plane " + name + " holds " + std::to_string(plane.data.size()) +
                                 " values, expected width*height*channels");
    }
  }

  const size_t pixels = static_cast<size_t>(gb.width) * gb.height;
  gb.valid = Mask(gb.width, gb.height, 1, 1);

  // Validity from depth is decided before NaN/Inf are replaced: a NaN depth
  // is background, not a surface at distance 0. Finite background depths
  // (Blender's 1e10) are left in the plane as the file had them, so consumers
  // must use `valid`, never a depth threshold of their own.
  // A surface lies in front of the camera at a depth whose 1/z the filters can difference in
  // float: at or below 0, or below kMinSurfaceDepth (denormals among them), 1/z and its Sobel
  // sums overflow. Such pixels are background too, with a note: a depth the file cannot mean
  // (camera-space z with its sign, say).
  if (PlaneF* depth = gb.planes.count(kDepth) ? &gb.planes[kDepth] : nullptr) {
    const float cutoff = static_cast<float>(p.depth_cutoff);
    const float nearest = kMinSurfaceDepth;
    size_t too_near = 0;
    for (size_t i = 0; i < pixels; ++i) {
      const float d = depth->data[i];
      const bool near_ok = d >= nearest;
      too_near += std::isfinite(d) && !near_ok;
      gb.valid.data[i] = (std::isfinite(d) && near_ok && d < cutoff) ? 1 : 0;
    }
    if (too_near > 0)
      gb.notes.push_back("depth: " + std::to_string(too_near) +
                         " px at or below 0, or below 1e-30 (where 1/z overflows the filters' floats): background");
  }

  for (auto& [name, plane] : gb.planes) {
    const bool is_normal = name == kNormal;
    const NonFinite n = scrub(plane, is_normal);
    if (n.nan + n.inf > 0) gb.notes.push_back(note_for(name, n, is_normal ? " (whole vector)" : ""));
  }

  if (gb.has(kDepth)) return {};
  if (const PlaneF* normal = gb.find(kNormal)) {
    for (size_t i = 0; i < pixels; ++i) {
      const float* n = normal->data.data() + i * 3;
      gb.valid.data[i] = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) > 0.0f ? 1 : 0;
    }
  } else if (const PlaneF* color = gb.find(kColor)) {
    for (size_t i = 0; i < pixels; ++i) gb.valid.data[i] = color->data[i * 4 + 3] > 0.0f ? 1 : 0;
  }
  return {};
}

}  // namespace inkwell::gbuffer
