// Runs composite_file() over a frame sequence on all cores (CLI only).
#pragma once

#include <inkwell/compositor/composite.h>

#include <string>
#include <vector>

namespace inkwell::cli {

struct FrameRunOptions {
  bool trace = false;
  // A frame whose output file exists is skipped: outputs are written to a temporary name and
  // renamed, so a file at the output path is a finished frame (a re-queued farm job resumes).
  bool skip_existing = false;
  // Appends one JSON object per frame, as it finishes: {"frame", "input", "output", "status"
  // ("ok", "skipped", "failed"), "seconds", "error" (failed only)}; empty = no log.
  std::string log_path;
};

/// What run_frames did, for the summary line.
struct FrameRunCounts {
  size_t written = 0, skipped = 0;
};

/// Composites every frame; a bad frame is reported on stderr by name and the rest
/// still finish. Returns the worst status (Internal > Input > Usage > ok); a log that cannot be
/// opened is an Input error before any frame runs.
Status run_frames(const compositor::CompositeRequest& pattern, const std::vector<int>& frames,
                  const FrameRunOptions& options, FrameRunCounts* counts = nullptr);

}  // namespace inkwell::cli
