// Pass-name presets: which file channels make up each semantic plane.
//
// A preset is a list of candidate channel names per semantic plane; a file
// matches a semantic when all its channels exist. Blender's names carry a view
// layer prefix (`ViewLayer.Normal.X`), matched for any layer name. Overrides in
// oiiotool's `--ch` style (`normal=Layer.N` -> Layer.N.X/Y/Z or Layer.N.R/G/B;
// `depth=Z`; `normal=nx,ny,nz` explicit) always win over the preset.
#pragma once

#include <inkwell/gbuffer/status.h>

#include <map>
#include <string>
#include <vector>

namespace inkwell::gbuffer {

struct PassMapping {
  std::string preset;  ///< "blender", "arnold", "nuke", "generic" or "override"
  /// semantic -> file channel names, in plane channel order (e.g. normal -> X,Y,Z).
  /// color lists 4 names (R,G,B,A) or 3 when the file has no alpha; the reader then sets alpha = 1.
  std::map<std::string, std::vector<std::string>> channels;
  /// Presets consulted, in order: all of preset_names() when auto-detecting, else the one
  /// asked for. require_semantics names them in its message.
  std::vector<std::string> tried;
  /// The view layer read ("ViewLayer" for ViewLayer.Normal.X), "" when the names carry none.
  std::string layer;
};

/// The view layers of a file: the first name component of every channel with at least two
/// dots ("ViewLayer" of "ViewLayer.Normal.X"; N.X and Z carry none), in file order.
std::vector<std::string> layer_names(const std::vector<std::string>& file_channels);

/// "ViewLayer" for "ViewLayer.Normal.X"; "" for a name with fewer than two dots.
std::string layer_of(const std::string& channel);

/// Names of the built-in presets, in auto-detection order.
const std::vector<std::string>& preset_names();

/// Parse "semantic=channels" overrides (as given to --ch). Error names the bad item.
Expected<std::map<std::string, std::string>> parse_channel_overrides(const std::vector<std::string>& items);

/// Map file channels to semantics. `preset` empty = auto-detect (first preset
/// that finds a normal or depth pass wins; ties broken by how many semantics it finds).
/// `layer` non-empty: only channels named "<layer>.<pass>" are matched, by every preset (the
/// prefix taken off); Input error naming the layers there are when none is. Empty: the blender
/// preset takes the layer with the most planes, the first in file order on a tie.
/// Never fails for a missing semantic: callers decide what they need (see require_semantics).
Expected<PassMapping> map_passes(const std::vector<std::string>& file_channels,
                                 const std::string& preset = "",
                                 const std::map<std::string, std::string>& overrides = {},
                                 const std::string& layer = "");

/// Error unless every semantic in `needed` is mapped. The message names the
/// file, lists the channels found and the presets tried, e.g.
/// "shot.exr: no normal pass (found: R,G,B,A,Z; tried presets blender, arnold, nuke, generic)".
Status require_semantics(const std::string& file, const PassMapping& mapping,
                         const std::vector<std::string>& file_channels,
                         const std::vector<std::string>& needed);

}  // namespace inkwell::gbuffer
