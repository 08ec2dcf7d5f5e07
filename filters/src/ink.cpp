// detect_ink: wires the validity masks and the two edge classifiers together.
#include <inkwell/filters/ink.h>

#include "ink_internal.h"

#include <algorithm>
#include <new>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::filters {

namespace {

std::string value_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool known_kernel(KernelKind k) {
  KernelKind parsed;
  return parse_kernel_kind(to_string(k), parsed);
}

// A plane the params need: present, width x height, `channels` channels, sized consistently.
Status find_plane(const gbuffer::GBuffer& gb, const char* semantic, int channels, const char* reason,
                  const PlaneF*& out) {
  out = gb.find(semantic);
  if (!out) return Status::input_error(std::string("ink: needs the ") + semantic + " plane (" + reason + ")");
  if (!out->same_size(gb.width, gb.height) || out->channels != channels ||
      out->data.size() != out->pixel_count() * static_cast<size_t>(channels)) {
    std::ostringstream s;
    s << "ink: the " << semantic << " plane is " << out->width << "x" << out->height << "x" << out->channels
      << ", expected " << gb.width << "x" << gb.height << "x" << channels;
    return Status::input_error(s.str());
  }
  return {};
}

// gb.valid, or all-valid when the G-buffer carries no mask.
Status validity(const gbuffer::GBuffer& gb, Mask& out) {
  if (gb.valid.empty()) {
    out = Mask(gb.width, gb.height, 1, 1);
    return {};
  }
  if (!gb.valid.same_size(gb.width, gb.height) || gb.valid.channels != 1 ||
      gb.valid.data.size() != gb.valid.pixel_count()) {
    std::ostringstream s;
    s << "ink: the valid mask is " << gb.valid.width << "x" << gb.valid.height << "x" << gb.valid.channels
      << ", expected " << gb.width << "x" << gb.height << "x1";
    return Status::input_error(s.str());
  }
  out = gb.valid;
  for (auto& v : out.data) v = v ? 1 : 0;  // any non-zero byte is a surface
  return {};
}

}  // namespace

Status validate(const InkParams& p) {
  if (!known_kernel(p.kernel)) {
    return Status::usage_error("ink: kernel = " + std::to_string(static_cast<int>(p.kernel)) +
                               " is not one of sobel3, sobel5, scharr3, prewitt3");
  }
  // Written as !(inside) so that NaN is rejected too.
  if (!(p.depth_threshold > 0 && p.depth_threshold <= 10)) {
    return Status::usage_error("ink: depth_threshold = " + value_text(p.depth_threshold) + " is outside (0, 10]");
  }
  if (!(p.crease_deg > 0 && p.crease_deg < 180)) {
    return Status::usage_error("ink: crease_deg = " + value_text(p.crease_deg) + " is outside (0, 180)");
  }
  return {};
}

std::vector<std::string> ink_semantics(const InkParams& p) {
  std::vector<std::string> out;
  if (p.silhouette) out.emplace_back(gbuffer::kDepth);
  if (p.crease) out.emplace_back(gbuffer::kNormal);
  return out;
}

Status detect_ink(const gbuffer::GBuffer& gb, InkMasks& out, const InkParams& p) {
  INKWELL_TRY(validate(p));
  if (gb.width <= 0 || gb.height <= 0) {
    return Status::input_error("ink: the G-buffer is empty (" + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + ")");
  }
  // Look up only what the params need: a plane they do not need is never read.
  const PlaneF* depth = nullptr;
  const PlaneF* normal = nullptr;
  if (p.silhouette) INKWELL_TRY(find_plane(gb, gbuffer::kDepth, 1, "silhouette is on", depth));
  if (p.crease) INKWELL_TRY(find_plane(gb, gbuffer::kNormal, 3, "crease is on", normal));

  try {
    InkMasks masks;
    masks.coverage = PlaneF(gb.width, gb.height, 1, 0.f);
    if (p.silhouette || p.crease) {
      Mask valid;
      INKWELL_TRY(validity(gb, valid));
      const Mask footprint = detail::erode_box(valid, kernel_weights(p.kernel).radius());
      if (p.silhouette) {
        masks.silhouette = detail::background_boundary(valid);
        PlaneF jumps;
        INKWELL_TRY(detail::depth_edges(*depth, valid, footprint, p.kernel, p.depth_threshold, jumps)
                        .with_context("ink"));
        for (size_t i = 0; i < jumps.data.size(); ++i)
          masks.silhouette.data[i] = std::max(masks.silhouette.data[i], jumps.data[i]);
      }
      if (p.crease) {
        INKWELL_TRY(detail::normal_edges(*normal, valid, footprint, p.kernel, p.crease_deg, masks.crease)
                        .with_context("ink"));
        if (p.silhouette)  // a pixel that is both is a silhouette
          for (size_t i = 0; i < masks.crease.data.size(); ++i)
            if (masks.silhouette.data[i] > 0) masks.crease.data[i] = 0.f;
      }
    }
    for (const PlaneF* m : {&masks.silhouette, &masks.crease})
      if (!m->empty())
        for (size_t i = 0; i < m->data.size(); ++i)
          masks.coverage.data[i] = std::max(masks.coverage.data[i], m->data[i]);
    out = std::move(masks);
  } catch (const std::bad_alloc&) {
    return Status::input_error("ink: out of memory for the masks of a " + std::to_string(gb.width) + "x" +
                               std::to_string(gb.height) + " G-buffer");
  }
  return {};
}

}  // namespace inkwell::filters
