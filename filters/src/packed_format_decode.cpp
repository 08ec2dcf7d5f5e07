// unpack_gbuffer and quantize_through (packed_format.h).
#include <inkwell/filters/packed_format.h>

#include "band_filter.h"
#include "packed_format_internal.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::filters {

namespace {

Status check_packed(const PackedGBuffer& p, bool& any_valid) {
  if (gbuffer_format_bits(p.format) == 0) {
    return Status::input_error("format " + std::to_string(static_cast<int>(p.format)) +
                               " is not one of float32, rgba16, rgba8");
  }
  const std::string size = std::to_string(p.width) + "x" + std::to_string(p.height);
  if (p.width < 0 || p.height < 0) return Status::input_error("size " + size + " is negative");
  const size_t n = static_cast<size_t>(p.width) * p.height;
  const bool f32 = p.format == GBufferFormat::Float32;
  const size_t have = f32 ? p.texels_f32.size() : p.texels.size();
  if (have != n * 4) {
    return Status::input_error(std::string(f32 ? "texels_f32" : "texels") + " holds " + std::to_string(have) +
                               " values, expected " + std::to_string(n * 4) + " (" + size + " RGBA)");
  }
  if (!p.valid.empty() &&
      (!p.valid.same_size(p.width, p.height) || p.valid.channels != 1 || p.valid.data.size() != n)) {
    return Status::input_error("the valid mask is " + std::to_string(p.valid.width) + "x" +
                               std::to_string(p.valid.height) + "x" + std::to_string(p.valid.channels) +
                               ", expected " + size + "x1");
  }
  any_valid = p.valid.empty() ? n > 0 : false;
  for (size_t i = 0; i < p.valid.data.size() && !any_valid; ++i) any_valid = p.valid.data[i] != 0;
  if (f32) return {};

  const std::uint32_t N = detail::max_code(p.format);
  for (size_t i = 0; i < p.texels.size(); ++i) {
    if (p.texels[i] > N) {
      return Status::input_error("texel " + detail::pixel_text(i / 4, p.width) + " channel " +
                                 std::to_string(i % 4) + " = " + std::to_string(p.texels[i]) + " exceeds " +
                                 std::to_string(N) + " for " + to_string(p.format));
    }
  }
  if (p.has_depth && any_valid) {
    if (p.range.near_depth == 0 && p.range.far_depth == 0) {
      return Status::input_error("depth range near=0 far=0 is missing, but some pixels are valid");
    }
    const Status s = validate(p.range);
    if (!s.ok()) return Status::input_error(s.message());
  }
  return {};
}

void unpack_float32(const PackedGBuffer& p, gbuffer::GBuffer& out) {
  const size_t n = static_cast<size_t>(p.width) * p.height;
  if (p.has_normal) {
    PlaneF normal(p.width, p.height, 3);
    for (size_t i = 0; i < n; ++i)
      for (size_t c = 0; c < 3; ++c) normal.data[i * 3 + c] = p.texels_f32[i * 4 + c];
    out.planes[gbuffer::kNormal] = std::move(normal);
  }
  if (p.has_depth) {
    PlaneF depth(p.width, p.height, 1);
    for (size_t i = 0; i < n; ++i) depth.data[i] = p.texels_f32[i * 4 + 3];
    out.planes[gbuffer::kDepth] = std::move(depth);
  }
}

// Raw decode 2 code / N - 1, then renormalise unless the vector is within quantization of zero
// (length <= sqrt(3) / N: a zero normal decodes to (1, 1, 1) / N and stays that).
void decode_normal(const std::uint16_t* texel, double two_over_n, double zero_radius2, bool renormalize,
                   float* n) {
  const double v[3] = {texel[0] * two_over_n - 1.0, texel[1] * two_over_n - 1.0, texel[2] * two_over_n - 1.0};
  const double len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double scale = renormalize && len2 > zero_radius2 ? 1.0 / std::sqrt(len2) : 1.0;
  for (int c = 0; c < 3; ++c) n[c] = static_cast<float>(v[c] * scale);
}

// Every depth code's value, computed once: N + 1 entries (256 or 65,536), fewer than the pixels
// of any frame worth packing, and each pixel is then a lookup instead of an exp.
void unpack_rgba(const PackedGBuffer& p, const UnpackParams& u, gbuffer::GBuffer& out) {
  const std::uint32_t N = detail::max_code(p.format);
  const bool all_valid = p.valid.empty();
  PlaneF normal(p.has_normal ? p.width : 0, p.has_normal ? p.height : 0, 3);
  PlaneF depth(p.has_depth ? p.width : 0, p.has_depth ? p.height : 0, 1);
  const double two_over_n = 2.0 / N, zero_radius2 = 3.0 / (static_cast<double>(N) * N) * (1 + 1e-6);
  std::vector<float> depth_of;
  if (p.has_depth) {
    const detail::DepthCodec codec(p.range, N);
    depth_of.resize(N + 1);
    for (std::uint32_t c = 0; c <= N; ++c) depth_of[c] = codec.decode(static_cast<std::uint16_t>(c));
  }
  const size_t w = static_cast<size_t>(p.width);
  detail::for_each_band(p.height, detail::kBandRows, [&](int, int y0, int y1) {
    for (size_t i = static_cast<size_t>(y0) * w; i < static_cast<size_t>(y1) * w; ++i) {
      if (!all_valid && p.valid.data[i] == 0) continue;  // background decodes to 0
      const std::uint16_t* texel = &p.texels[i * 4];
      if (p.has_normal) decode_normal(texel, two_over_n, zero_radius2, u.renormalize, &normal.data[i * 3]);
      if (p.has_depth) depth.data[i] = depth_of[texel[3]];
    }
  });
  if (p.has_normal) out.planes[gbuffer::kNormal] = std::move(normal);
  if (p.has_depth) {
    out.planes[gbuffer::kDepth] = std::move(depth);
    out.depth_step_rel = static_cast<float>(depth_step_rel(p.format, p.range));
  }
}

}  // namespace

