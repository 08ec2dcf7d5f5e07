// Format names, range validation and pack_gbuffer (packed_format.h).
#include <inkwell/filters/packed_format.h>

#include "packed_format_internal.h"
#include "plane_shape.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <sstream>
#include <string>
#include <utility>

namespace inkwell::filters {

namespace {

std::string value_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool known_format(GBufferFormat f) { return gbuffer_format_bits(f) != 0; }

// A plane that is present must be width x height x channels.
Status check_plane(const gbuffer::GBuffer& gb, const char* semantic, int channels, const PlaneF*& out) {
  out = gb.find(semantic);
  if (!out) return {};
  return detail::check_shape(gb, *out, std::string(semantic) + " plane", channels);
}

Status check_inputs(const gbuffer::GBuffer& gb, GBufferFormat f, const PlaneF*& normal, const PlaneF*& depth) {
  if (!known_format(f)) {
    return Status::usage_error("format " + std::to_string(static_cast<int>(f)) +
                               " is not one of float32, rgba16, rgba8");
  }
  if (gb.width < 0 || gb.height < 0) {
    return Status::input_error("size " + std::to_string(gb.width) + "x" + std::to_string(gb.height) +
                               " is negative");
  }
  INKWELL_TRY(check_plane(gb, gbuffer::kNormal, 3, normal));
  INKWELL_TRY(check_plane(gb, gbuffer::kDepth, 1, depth));
  if (gb.valid.empty()) return {};
  return detail::check_shape(gb, gb.valid, "valid mask", 1);
}

// Every valid pixel: finite normal, depth > 0 and finite; min / max of the valid depths.
Status scan_valid(const gbuffer::GBuffer& gb, const PlaneF* normal, const PlaneF* depth, DepthRange& data_range) {
  const size_t n = static_cast<size_t>(gb.width) * gb.height;
  const bool all_valid = gb.valid.empty();
  bool any = false;
  for (size_t p = 0; p < n; ++p) {
    if (!all_valid && gb.valid.data[p] == 0) continue;
    if (normal) {
      for (int c = 0; c < 3; ++c) {
        const float v = normal->data[p * 3 + static_cast<size_t>(c)];
        if (!std::isfinite(v)) {
          return Status::input_error("normal at " + detail::pixel_text(p, gb.width) + " channel " +
                                     std::to_string(c) + " = " + value_text(v) +
                                     " on a valid pixel is not finite");
        }
      }
    }
    if (depth) {
      const float z = depth->data[p];
      if (!(std::isfinite(z) && z > 0)) {
        return Status::input_error("depth at " + detail::pixel_text(p, gb.width) + " = " + value_text(z) +
                                   " on a valid pixel: the 1/z encoding needs depth > 0 and finite");
      }
      data_range.near_depth = any ? std::min(data_range.near_depth, z) : z;
      data_range.far_depth = any ? std::max(data_range.far_depth, z) : z;
      any = true;
    }
  }
  return {};
}

void pack_float32(const gbuffer::GBuffer& gb, const PlaneF* normal, const PlaneF* depth, PackedGBuffer& out) {
  const size_t n = static_cast<size_t>(gb.width) * gb.height;
  out.texels_f32.assign(n * 4, 0.f);
  for (size_t p = 0; p < n; ++p) {
    if (normal) {
      for (size_t c = 0; c < 3; ++c) out.texels_f32[p * 4 + c] = normal->data[p * 3 + c];
    }
    if (depth) out.texels_f32[p * 4 + 3] = depth->data[p];
  }
}

void pack_rgba(const gbuffer::GBuffer& gb, const PlaneF* normal, const PlaneF* depth, PackedGBuffer& out) {
  const size_t n = static_cast<size_t>(gb.width) * gb.height;
  const std::uint32_t N = detail::max_code(out.format);
  const bool all_valid = gb.valid.empty();
  const detail::DepthCodec codec(out.range, N);
  out.texels.assign(n * 4, 0);
  for (size_t p = 0; p < n; ++p) {
    if (!all_valid && gb.valid.data[p] == 0) continue;  // background stays cleared to 0
    if (normal) {
      for (size_t c = 0; c < 3; ++c) out.texels[p * 4 + c] = detail::encode_normal(normal->data[p * 3 + c], N);
    }
    if (depth) {
      double z = depth->data[p];
      if (z < out.range.near_depth || z > out.range.far_depth) {
        z = std::clamp(z, static_cast<double>(out.range.near_depth), static_cast<double>(out.range.far_depth));
        ++out.clamped_depths;
      }
      out.texels[p * 4 + 3] = codec.encode(z);
    }
  }
}

}  // namespace

const char* to_string(GBufferFormat f) {
  switch (f) {
    case GBufferFormat::Float32: return "float32";
    case GBufferFormat::Rgba16: return "rgba16";
    case GBufferFormat::Rgba8: return "rgba8";
  }
  return "unknown";
}

bool parse_gbuffer_format(const std::string& name, GBufferFormat& out) {
  for (GBufferFormat f : {GBufferFormat::Float32, GBufferFormat::Rgba16, GBufferFormat::Rgba8}) {
    if (name == to_string(f)) {
      out = f;
      return true;
    }
  }
  return false;
}

int gbuffer_format_bits(GBufferFormat f) {
  switch (f) {
    case GBufferFormat::Float32: return 32;
    case GBufferFormat::Rgba16: return 16;
    case GBufferFormat::Rgba8: return 8;
  }
  return 0;
}

double depth_step_rel(GBufferFormat f, const DepthRange& r) {
  const std::uint32_t N = detail::max_code(f);
  if (N == 0 || !(r.near_depth > 0) || !(r.far_depth > r.near_depth)) return 0;
  return std::log(static_cast<double>(r.far_depth) / r.near_depth) / N;
}

Status validate(const DepthRange& r) {
  if (r.near_depth == 0 && r.far_depth == 0) return {};  // from the data
  const std::string text = "depth range near=" + value_text(r.near_depth) + " far=" + value_text(r.far_depth);
  if (!(std::isfinite(r.near_depth) && r.near_depth > 0)) {
    return Status::usage_error(text + ": near_depth must be > 0 and finite");
  }
  if (!std::isfinite(r.far_depth)) return Status::usage_error(text + ": far_depth must be finite");
  if (r.near_depth > r.far_depth) return Status::usage_error(text + " is empty");
  return {};
}

Status pack_gbuffer(const gbuffer::GBuffer& gb, GBufferFormat f, PackedGBuffer& out, DepthRange range) {
  try {
    const PlaneF* normal = nullptr;
    const PlaneF* depth = nullptr;
    INKWELL_TRY(check_inputs(gb, f, normal, depth).with_context("pack"));
    INKWELL_TRY(validate(range).with_context("pack"));

    PackedGBuffer packed;
    packed.format = f;
    packed.width = gb.width;
    packed.height = gb.height;
    packed.has_normal = normal != nullptr;
    packed.has_depth = depth != nullptr;
    packed.valid = gb.valid;
    packed.normal_space = gb.normal_space;
    packed.range = range;
    if (f == GBufferFormat::Float32) {
      pack_float32(gb, normal, depth, packed);
    } else {
      DepthRange data_range;
      INKWELL_TRY(scan_valid(gb, normal, depth, data_range).with_context("pack"));
      const bool from_data = range.near_depth == 0 && range.far_depth == 0;
      if (!depth) packed.range = {};
      else if (from_data) packed.range = data_range;  // {0, 0} when no pixel is valid
      pack_rgba(gb, normal, depth, packed);
    }
    out = std::move(packed);
    return {};
  } catch (const std::bad_alloc&) {
    return Status::input_error("pack: out of memory for " + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + " texels");
  }
}

}  // namespace inkwell::filters
