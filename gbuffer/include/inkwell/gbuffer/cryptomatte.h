// Cryptomatte (Psyop's specification, version 1.1.0: github.com/Psyop/Cryptomatte,
// specification/cryptomatte_specification.rtf, and the poster IDmattes_poster.pdf): object, material and
// asset ids as they come out of production renderers, read as inkwell's integer id planes.
//
// A Cryptomatte layer NAME (Blender "ViewLayer.CryptoObject", Arnold "crypto_object") is
// described in the header by attributes cryptomatte/<key>/name, hash ("MurmurHash3_32"),
// conversion ("uint32_to_float32") and manifest (JSON {"object name": "8 hex digits"}) or
// manif_file (a sidecar JSON file, relative to the EXR's folder). Its pixels are channel sets
// NAME00, NAME01, ... each holding two ranks as (id, coverage, id, coverage) in R,G,B,A; rank 0
// (NAME00.R) is the id with the most coverage in the pixel. An id is the 32-bit hash of the name,
// its bits read as a float; 0 is "nothing" (a hash never is: the conversion keeps the exponent
// in [1, 254]).
//
// The id of a pixel is the one with the most coverage summed over every rank the file carries,
// "nothing" (0) left out: rank 0 should be that id, but Blender 3.4 ranks its material and asset
// layers before it merges the entries of objects that share a material (13 pixels of
// tests/data/production/gbuffer.exr have rank 1 covering more than rank 0). Taking an id that
// exists, never a blend of two, keeps id lines from fringing: a filtered id pass would invent a
// third id along every edge and draw a line there. The hash floats are then turned into small
// integer labels (1, 2, ...) through the manifest, so that every id plane obeys gbuffer.h's
// "integer-valued, 0 = background".
#pragma once

#include <inkwell/gbuffer/pass_presets.h>
#include <inkwell/gbuffer/plane.h>
#include <inkwell/gbuffer/status.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace inkwell::gbuffer {

struct CryptomatteLayer {
  std::string key;         ///< the <key> of its header attributes ("542cafa")
  std::string name;        ///< "ViewLayer.CryptoObject"
  std::string hash;        ///< "MurmurHash3_32" (the specification's only one)
  std::string conversion;  ///< "uint32_to_float32"
  /// Manifest entries (name, hash), in the order the file gives them; empty without a manifest.
  std::vector<std::pair<std::string, std::uint32_t>> manifest;
  std::string manifest_source;  ///< "header", the sidecar's path, or "" (none)
  /// The channels of every rank, as (id, coverage) pairs in rank order: NAME00.r, NAME00.g,
  /// NAME00.b, NAME00.a, NAME01.r, ...; empty when the file has no NAME00 set.
  std::vector<std::string> channels;
  std::string id_type;          ///< the ids' sample type: "float" as the specification asks, or "half"
  int ranks() const { return static_cast<int>(channels.size() / 2); }
  std::vector<std::string> problems;  ///< what is wrong with it (a bad manifest, no channels), for warnings
};

/// What a layer holds, from its name's last component ("CryptoObject", "crypto_material",
/// "CryptoAsset", any case): "object", "material", "asset", or "" (a user-named layer).
std::string cryptomatte_kind(const std::string& name);

/// The view layer a Cryptomatte belongs to: "ViewLayer" for "ViewLayer.CryptoObject", "" for
/// "crypto_object".
std::string cryptomatte_view_layer(const std::string& name);

/// The Cryptomatte layers described by `attributes` (string header attributes, name -> value, of
/// every part) among the file's channels (`channel_types`: name -> "half", "float", "uint"), in
/// key order. `exr_path` locates a sidecar manifest. A layer with a broken manifest or missing
/// channels is still listed, with `problems` saying what is wrong.
std::vector<CryptomatteLayer> find_cryptomattes(const std::map<std::string, std::string>& attributes,
                                                const std::map<std::string, std::string>& channel_types,
                                                const std::string& exr_path);

/// The --ch overrides that name a Cryptomatte layer (object_id=ViewLayer.CryptoAsset, or without
/// its view layer: object_id=CryptoAsset): taken out of `overrides` (map_passes would look for a
/// channel of that name) and returned as semantic -> layer name.
std::map<std::string, std::string> take_cryptomatte_overrides(std::map<std::string, std::string>& overrides,
                                                              const std::vector<CryptomatteLayer>& layers);

/// object_id and material_id from Cryptomatte where `mapping` has no pass for them: the layer
/// `chosen` names (take_cryptomatte_overrides), else the object (material) layer of the view
/// layer read (mapping.layer), else the only one of that kind. A plane read from Cryptomatte has
/// the layer's `channels` (2 per rank, not the plane's 1) and matched preset "cryptomatte",
/// pass = the layer's name. Returns what
/// to tell the user: a Cryptomatte left unused beside a named id pass (and the --ch that reads
/// it), several candidates, a layer's problems ("warning: " lines).
/// Only the planes in `planes` are considered.
std::vector<std::string> map_cryptomattes(PassMapping& mapping, const std::vector<CryptomatteLayer>& layers,
                                          const std::map<std::string, std::string>& chosen, const std::string& path,
                                          const std::vector<std::string>& planes);

/// The view layer to read when none is chosen, with the Cryptomatte ids counted as planes: "" when
/// map_passes' own choice (the layer with the most planes it knows) has as many planes as any,
/// else the first layer in file order with more. Without it a delivery whose only ids are
/// Cryptomatte reads a layer of normal and depth alone as readily as the one with ids.
/// Cost: one map_passes per view layer.
std::string layer_counting_cryptomatte(const std::vector<std::string>& file_channels, const std::string& preset,
                                       const std::vector<CryptomatteLayer>& layers);

/// The layer named `name` among `layers`, or nullptr.
const CryptomatteLayer* find_cryptomatte(const std::vector<CryptomatteLayer>& layers, const std::string& name);

/// Parses a manifest's JSON text ({"name": "hex", ...}). Usage-free: errors are Input errors
/// naming `what` (the file or "cryptomatte/<key>/manifest").
Expected<std::vector<std::pair<std::string, std::uint32_t>>> parse_cryptomatte_manifest(const std::string& text,
                                                                                        const std::string& what);

/// The float a name's hash is stored as (uint32_to_float32: the bits as they are).
float cryptomatte_id_float(std::uint32_t hash);

/// The id covering most of each pixel from `ranks` (2R channels: id, coverage per rank, as
/// CryptomatteLayer::channels): coverage summed per distinct id over the ranks, "nothing" (0) and
/// non-finite ids left out, ties to the lower rank; 0 where no id has coverage. Cost: O(pixels R^2).
PlaneF cryptomatte_top_ids(const PlaneF& ranks);

/// Replaces the hash floats of `ids` (1 channel, cryptomatte_top_ids) by integer labels: the manifest's names
/// in name order get 1..M; hashes the manifest lacks get M+1, ... in hash order; 0 stays 0.
/// Returns the label -> name table (index = label; [0] = "", unnamed hashes "hash 8a1f...").
/// Cost: one pass and a sort of the distinct ids.
std::vector<std::string> cryptomatte_ids_to_labels(PlaneF& ids, const CryptomatteLayer& layer);

/// "labels from Cryptomatte ViewLayer.CryptoObject (...): 1 ball_1, 2 ball_2, ... (8 names from
/// the header's manifest)": at most `max_names` names, then how many more.
std::string describe_labels(const CryptomatteLayer& layer, const std::vector<std::string>& labels, size_t max_names = 12);

}  // namespace inkwell::gbuffer
