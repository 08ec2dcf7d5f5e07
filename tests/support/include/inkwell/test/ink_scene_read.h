// The public scenes as detect_ink sees them in the ink sweep / invariance tests: depth, world
// normals and valid = depth < 1e9 (exr_test_read.h), plus IndexOB / IndexMA as the object and
// material id planes. Read with OpenImageIO directly, not through inkwell::gbuffer.
#pragma once

#include <inkwell/test/exr_test_read.h>
#include <inkwell/test/shared_data.h>

#include <string>

namespace inkwell::test {

/// scenes/<name>/gbuffer.exr with ids; "" on success, else the error.
inline std::string read_scene_with_ids(const std::string& path, gbuffer::GBuffer& gb) {
  std::string error;
  if (!read_blender_gbuffer(path, gb, error)) return error;
  PlaneF ob = read_exr_channels(path, {"ViewLayer.IndexOB.X"}, error);
  PlaneF ma = read_exr_channels(path, {"ViewLayer.IndexMA.X"}, error);
  if (ob.empty() || ma.empty()) return error;
  gb.planes[gbuffer::kObjectId] = std::move(ob);
  gb.planes[gbuffer::kMaterialId] = std::move(ma);
  return "";
}

}  // namespace inkwell::test
