#include "frame_runner.h"

#include <inkwell/compositor/frames.h>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for_each.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <unistd.h>

namespace inkwell::cli {
namespace {

int severity(ErrorKind k) {
  switch (k) {
    case ErrorKind::None: return 0;
    case ErrorKind::Usage: return 1;
    case ErrorKind::Input: return 2;
    case ErrorKind::Internal: return 3;
  }
  return 3;
}

void draw_progress(size_t done, size_t total) {
  const int width = 30;
  const int filled = static_cast<int>(width * done / std::max<size_t>(total, 1));
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu", filled, "##############################", width - filled, "", done,
               total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

// The failed frames of a long sequence (every frame of --frames 1-1000000 missing) are
// summarised: this many are named with their input, per line and in the summary, the rest
// counted and given as ranges.
constexpr size_t kFramesNamed = 10;
constexpr size_t kRangesNamed = 10;

// "4-9, 12, 15-20" for ascending frames, at most kRangesNamed ranges ("..." after them).
std::string as_ranges(const std::vector<int>& frames) {
  std::string out;
  size_t ranges = 0;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (ranges++ == kRangesNamed) return out + ", ...";
    out += (out.empty() ? "" : ", ") + std::to_string(frames[i]) +
           (j > i ? "-" + std::to_string(frames[j]) : std::string());
    i = j + 1;
  }
  return out;
}

}  // namespace

Status run_frames(const compositor::CompositeRequest& pattern, const std::vector<int>& frames,
                  const FrameRunOptions& options, FrameRunCounts* counts) {
  const bool trace = options.trace;
  const bool progress = ::isatty(STDERR_FILENO) != 0;
  std::ofstream log;
  if (!options.log_path.empty()) {
    log.open(options.log_path, std::ios::app);
    if (!log) return Status::input_error(options.log_path + ": cannot open the frame log for appending");
  }
  std::atomic<size_t> written{0}, skipped{0};
  std::mutex io;
  std::atomic<size_t> done{0};
  size_t failed_lines = 0;  // under `io`
  size_t warned_frames = 0;  // under `io`: frames with warnings (the first kFramesNamed print them)
  std::vector<Status> statuses(frames.size());
  std::vector<size_t> index(frames.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = i;

  tbb::parallel_for_each(index.begin(), index.end(), [&](size_t i) {
    compositor::CompositeRequest r = pattern;
    r.input = compositor::expand_frame(pattern.input, frames[i]);
    r.output = compositor::expand_frame(pattern.output, frames[i]);
    compositor::Trace t;
    // A missing frame costs a stat, not a graph build: a list far longer than the sequence
    // (--frames 1-1000000 over 4 files) ends in seconds.
    std::error_code ec;
    const auto t0 = std::chrono::steady_clock::now();
    const bool skip = options.skip_existing && std::filesystem::exists(r.output, ec);
    if (skip) {
      ++skipped;
    } else {
      statuses[i] = std::filesystem::exists(r.input, ec) ? compositor::composite_file(r, &t)
                                                         : Status::input_error(r.input + ": no such file");
      if (statuses[i].ok()) ++written;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(io);
    if (log.is_open()) {
      nlohmann::json line = {{"frame", frames[i]},
                             {"input", r.input},
                             {"output", r.output},
                             {"status", skip ? "skipped" : statuses[i].ok() ? "ok" : "failed"},
                             {"seconds", seconds}};
      if (!statuses[i].ok()) line["error"] = statuses[i].message();
      log << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n' << std::flush;
    }
    if (progress) std::fprintf(stderr, "\r\033[K");
    if (!statuses[i].ok()) {
      if (++failed_lines <= kFramesNamed)
        std::fprintf(stderr, "inkwell: frame %d: %s\n", frames[i], statuses[i].message().c_str());
    } else if (trace) {
      std::fprintf(stderr, "trace: frame %d -> %s\n%s", frames[i], r.output.c_str(), t.to_text().c_str());
    } else if (const auto w = t.warnings(); !w.empty() && ++warned_frames <= kFramesNamed) {
      for (const std::string& line : w) std::fprintf(stderr, "inkwell: frame %d: %s\n", frames[i], line.c_str());
    }
    if (progress) draw_progress(++done, frames.size());
  });
  if (counts) *counts = {written.load(), skipped.load()};
  if (warned_frames > kFramesNamed) {
    std::fprintf(stderr, "inkwell: %zu frames had warnings; the first %zu are above (--trace lists every frame's)\n",
                 warned_frames, kFramesNamed);
  }

  // The summary names the failed frames and their inputs (the first kFramesNamed; the rest as
  // ranges), so the list can be acted on even when the per-frame lines above have scrolled away.
  Status worst;
  std::string list;
  std::vector<int> unnamed;
  size_t failed = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (statuses[i].ok()) continue;
    if (++failed <= kFramesNamed) {
      list += (list.empty() ? "" : ", ") + std::to_string(frames[i]) + " (" +
              compositor::expand_frame(pattern.input, frames[i]) + ")";
    } else {
      unnamed.push_back(frames[i]);
    }
    if (severity(statuses[i].kind()) > severity(worst.kind())) worst = statuses[i];
  }
  if (failed == 0) return {};
  if (!unnamed.empty()) {
    std::sort(unnamed.begin(), unnamed.end());
    list += " and " + std::to_string(unnamed.size()) + " more: " + as_ranges(unnamed);
  }
  const std::string msg = std::to_string(failed) + " of " + std::to_string(frames.size()) +
                          " frames failed: " + list;
  switch (worst.kind()) {
    case ErrorKind::Internal: return Status::internal_error(msg);
    case ErrorKind::Usage: return Status::usage_error(msg);
    default: return Status::input_error(msg);
  }
}

}  // namespace inkwell::cli
