// Fuzz target: pass-name presets and channel overrides (pass_presets.h):
// parse_channel_overrides, map_passes (auto-detect and named presets) and
// require_semantics.
//
// Input, one item per line:
//   line 1          preset name ("" = auto-detect)
//   then            the file's channel names
//   after "--"      override items as given to --ch ("normal=Layer.N", "depth=Z")
// Properties beyond "no crash, no leak, no exception": failures carry a message;
// a mapping only names channels the file has, with the semantic's channel count
// (color: 4, or 3 without alpha); its preset is a built-in one or "override".
#include "fuzz_check.h"

#include <inkwell/gbuffer/gbuffer.h>
#include <inkwell/gbuffer/pass_presets.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace inkwell;
using namespace inkwell::gbuffer;

struct Input {
  std::string preset;
  std::vector<std::string> channels;
  std::vector<std::string> overrides;
};

Input split(const std::string& text) {
  Input in;
  std::stringstream ss(text);
  std::string line;
  std::getline(ss, in.preset);
  bool in_overrides = false;
  while (std::getline(ss, line)) {
    if (!in_overrides && line == "--") {
      in_overrides = true;
      continue;
    }
    (in_overrides ? in.overrides : in.channels).push_back(line);
  }
  return in;
}

void check_mapping(const PassMapping& m, const std::vector<std::string>& channels) {
  const std::set<std::string> have(channels.begin(), channels.end());
  const auto& presets = preset_names();
  FUZZ_CHECK(m.preset.empty() || m.preset == "override" ||
                 std::find(presets.begin(), presets.end(), m.preset) != presets.end(),
             "preset \"" + m.preset + "\"");
  FUZZ_CHECK(m.preset.empty() == m.channels.empty(), "preset \"" + m.preset + "\" for " +
                                                         std::to_string(m.channels.size()) + " planes");
  for (const auto& [semantic, names] : m.channels) FUZZ_CHECK(m.matched.count(semantic), semantic + " without a match");
  for (const std::string& line : describe_mapping(m)) FUZZ_CHECK(!line.empty(), "empty description");
  (void)mapping_warnings("fuzz.exr", m, semantic_names());
  for (const auto& [semantic, names] : m.channels) {
    const int n = semantic_channels(semantic);
    const bool count_ok = static_cast<int>(names.size()) == n || (semantic == kColor && names.size() == 3);
    FUZZ_CHECK(count_ok, semantic + " mapped to " + std::to_string(names.size()) + " channels");
    for (const auto& c : names) FUZZ_CHECK(have.count(c), semantic + " mapped to \"" + c + "\", not in the file");
  }
}

void map_and_check(const Input& in, const std::map<std::string, std::string>& overrides) {
  auto mapping = map_passes(in.channels, in.preset, overrides);
  if (!mapping) {
    FUZZ_CHECK(!mapping.status().message().empty(), "map_passes failed without a message");
    return;
  }
  check_mapping(*mapping, in.channels);
  const Status s = require_semantics("fuzz.exr", *mapping, in.channels, semantic_names());
  const bool all = std::all_of(semantic_names().begin(), semantic_names().end(),
                               [&](const std::string& n) { return mapping->channels.count(n) != 0; });
  if (!s.ok()) FUZZ_CHECK(s.message().rfind("fuzz.exr: no ", 0) == 0, s.message());
  if (all) FUZZ_CHECK(s.ok(), s.message());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Input in = split(std::string(reinterpret_cast<const char*>(data), size));

  auto parsed = parse_channel_overrides(in.overrides);
  if (parsed) {
    map_and_check(in, *parsed);
  } else {
    FUZZ_CHECK(!parsed.status().message().empty(), "parse_channel_overrides failed without a message");
  }
  // map_passes checks its overrides itself (a program may build the map without
  // the parser): feed it the items split at the first '=', unchecked.
  std::map<std::string, std::string> raw;
  for (const auto& item : in.overrides) {
    const auto eq = item.find('=');
    raw[item.substr(0, eq)] = eq == std::string::npos ? std::string() : item.substr(eq + 1);
  }
  map_and_check(in, raw);
  return 0;
}
