// Checks on an output path made before any pixel work (composite.cpp, sweep.cpp). Private to
// the compositor.
#pragma once

#include <inkwell/gbuffer/status.h>

#include <string>

namespace inkwell::compositor::detail {

/// Input error naming `path` unless its folder exists and is writable and `path` is not a folder.
Status check_output_folder(const std::string& path);

/// True when `output` and `input` both exist and are the same file (an output must not replace
/// an input).
bool same_existing_file(const std::string& output, const std::string& input);

}  // namespace inkwell::compositor::detail
