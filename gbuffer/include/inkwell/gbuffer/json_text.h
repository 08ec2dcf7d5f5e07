// Reading the JSON files inkwell takes (graphs, scenes, cameras): one size limit, one folder
// check, and the checks nlohmann's parser does not make, shared by every reader. No JSON types
// here: each library keeps nlohmann-json private and parses the checked text itself.
#pragma once

#include <inkwell/gbuffer/status.h>

#include <cstdint>
#include <string>

namespace inkwell::gbuffer {

/// The largest JSON file read: 16 MiB (a scene of 16,000 instances is about 1.5 MB).
constexpr std::uintmax_t kMaxJsonFileBytes = std::uintmax_t{16} << 20;

/// The bytes of `path`. Input error naming the file when it is missing, a folder, unreadable,
/// or longer than max_bytes; a stream without a size (/dev/zero, a pipe) is read no further.
Expected<std::string> read_json_file_text(const std::string& path, std::uintmax_t max_bytes = kMaxJsonFileBytes);

/// `text` checked as JSON before a reader parses it: syntax (line and column), a number beyond a
/// double ("1e999"), and a key given twice in one object, where the last would win silently.
/// The error starts with "NAME: " and is of `kind`.
Status check_json_text(const std::string& text, const std::string& name, ErrorKind kind);

}  // namespace inkwell::gbuffer
