// The whole `inkwell composite` job as one library call: read a G-buffer file,
// run a graph (the default one unless told otherwise) for one output, write it.
// The CLI is a thin skin over composite_file() and info_text().
#pragma once

#include <inkwell/gbuffer/color_output.h>

#include <inkwell/compositor/evaluate.h>

#include <string>
#include <vector>

namespace inkwell::compositor {

struct CompositeRequest {
  std::string input;                      ///< G-buffer EXR; given to the graph's read_exr node
  std::string output;                     ///< .png .tif .tiff .exr; written via a temporary file
  std::string graph_file;                 ///< empty = default_graph()
  std::string output_name = "image";      ///< graph output to write; "a,b" or "all": one EXR layer each
  std::string camera;                     ///< camera.json for every read_exr node (empty = none)
  std::string preset;                     ///< pass-name preset (empty = auto)
  std::string layer;                      ///< view layer to read (empty = the one with the most planes)
  std::vector<std::string> channels;      ///< --ch overrides "semantic=channels"
  std::vector<std::string> sets;          ///< --set "node.key=value", applied last
  std::string backend;                    ///< "cpu" | "gl": backend of every ink_lines node (empty = the graph's)
  int bit_depth = 0;                      ///< PNG/TIFF 8 or 16, EXR 16 (half) or 32 (float); 0 = default
  gbuffer::ColorOutput color;             ///< PNG/TIFF: OCIO display/view or colour space (default: sRGB)
  int png_compression = 1;                ///< PNG: zlib level 0..9 (gbuffer::WriteParams::png_compression)
};

/// Build the graph a request describes (default or file, with inputs, camera, presets and
/// --set applied) without running it. Errors name the graph, node and key.
Expected<Graph> request_graph(const CompositeRequest& request);

/// Compile, run and write. Every check on the graph and the output path happens
/// before any pixel is read. `trace` (optional) receives what ran.
Status composite_file(const CompositeRequest& request, Trace* trace = nullptr);

/// `inkwell info`: channels found, parts and windows, the preset chosen and its
/// mapping, and what each default-graph node needs and whether the file has it.
Expected<std::string> info_text(const std::string& path, const std::string& preset = "",
                                const std::vector<std::string>& channels = {}, const std::string& camera = "",
                                const std::string& layer = "");

}  // namespace inkwell::compositor
