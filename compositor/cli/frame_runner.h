// Runs composite_file() over a frame sequence on all cores (CLI only).
#pragma once

#include <inkwell/compositor/composite.h>

#include <vector>

namespace inkwell::cli {

/// Composites every frame; a bad frame is reported on stderr by name and the rest
/// still finish. Returns the worst status (Internal > Input > Usage > ok).
Status run_frames(const compositor::CompositeRequest& pattern, const std::vector<int>& frames, bool trace);

}  // namespace inkwell::cli
