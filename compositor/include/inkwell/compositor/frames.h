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

/// "K/N" (1 <= K <= N <= kMaxFrames) into k and n; Usage error naming the text otherwise.
Status parse_shard(const std::string& text, int& k, int& n);

/// The K-th of N contiguous chunks of `frames` (in list order; sizes differ by at most one):
/// chunk K holds frames[(K-1) L / N, K L / N) of L frames. Contiguous,
/// not interleaved, so that a mode that reads the previous frame needs one frame more per
/// chunk, not one per frame. k, n as parse_shard checks them. O(frames).
std::vector<int> shard_frames(const std::vector<int>& frames, int k, int n);

}  // namespace inkwell::compositor
