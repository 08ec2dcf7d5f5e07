// Frame sequences: "shot.####.exr" or "shot.%04d.exr" patterns and "1-100" ranges.
#pragma once

#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::compositor {

/// True if `path` holds a frame placeholder (a run of '#' or a printf %d / %0Nd).
bool has_frame_pattern(const std::string& path);

/// Replace the placeholder with `frame`, zero-padded to the run length ('####' -> 0007)
/// or the printf width. Paths without a placeholder come back unchanged.
std::string expand_frame(const std::string& path, int frame);

/// The widest frame padding accepted ('#' run or printf width): a file name holds 255 bytes.
constexpr int kMaxFramePadding = 255;

/// Checked before a sequence writes anything: both paddings within kMaxFramePadding, no two
/// frames writing one path, and no frame writing a path that is any frame's input. Usage error
/// naming the frames and the path.
Status check_frame_paths(const std::string& in, const std::string& out, const std::vector<int>& frames);

/// The most frames one --frames list may name (checked before any frame runs).
constexpr size_t kMaxFrames = 1000000;

/// Parse "1-100", "7", "1-10,20,30-32" (ascending or not; duplicates removed, order kept).
/// Error names the bad item, e.g. "--frames 5-x: \"5-x\" is not a frame or a range A-B".
Expected<std::vector<int>> parse_frame_list(const std::string& text);

}  // namespace inkwell::compositor
