// Reading G-buffers from EXR (through OpenImageIO / OpenEXR), writing them back in Blender's
// layout (write_gbuffer), and writing images.
//
// read: single- and multi-part, scanline and tiled, half/float/uint channels.
// The output frame is the display window; pixels of a data window that lie
// outside it are dropped, display pixels the data window does not cover are
// background. Only the semantic planes asked for are decoded and converted.
// Sizes are checked against ReadLimits before anything is allocated.
// uint channels (ids) are read as integers and converted to float exactly
// (OIIO would otherwise normalise them to [0,1]). A multi-part file whose parts
// disagree on the display window is an error naming the parts (OpenEXR 3.1
// already refuses such files when opening them). OpenEXR's process-wide header
// limits are set once (2^24 px per side, 4096 px tiles) so absurd headers fail
// before anything is allocated; ReadLimits are checked on top.
// write: EXR (half or float), PNG/TIFF 8 or 16 bit sRGB-encoded once at the
// end; always to a temporary file in the target folder (anonymous, O_TMPFILE, where
// the file system has it), put in place on success, so a failed or killed run never
// leaves a partial file or replaces an input. Every write's result is checked (a full
// disk is an error naming the file and errno's text, never a truncated "success").
#pragma once

#include <inkwell/gbuffer/camera.h>
#include <inkwell/gbuffer/color_output.h>
#include <inkwell/gbuffer/cryptomatte.h>
#include <inkwell/gbuffer/depth_convention.h>
#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/pass_presets.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace inkwell::gbuffer {

/// Guards against absurd headers (described in read_limits_fields()).
struct ReadLimits {
  std::uint64_t max_pixels = 268'435'456;  // 16384 x 16384
  std::uint64_t max_bytes = 8ull << 30;    // 8 GiB
};
const FieldTable<ReadLimits>& read_limits_fields();

struct ChannelInfo {
  std::string name;
  std::string type;  ///< "half", "float", "uint"
  int part = 0;      ///< subimage (EXR part) index
};

struct ExrInfo {
  std::string path;
  int width = 0, height = 0;           ///< display window size
  int display_x = 0, display_y = 0;    ///< display window origin
  int parts = 1;
  bool tiled = false;
  std::vector<ChannelInfo> channels;   ///< all parts, in file order
  std::vector<CryptomatteLayer> cryptomattes;  ///< described in the headers (cryptomatte.h)
  std::vector<std::string> channel_names() const;
};

/// Sets OpenEXR's process-wide header limits (above), once per process; every reader here calls
/// it before opening a file. A host that wants tighter ones (a fuzzer) calls it first, then
/// narrows Imf::Header::setMaxImageSize / setMaxTileSize itself: no later call widens them again.
void install_exr_limits();

/// Read the header(s) only. Errors: missing file, not an EXR, damaged header, deep parts, limits.
/// width/height/display_* describe part 0.
Expected<ExrInfo> probe_exr(const std::string& path, const ReadLimits& limits = {});

struct ReadParams {
  std::string preset;                           ///< empty = auto-detect
  std::string layer;                            ///< view layer to read ("ViewLayer"); empty = see map_passes
  std::map<std::string, std::string> overrides; ///< semantic -> channel spec (--ch)
  std::vector<std::string> semantics;           ///< planes to decode; empty = every mapped one
  std::vector<std::string> optional_semantics;  ///< decoded when the file has them, skipped silently otherwise
  BackgroundParams background;
  DepthParams depth;     ///< what the depth values are; converted to planar depth while reading
  std::optional<Camera> camera;  ///< when known: ray_distance needs its intrinsics, position its view
  ReadLimits limits;
};

/// Decode the requested semantic planes into a finalized GBuffer (see gbuffer.h).
/// Errors name the file and the channel; a missing requested semantic is an error
/// (require_semantics message).
Expected<GBuffer> read_gbuffer(const std::string& path, const ReadParams& p = {});

