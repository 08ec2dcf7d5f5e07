// Private helpers shared by the EXR reader, the probe and decode_all: path checks, opening
// through OIIO's EXR plugin only, and turning OIIO error strings / exceptions into one-line
// Statuses. The process-wide OpenEXR limits are public (install_exr_limits, exr_io.h).
#pragma once

#include <inkwell/gbuffer/exr_io.h>

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace inkwell::gbuffer::detail {

/// "no such file", "is a directory", "not an OpenEXR file" (magic number), before OIIO sees it.
Status check_exr_path(const std::string& path);

/// Refuses a header attribute whose declared size is negative, larger than the rest of
/// the file, or not the fixed size of its type (exr_header_scan.cpp says why). `f` is open
/// on `path`; its position is left anywhere.
Status check_exr_header_sizes(const std::string& path, std::FILE* f, std::uint64_t file_size);

/// OIIO error text on one line (newlines -> "; "), "unknown error" if empty.
std::string one_line(std::string message);

/// One EXR part as OIIO describes it (subimage, miplevel 0).
struct Part {
  OIIO::ImageSpec spec;
  std::string name;  ///< part name, or "part N" when the file has none
};

/// An open EXR file with the headers of all its parts.
struct OpenExr {
  std::unique_ptr<OIIO::ImageInput> input;
  std::vector<Part> parts;
};

/// Open `path` with OIIO's openexr plugin (no other format), read every part's
/// header and check windows against `limits`. Deep parts are refused.
Expected<OpenExr> open_exr(const std::string& path, const ReadLimits& limits);

/// Run `body`, turning any exception into an Input error "path: <what>".
Status guard_exceptions(const std::string& path, const std::function<Status()>& body);

/// The lossy compression ("DWAA", "DWAB", "B44", "B44A", "PXR24") that changed the values of
/// `channel` (of `type`) in a part whose "compression" attribute is `compression_attribute`,
/// or "" when it is stored losslessly (exr_lossy.cpp gives OpenEXR's rules).
std::string lossy_storage(const std::string& compression_attribute, OIIO::TypeDesc type, const std::string& channel);

/// Warnings (notes starting "warning: ") about view layers (exr_layers.cpp): the planes of
/// `wanted` coming from different layers, or, when p.layer chose none, another layer carrying
/// the same planes as the one the blender preset took. `have`: every channel name of the file.
std::vector<std::string> layer_warnings(const std::string& path, const PassMapping& mapping,
                                        const std::vector<std::string>& wanted, const std::set<std::string>& have,
                                        const ReadParams& p);

/// "half", "float", "uint" (EXR's channel types), else OIIO's name of the type.
std::string type_name(OIIO::TypeDesc t);

/// The Cryptomatte layers of every part of `exr` (cryptomatte.h: find_cryptomattes on the string
/// header attributes and the channel types of all parts).
std::vector<CryptomatteLayer> cryptomattes_of(const OpenExr& exr, const std::string& path);

/// "WxH" of a window, for messages.
std::string window_text(int width, int height, int x, int y);

}  // namespace inkwell::gbuffer::detail
