// SIGKILL mid-write. After every kill the output folder holds, for each output, nothing, the
// previous version byte for byte, or the complete new file (pixel-equal to an uninterrupted
// run's: TIFF and EXR carry a DateTime that differs between runs), and never a partial or
// temporary file; the input's bytes are unchanged. Ten kills in all:
//  - LargeOutput: the 1080p scene to a half EXR (written through our IOProxy), killed at 20 ms
//    and at half the uninterrupted run's time, and twice inside the write itself: the test
//    watches /proc/PID/fd until the child has a file open in the output folder, then waits 0
//    or 1/2 of the time that file was open in the uninterrupted run.
//  - FrameSequence: 8 frames of the sample to 16-bit TIFF (libtiff writes by name, through
//    /proc/self/fd/N), written in parallel all through the run; killed at four moments spread
//    evenly from 20 ms to the run's time, and 0 and 10 ms after the first output file opens.
// Every other kill finds a previous version at every output.
#include "fault_run.h"
#include <inkwell/test/scratch_dir.h>

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <thread>

namespace fs = std::filesystem;
using namespace inkwell::test;

namespace {

void sleep_s(double s) {
  if (s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

std::string previous_version() {
  std::string s;
  for (int i = 0; i < 200; ++i) s += "the previous version of the output, line " + std::to_string(i) + "\n";
  return s;
}

struct Outcomes {
  int absent = 0, previous_kept = 0, complete = 0, partial = 0;
};

/// Sorts every file in `out` into an outcome; a name not in `outputs` (a temporary) fails.
Outcomes inspect(const fs::path& out, const std::vector<std::string>& outputs, const std::vector<float>& complete,
                 const std::string& old) {
  Outcomes o;
  const std::vector<std::string> names = names_in(out);
  for (const std::string& n : names) {
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), n), outputs.end()) << "left behind: " << n;
  }
  for (const std::string& n : outputs) {
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      EXPECT_TRUE(old.empty()) << n << ": the previous version is gone";
      ++o.absent;
    } else if (!old.empty() && read_bytes(out / n) == old) {
      ++o.previous_kept;
    } else if (pixels_of((out / n).string()) == complete) {
      ++o.complete;
    } else {
      ++o.partial;
      ADD_FAILURE() << n << " is neither complete nor the previous version (" << fs::file_size(out / n) << " bytes)";
    }
  }
  return o;
}

struct Scratch {
  ScratchDir dir;
  fs::path in = dir.path() / "in", out = dir.path() / "out", logs = dir.path() / "logs";
  Scratch() {
    for (const auto& d : {in, out, logs}) fs::create_directories(d);
  }
  ChildSpec spec(std::vector<std::string> args) const {
    ChildSpec s;
    s.args = std::move(args);
    s.cwd = dir.path();
    s.logs = logs;
    return s;
  }
};

/// Runs `spec` to its end, watching when it has a file open in `out`: {run time, time open}.
std::pair<double, double> timed_run(const ChildSpec& spec, const fs::path& out, ChildResult& r) {
  double open_from = -1, open_until = -1;
  Child c(spec);
  while (!c.finished()) {
    const bool open = !c.open_files_under(out).empty();
    if (open && open_from < 0) open_from = c.elapsed();
    if (open) open_until = c.elapsed();
    sleep_s(0.001);
  }
  r = c.wait();
  return {r.seconds, open_from < 0 ? 0.0 : open_until - open_from};
}

/// Kills a run of `spec` after `delay` s, or (`on_write`) `delay` s after it first has a file
/// open in `out`. Returns whether a file was open in `out` just before the kill.
bool kill_run(const ChildSpec& spec, const fs::path& out, double delay, bool on_write, int& killed) {
  Child c(spec);
  if (on_write) {
    while (!c.finished() && c.open_files_under(out).empty()) sleep_s(0.0005);
    sleep_s(delay);
  } else {
    while (!c.finished() && c.elapsed() < delay) sleep_s(0.001);
  }
  const bool open = !c.open_files_under(out).empty();
  c.kill(SIGKILL);
  const ChildResult r = c.wait();
  if (r.signal == SIGKILL) {
    ++killed;
  } else {
    EXPECT_EQ(r.exit_code, 0) << "finished before the kill, but failed: " << describe(r);
  }
  return open;
}

}  // namespace

