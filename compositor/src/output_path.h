// Checks on an output path made before any pixel work (composite.cpp, sweep.cpp). Private to
// the compositor.
#pragma once

#include <inkwell/compositor/graph.h>
#include <inkwell/gbuffer/status.h>

#include <string>
#include <vector>

namespace inkwell::compositor::detail {

/// Input error naming `path` unless its folder exists and is writable and `path` is not a folder.
Status check_output_folder(const std::string& path);

/// True when `output` and `input` name one file: the same path once resolved (symlinks, "..",
/// an output not yet there), or both exist and are one file (a hard link). An output must never
/// replace an input.
bool same_file(const std::string& output, const std::string& input);

/// The check every file a command writes goes through before any work: check_output_folder,
/// then a Usage error "FLAG PATH: is the INPUT_KIND input (INPUT); refusing to overwrite it"
/// when `path` is one of `inputs` (kind, path; empty paths are skipped).
struct NamedInput {
  std::string kind, path;
};
/// The files a graph reads: every string parameter of its nodes that names an existing file
/// (kind: node "NAME" KEY).
std::vector<NamedInput> graph_inputs(const Graph& g);

Status check_output(const std::string& flag, const std::string& path, const std::vector<NamedInput>& inputs);

}  // namespace inkwell::compositor::detail
