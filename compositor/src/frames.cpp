#include <inkwell/compositor/frames.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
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
    while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j]))) width = width * 10 + (path[j++] - '0');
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
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*d", p.width, frame);
  return path.substr(0, p.pos) + buf + path.substr(p.pos + p.length);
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
    if (static_cast<long>(b) - a > 1000000) return Status::usage_error("--frames " + text + ": range too long");
    for (int f = a; f <= b; ++f)
      if (seen.insert(f).second) frames.push_back(f);
  }
  if (frames.empty()) return Status::usage_error("--frames \"" + text + "\": no frames");
  return frames;
}

}  // namespace inkwell::compositor