/// What a renderer records beside the planes write_gbuffer writes (sidecar and EXR header).
struct GBufferFileInfo {
  std::string camera_path;         ///< the camera.json sidecar to write
  std::string format;              ///< render target the planes came through: "float32", "rgba16", "rgba8"
  std::string renderer;            ///< OpenGL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)")
  std::string scene_file;          ///< the scene the planes were rendered from
  std::vector<std::string> notes;  ///< the render's notes, kept in the sidecar
};

/// The writer beside read_gbuffer: gb's normal (world space), depth (planar, background 1e10),
/// object_id and material_id planes and `beauty` (RGBA, premultiplied) as a float32 EXR in
/// Blender's channel layout (ViewLayer.Combined.RGBA, ViewLayer.Normal.XYZ, ViewLayer.Depth.Z,
/// ViewLayer.IndexOB.X, ViewLayer.IndexMA.X), which read_gbuffer's blender preset reads back;
/// `camera` goes to info.camera_path as a camera.json (load_camera_json reads it back) with the
/// passes, depth convention, renderer and notes. The sidecar is written to a temporary name and
/// renamed once the EXR is in place, so a failure leaves neither. Usage error if gb lacks a
/// plane; Input errors as write_image. Cost: 9 float channels of gb's size.
Status write_gbuffer(const std::string& path, const GBuffer& gb, const PlaneF& beauty, const Camera& camera,
                     const GBufferFileInfo& info);

/// Decode every channel of every part (for `inkwell info --decode` and the corpus
/// test): proves the pixel data is readable. Returns the number of values decoded.
Expected<std::uint64_t> decode_all(const std::string& path, const ReadLimits& limits = {});

enum class SampleType { Auto, U8, U16, Half, Float };

struct WriteParams {
  /// Auto: EXR -> half, PNG/TIFF -> 8 bit. EXR accepts Half/Float, PNG/TIFF U8/U16.
  SampleType type = SampleType::Auto;
  /// EXR only: string attributes for the header (name, value), e.g. {"inkwell/depth",
  /// "planar view depth ..."}; ignored by PNG/TIFF. Names must not be empty.
  std::vector<std::pair<std::string, std::string>> attributes;
  /// PNG/TIFF RGBA: an OpenColorIO output transform instead of the sRGB encoding
  /// (color_output.h); an EXR with an active one is a Usage error (EXR stays scene-linear).
  ColorOutput color;
  /// PNG only: zlib's compression level, 0 (none) to 9 (smallest, slowest). 1 (zlib's fastest)
  /// by default: see docs/performance.md for its time and size against 6 (OIIO's default).
  int png_compression = 1;
};

/// Write a 1-channel (grey) or 4-channel (RGBA, premultiplied, linear) image.
/// PNG/TIFF RGBA: un-premultiplied (alpha 0 -> colour 0), clamped to [0,1], exact sRGB
/// OETF (or p.color's OCIO transform), alpha linear. PNG/TIFF grey is a coverage/mask value: written linearly (1 -> 255
/// or 65535), no sRGB. EXR: linear as is, channels R,G,B,A or Y.
/// Format from the extension (.exr .png .tif .tiff, any case; else a Usage error).
/// Writes an anonymous file in PATH's folder (else PATH.tmp-<pid>-<n>), fsyncs it, then links
/// or renames it to PATH; on failure nothing is left and PATH is untouched. Missing/unwritable
/// folder, full disk, write error: Input error naming PATH and the cause.
Status write_image(const std::string& path, const PlaneF& image, const WriteParams& p = {});

/// Write several named planes into one EXR (a 4-channel layer named "image" becomes R,G,B,A) (e.g. ink.silhouette, ink.crease), same rules.
/// A 1-channel layer N becomes channel `N`; a 4-channel one `N.R, N.G, N.B, N.A`. Same size required.
Status write_exr_layers(const std::string& path, const std::vector<std::pair<std::string, const PlaneF*>>& layers,
                        const WriteParams& p = {});

}  // namespace inkwell::gbuffer
