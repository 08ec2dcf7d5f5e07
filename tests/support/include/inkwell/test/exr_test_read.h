// Reading named EXR channels with OpenImageIO, for the golden and sweep tests only:
// they must not depend on inkwell's own G-buffer reader (tested on its own).
#pragma once

#include <inkwell/gbuffer/gbuffer.h>

#include <OpenImageIO/imageio.h>

#include <string>
#include <vector>

namespace inkwell::test {

/// Channels `names` of part 0 of `path`, interleaved in the order given; empty plane + `error` on failure.
inline PlaneF read_exr_channels(const std::string& path, const std::vector<std::string>& names, std::string& error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    error = path + ": " + OIIO::geterror();
    return {};
  }
  const OIIO::ImageSpec& spec = in->spec();
  PlaneF out(spec.width, spec.height, static_cast<int>(names.size()));
  std::vector<float> one(static_cast<size_t>(spec.width) * spec.height);
  for (size_t c = 0; c < names.size(); ++c) {
    const int index = spec.channelindex(names[c]);
    if (index < 0) {
      error = path + ": no channel " + names[c];
      return {};
    }
    if (!in->read_image(0, 0, index, index + 1, OIIO::TypeDesc::FLOAT, one.data())) {
      error = path + ": " + in->geterror();
      return {};
    }
    for (size_t p = 0; p < one.size(); ++p) out.data[p * names.size() + c] = one[p];
  }
  return out;
}

/// A Blender G-buffer as detect_ink sees it: depth, normal, valid = depth < 1e9 (Blender's 1e10 background).
inline bool read_blender_gbuffer(const std::string& path, gbuffer::GBuffer& gb, std::string& error) {
  PlaneF depth = read_exr_channels(path, {"ViewLayer.Depth.Z"}, error);
  PlaneF normal = read_exr_channels(path, {"ViewLayer.Normal.X", "ViewLayer.Normal.Y", "ViewLayer.Normal.Z"}, error);
  if (depth.empty() || normal.empty()) return false;
  gb = gbuffer::GBuffer{};
  gb.width = depth.width;
  gb.height = depth.height;
  gb.valid = Mask(depth.width, depth.height, 1, 0);
  for (size_t p = 0; p < depth.pixel_count(); ++p) gb.valid.data[p] = depth.data[p] < 1e9f ? 1 : 0;
  gb.planes[gbuffer::kDepth] = std::move(depth);
  gb.planes[gbuffer::kNormal] = std::move(normal);
  gb.normal_space = gbuffer::NormalSpace::World;
  return true;
}

/// The six public scenes (README.md in ../shared/data/scenes).
inline const std::vector<std::string>& public_scenes() {
  static const std::vector<std::string> scenes = {"bunny", "far", "mechanical", "open", "suzanne_trio",
                                                  "suzanne_trio_1080p"};
  return scenes;
}

}  // namespace inkwell::test
