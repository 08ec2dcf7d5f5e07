#include <inkwell/compositor/frames.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

namespace inkwell::compositor {
namespace {

struct Placeholder {
  size_t pos = std::string::npos;
  size_t length = 0;
  int width = 0;
};

Placeholder find_placeholder(const std::string& path) {
  Placeholder p;
  const size_t hash = path.find('#');
  if (hash != std::string::npos) {
    size_t end = hash;
    while (end < path.size() && path[end] == '#') ++end;
    return {hash, end - hash, static_cast<int>(end - hash)};
  }
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    if (path[i] != '%') continue;
    size_t j = i + 1;
    int width = 0;
    // Saturated: a padding past kMaxFramePadding is refused by check_frame_paths, never wrapped.
    while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j])))
      width = std::min(width * 10 + (path[j++] - '0'), kMaxFramePadding + 1);
    if (j < path.size() && path[j] == 'd') return {i, j + 1 - i, width};
  }
  return p;
}

bool parse_int(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stoi(s);
  return true;
}

}  // namespace

bool has_frame_pattern(const std::string& path) { return find_placeholder(path).pos != std::string::npos; }

std::string expand_frame(const std::string& path, int frame) {
  const Placeholder p = find_placeholder(path);
  if (p.pos == std::string::npos) return path;
  // Any padding: a fixed buffer would cut wide paddings to one name for every frame.
  const std::string digits = std::to_string(frame);
  const size_t pad = static_cast<size_t>(p.width) > digits.size() ? static_cast<size_t>(p.width) - digits.size() : 0;
  return path.substr(0, p.pos) + std::string(pad, '0') + digits + path.substr(p.pos + p.length);
}

Status check_frame_paths(const std::string& in, const std::string& out, const std::vector<int>& frames) {
  for (const std::string* pattern : {&in, &out}) {
    const int width = find_placeholder(*pattern).width;
    if (width > kMaxFramePadding)
      return Status::usage_error(*pattern + ": frame padding wider than " + std::to_string(kMaxFramePadding) +
                                 " digits (a file name holds at most 255 bytes)");
  }
  std::map<std::string, int> input_of, output_of;
  for (int f : frames) input_of.emplace(expand_frame(in, f), f);
  for (int f : frames) {
    const std::string o = expand_frame(out, f);
    const auto [it, fresh] = output_of.emplace(o, f);
    if (!fresh)
      return Status::usage_error("-o " + out + ": frames " + std::to_string(it->second) + " and " + std::to_string(f) +
                                 " would both write " + o);
    if (const auto input = input_of.find(o); input != input_of.end())
      return Status::usage_error("-o " + out + ": frame " + std::to_string(f) + " would write " + o +
                                 ", the input of frame " + std::to_string(input->second));
  }
  return {};
}

Expected<std::vector<int>> parse_frame_list(const std::string& text) {
  std::vector<int> frames;
  std::set<int> seen;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const size_t dash = item.find('-', 1);
    int a = 0, b = 0;
    const bool ok = dash == std::string::npos ? parse_int(item, a) && (b = a, true)
                                              : parse_int(item.substr(0, dash), a) && parse_int(item.substr(dash + 1), b);
    if (!ok) return Status::usage_error("--frames " + text + ": \"" + item + "\" is not a frame or a range A-B");
    if (b < a) return Status::usage_error("--frames " + text + ": range \"" + item + "\" ends before it starts");
    if (static_cast<long>(b) - a >= static_cast<long>(kMaxFrames))
      return Status::usage_error("--frames " + text + ": more than " + std::to_string(kMaxFrames) + " frames");
    for (int f = a; f <= b; ++f)
      if (seen.insert(f).second) frames.push_back(f);
    if (frames.size() > kMaxFrames)
      return Status::usage_error("--frames " + text + ": more than " + std::to_string(kMaxFrames) + " frames");
  }
  if (frames.empty()) return Status::usage_error("--frames \"" + text + "\": no frames");
  return frames;
}

Status parse_shard(const std::string& text, int& k, int& n) {
  const size_t slash = text.find('/');
  int a = 0, b = 0;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), a) || !parse_int(text.substr(slash + 1), b) ||
      b < 1 || b > static_cast<int>(kMaxFrames) || a < 1 || a > b) {
    return Status::usage_error("--shard " + text + ": expected K/N with 1 <= K <= N (e.g. 3/8)");
  }
  k = a;
  n = b;
  return {};
}

std::vector<int> shard_frames(const std::vector<int>& frames, int k, int n) {
  const size_t count = frames.size();
  const size_t first = count * static_cast<size_t>(k - 1) / static_cast<size_t>(n);
  const size_t last = count * static_cast<size_t>(k) / static_cast<size_t>(n);
  return std::vector<int>(frames.begin() + static_cast<long>(first), frames.begin() + static_cast<long>(last));
}

}  // namespace inkwell::compositor
