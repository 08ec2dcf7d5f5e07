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

/// How one semantic plane was found: which preset's pass name matched, and what that renderer
/// writes under it (docs/gbuffer.md has the table, with the renderers' documentation cited).
struct PlaneMatch {
  std::string preset;  ///< the first preset (table order) whose name matched; "override" for --ch; "cryptomatte" (cryptomatte.h)
  std::string pass;    ///< the pass name as the preset lists it ("N", "VRayNormals", "Depth")
  std::vector<std::string> shared_with;  ///< later presets that list the same name ("redshift")
  /// normal: "world", "view" (+Z towards the viewer, +Y up), "view_left_handed" (RenderMan's
  /// camera space: +Z away from the viewer), or "" when the presets sharing the name disagree.
  std::string normal_space;
  /// depth: the convention the renderer writes under this name ("planar", "inverse",
  /// "normalized"), "" when the presets sharing the name disagree (planar is then assumed).
  std::string depth;
  /// Other presets' names for the same plane that the file also has, e.g. "nuke: depth.Z":
  /// the file could mean either, and the first one was read.
  std::vector<std::string> others;
};

struct PassMapping {
  /// The preset whose names explain the most planes found (table order on a tie), "override"
  /// when --ch gave every plane, "" when nothing matched.
  std::string preset;
  /// semantic -> file channel names, in plane channel order (e.g. normal -> X,Y,Z).
  /// color lists 4 names (R,G,B,A) or 3 when the file has no alpha; the reader then sets alpha = 1.
  std::map<std::string, std::vector<std::string>> channels;
  /// semantic -> how it was matched (every key of `channels` has one).
  std::map<std::string, PlaneMatch> matched;
  /// Presets consulted, in order: all of preset_names() when auto-detecting, else the one
  /// asked for. require_semantics names them in its message.
  std::vector<std::string> tried;
  /// The view layer read ("ViewLayer" for ViewLayer.Normal.X), "" when the names carry none.
  std::string layer;
};

/// One line per mapped plane, for `inkwell info` and the trace:
/// "normal <- N.X, N.Y, N.Z: arnold's N (also redshift's, karma's, generic's); world space".
std::vector<std::string> describe_mapping(const PassMapping& mapping);

/// Warnings for the guesses in `mapping` among `planes`: a plane several presets name
/// differently in this file (the first was read; the --ch that reads the other is given).
std::vector<std::string> mapping_warnings(const std::string& file, const PassMapping& mapping,
                                          const std::vector<std::string>& planes);

/// The view layers of a file: the first name component of every channel with at least two
/// dots ("ViewLayer" of "ViewLayer.Normal.X"; N.X and Z carry none), in file order.
std::vector<std::string> layer_names(const std::vector<std::string>& file_channels);

/// "ViewLayer" for "ViewLayer.Normal.X"; "" for a name with fewer than two dots.
std::string layer_of(const std::string& channel);

/// Names of the built-in presets, in auto-detection order.
const std::vector<std::string>& preset_names();

/// Parse "semantic=channels" overrides (as given to --ch). Error names the bad item.
Expected<std::map<std::string, std::string>> parse_channel_overrides(const std::vector<std::string>& items);

/// Map file channels to semantics, each plane on its own. `preset` empty = auto-detect: every
/// preset is tried for every plane, in preset_names() order, and the first whose name is in the
/// file wins (so N.X/N.Y/N.Z beside Nuke's depth.Z reads both); a given preset: only its names.
/// A pass name matches with any of the channel suffixes EXR writers use (N.X/N.Y/N.Z,
/// N.R/N.G/N.B, N.x/N.y/N.z, N.red/N.green/N.blue; Z, Z.Z, Z.R, ...; for colour also the bare
/// R,G,B,A of a beauty).
/// `layer` non-empty: only channels named "<layer>.<pass>" are matched, by every preset (the
/// prefix taken off); Input error naming the layers there are when none is. Empty: the blender
/// preset takes the layer with the most planes, the first in file order on a tie.
/// Never fails for a missing semantic: callers decide what they need (see require_semantics).
Expected<PassMapping> map_passes(const std::vector<std::string>& file_channels,
                                 const std::string& preset = "",
                                 const std::map<std::string, std::string>& overrides = {},
                                 const std::string& layer = "");

/// The channels of the position pass that read.depth=position or camera_position reads: `name`
/// (--ch depth=NAME) when given, else the first of Position (Blender), P (Arnold, Redshift,
/// Karma, RenderMan), __Pworld, Pworld, Pcam that the file has, inside `layer` when given; any
/// vector spelling (P.X/P.Y/P.Z, P.R/P.G/P.B, ...). Empty when none is there; `tried` then
/// lists what was looked for.
std::vector<std::string> find_position_pass(const std::vector<std::string>& file_channels, const std::string& layer,
                                            const std::string& name, std::vector<std::string>* tried);

/// Error unless every semantic in `needed` is mapped. The message names the
/// file, lists the channels found and the presets tried, e.g.
/// "shot.exr: no normal pass (found: R,G,B,A,Z; tried presets blender, arnold, ...)", with
/// "in layer X" when a layer was chosen.
Status require_semantics(const std::string& file, const PassMapping& mapping,
                         const std::vector<std::string>& file_channels,
                         const std::vector<std::string>& needed);

}  // namespace inkwell::gbuffer