TEST(KillMidWrite, LargeOutputLeavesNothingPartialAndKeepsTheInput) {
  INKWELL_REQUIRE_SHARED(src, "scenes/suzanne_trio_1080p/gbuffer.exr");
  Scratch s;
  fs::copy_file(src, s.in / "gbuffer.exr");  // a writable copy: "not touched" must mean something
  const std::string input = read_bytes(s.in / "gbuffer.exr");
  const std::string name = "out.exr";
  const ChildSpec spec = s.spec({"composite", (s.in / "gbuffer.exr").string(), "-o", (s.out / name).string()});

  ChildResult ref;
  const auto [run_s, write_s] = timed_run(spec, s.out, ref);
  ASSERT_EQ(ref.exit_code, 0) << describe(ref);
  ASSERT_TRUE(reads_completely((s.out / name).string(), 1920, 1080, 4));
  ASSERT_GT(write_s, 0) << "never saw the output file open: the write took under a millisecond?";
  const std::vector<float> complete = pixels_of((s.out / name).string());
  fs::remove(s.out / name);

  struct Kill {
    double delay;
    bool on_write;
  };
  const std::vector<Kill> kills = {{0.02, false}, {run_s / 2, false}, {0.0, true}, {write_s / 2, true}};
  Outcomes total;
  int killed = 0, open_at_kill = 0;
  for (size_t k = 0; k < kills.size(); ++k) {
    const std::string old = k % 2 == 1 ? previous_version() : "";
    SCOPED_TRACE((kills[k].on_write ? "kill after the write began + " : "kill at ") + std::to_string(kills[k].delay) +
                 " s" + (old.empty() ? "" : ", previous version present"));
    if (!old.empty()) write_bytes(s.out / name, old);
    open_at_kill += kill_run(spec, s.out, kills[k].delay, kills[k].on_write, killed);
    const Outcomes o = inspect(s.out, {name}, complete, old);
    total.absent += o.absent, total.previous_kept += o.previous_kept, total.complete += o.complete;
    total.partial += o.partial;
    EXPECT_TRUE(read_bytes(s.in / "gbuffer.exr") == input) << "the input was changed";
    EXPECT_EQ(names_in(s.in), std::vector<std::string>{"gbuffer.exr"});
    std::error_code ec;
    fs::remove(s.out / name, ec);
  }
  std::printf("1080p -> %s: uninterrupted %.3f s, output file open %.3f s; %zu SIGKILLs: %d killed (%d with the "
              "output file open); outcome: %d absent, %d previous version kept, %d complete, %d partial\n",
              name.c_str(), run_s, write_s, kills.size(), killed, open_at_kill, total.absent, total.previous_kept,
              total.complete, total.partial);
  // Only worth its name if some kill landed while the file was being written.
  EXPECT_GT(open_at_kill, 0) << "no kill landed during the write; the schedule did not test what it claims";
}

TEST(KillMidWrite, FrameSequenceLeavesOnlyCompleteFrames) {
  ASSERT_TRUE(fs::exists(sample_gbuffer())) << sample_gbuffer();
  Scratch s;
  constexpr int kFrames = 8;
  const std::string input = read_bytes(sample_gbuffer());
  std::vector<std::string> outputs, inputs;
  for (int f = 1; f <= kFrames; ++f) {
    char in[32], out[32];
    std::snprintf(in, sizeof in, "shot.%04d.exr", f);
    std::snprintf(out, sizeof out, "out.%04d.tif", f);
    write_bytes(s.in / in, input);
    inputs.push_back(in);
    outputs.push_back(out);
  }
  const ChildSpec spec = s.spec({"composite", (s.in / "shot.####.exr").string(), "--frames",
                                 "1-" + std::to_string(kFrames), "-o", (s.out / "out.####.tif").string(), "--bits",
                                 "16"});
  ChildResult ref;
  const auto [run_s, write_s] = timed_run(spec, s.out, ref);
  ASSERT_EQ(ref.exit_code, 0) << describe(ref);
  ASSERT_EQ(names_in(s.out), outputs);
  const std::vector<float> complete = pixels_of((s.out / outputs[0]).string());
  ASSERT_FALSE(complete.empty());
  for (const std::string& n : outputs) ASSERT_TRUE(pixels_of((s.out / n).string()) == complete) << n;
  for (const std::string& n : outputs) fs::remove(s.out / n);

  Outcomes total;
  int killed = 0, open_at_kill = 0;
  struct Kill {
    double delay;
    bool on_write;
  };
  std::vector<Kill> kills;
  for (int k = 0; k < 4; ++k) kills.push_back({0.02 + (run_s - 0.02) * k / 3, false});
  kills.push_back({0.0, true});
  kills.push_back({0.01, true});
  const int kKills = static_cast<int>(kills.size());
  for (int k = 0; k < kKills; ++k) {
    const std::string old = k % 2 == 1 ? previous_version() : "";
    SCOPED_TRACE((kills[k].on_write ? "kill after the first write began + " : "kill at ") +
                 std::to_string(kills[k].delay) + " s" + (old.empty() ? "" : ", previous versions present"));
    if (!old.empty()) {
      for (const std::string& n : outputs) write_bytes(s.out / n, old);
    }
    open_at_kill += kill_run(spec, s.out, kills[k].delay, kills[k].on_write, killed);
    const Outcomes o = inspect(s.out, outputs, complete, old);
    total.absent += o.absent, total.previous_kept += o.previous_kept, total.complete += o.complete;
    total.partial += o.partial;
    for (const std::string& n : inputs) EXPECT_TRUE(read_bytes(s.in / n) == input) << n << " was changed";
    EXPECT_EQ(names_in(s.in).size(), inputs.size());
    for (const std::string& n : names_in(s.out)) fs::remove(s.out / n);
  }
  std::printf("%d frames -> 16-bit TIFF: uninterrupted %.3f s (some output file open for %.3f s of it); %d SIGKILLs: "
              "%d killed (%d with an output file open); %d frame outcomes: %d absent, %d previous version kept, %d "
              "complete, %d partial\n",
              kFrames, run_s, write_s, kKills, killed, open_at_kill, kKills * kFrames, total.absent,
              total.previous_kept, total.complete, total.partial);
  EXPECT_GT(open_at_kill, 0) << "no kill landed during a write; the schedule did not test what it claims";
}
