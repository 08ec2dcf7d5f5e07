// The G-buffer the ink benches read: an EXR's planes for the default ink (depth, normal, ids
// when present, the beauty when asked), normals brought to view space by a camera.json.
#pragma once

#include <inkwell/filters/ink.h>
#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/exr_io.h>

#include <cstdio>
#include <optional>

namespace inkwell::bench {

/// exr's planes (cam: camera.json or nullptr); nullopt with the reason on stderr.
inline std::optional<gbuffer::GBuffer> read_ink_gbuffer(const char* exr, const char* cam, bool beauty) {
  namespace gb = inkwell::gbuffer;
  gb::ReadParams rp;
  rp.semantics = filters::ink_semantics(filters::InkParams{}, {gb::kDepth, gb::kNormal});
  if (beauty) rp.semantics.push_back(gb::kColor);
  rp.optional_semantics = {gb::kObjectId, gb::kMaterialId};
  auto g = gb::read_gbuffer(exr, rp);
  if (!g) {
    std::fprintf(stderr, "%s\n", g.status().message().c_str());
    return std::nullopt;
  }
  if (cam) {
    auto c = gb::load_camera_json(cam, gb::CameraUse::Normals);
    if (!c || !gb::normals_to_view(*g, *c).ok()) {
      std::fprintf(stderr, "%s: cannot bring normals to view space\n", cam);
      return std::nullopt;
    }
  }
  return std::move(*g);
}

}  // namespace inkwell::bench