Status unpack_gbuffer(const PackedGBuffer& p, gbuffer::GBuffer& out, const UnpackParams& u) {
  try {
    bool any_valid = false;
    INKWELL_TRY(check_packed(p, any_valid).with_context("unpack"));
    gbuffer::GBuffer gb;
    gb.width = p.width;
    gb.height = p.height;
    gb.valid = p.valid;
    gb.normal_space = p.normal_space;
    if (p.format == GBufferFormat::Float32) unpack_float32(p, gb);
    else unpack_rgba(p, u, gb);
    out = std::move(gb);
    return {};
  } catch (const std::bad_alloc&) {
    return Status::input_error("unpack: out of memory for " + std::to_string(p.width) + "x" +
                               std::to_string(p.height) + " planes");
  }
}

Status quantize_through(const gbuffer::GBuffer& gb, GBufferFormat f, gbuffer::GBuffer& out, DepthRange range,
                        const UnpackParams& u) {
  try {
    PackedGBuffer packed;
    INKWELL_TRY(pack_gbuffer(gb, f, packed, range).with_context("quantize_through"));
    if (f == GBufferFormat::Float32) {
      out = gb;  // identity: an exact copy
      return {};
    }
    gbuffer::GBuffer decoded;
    INKWELL_TRY(unpack_gbuffer(packed, decoded, u).with_context("quantize_through"));
    for (const auto& [name, plane] : gb.planes) {
      if (name != gbuffer::kNormal && name != gbuffer::kDepth) decoded.planes[name] = plane;
    }
    decoded.normal_space = gb.normal_space;
    decoded.intrinsics = gb.intrinsics;  // the camera is not packed, but view-dependent types need it
    decoded.notes = gb.notes;
    decoded.depth_step_rel = std::max(decoded.depth_step_rel, gb.depth_step_rel);  // a quantized source stays so
    out = std::move(decoded);
    return {};
  } catch (const std::bad_alloc&) {
    return Status::input_error("quantize_through: out of memory for " + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + " planes");
  }
}

}  // namespace inkwell::filters
