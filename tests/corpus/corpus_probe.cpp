// inkwell_corpus_probe [--jobs N] [--timeout S] [--memory-mb M] FILE...
// Decodes every channel of every part of each FILE, each in its own forked child, and prints one
// line per file, in argument order:
//   "read FILE VALUES"          the file decoded (child exit 0)
//   "rejected FILE: MESSAGE"    decode_all returned an error (child exit 3)
//   "failed FILE: WHAT"         anything else: a signal, the timeout, an escaped exception (exit 4)
// Exit 0 when no file failed, 1 otherwise. run_corpus.sh turns the lines into the test verdict.
//
// Why children are forked from one process rather than one process per file: the probe links
// OpenImageIO, whose ~260 shared libraries take ~0.5 s to load (~1.1 s under ASan), more than most
// files take to decode. A fork keeps each file's crash, hang or memory blow-up to itself
// (RLIMIT_AS and alarm() are set in the child; the parent kills a child that outlives the timeout
// anyway) and pays the load once. The parent never calls into OpenImageIO. A library does start
// threads at load time (log4cplus' pool, idle); they do not exist in a child, so a child ends with
// _exit: static destructors would wait for them forever.
#include <inkwell/gbuffer/exr_io.h>

#include <CLI/CLI.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Options {
  int jobs = 2;             // children at once
  unsigned timeout_s = 30;  // per file, wall clock (alarm)
  long memory_mb = 2000;    // per child address space (RLIMIT_AS); 0 = none (never under ASan)
  std::vector<std::string> files;
};

// In the child: one line for `file`, and the exit code that goes with it.
int probe_one(const std::string& file) {
  try {
    const auto values = inkwell::gbuffer::decode_all(file);
    if (values.ok()) {
      std::printf("read %s %llu\n", file.c_str(), static_cast<unsigned long long>(*values));
      return 0;
    }
    std::string msg = values.status().message();
    // The message starts with the path already; print it once.
    if (msg.compare(0, file.size() + 2, file + ": ") == 0) msg = msg.substr(file.size() + 2);
    std::printf("rejected %s: %s\n", file.c_str(), msg.c_str());
    return 3;
  } catch (const std::exception& e) {
    std::printf("failed %s: exception escaped decode_all: %s\n", file.c_str(), e.what());
  } catch (...) {
    std::printf("failed %s: unknown exception escaped decode_all\n", file.c_str());
  }
  return 4;
}

struct Child {
  size_t index;  // into Options::files
  int out_fd;    // read end of the child's stdout
  std::chrono::steady_clock::time_point deadline;
  bool killed = false;  // by the parent, past the deadline
};

// Under LeakSanitizer, the leak check that exit() would run (the child leaves with _exit).
extern "C" void __lsan_do_leak_check() __attribute__((weak));

[[noreturn]] void run_child(const Options& o, const std::string& file, int out_fd) {
  if (dup2(out_fd, STDOUT_FILENO) < 0) _exit(4);
  close(out_fd);
  // Under AddressSanitizer (its LeakSanitizer entry point is linked in) no RLIMIT_AS: its shadow
  // memory reserves terabytes of address space; run_corpus.sh caps allocations through
  // ASAN_OPTIONS instead.
  if (o.memory_mb > 0 && !__lsan_do_leak_check) {
    const rlim_t bytes = static_cast<rlim_t>(o.memory_mb) * 1000 * 1000;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
  sigset_t alarm_only;
  sigemptyset(&alarm_only);
  sigaddset(&alarm_only, SIGALRM);
  sigprocmask(SIG_UNBLOCK, &alarm_only, nullptr);
  std::signal(SIGALRM, SIG_DFL);
  alarm(o.timeout_s);
  const int rc = probe_one(file);
  std::fflush(stdout);
  if (__lsan_do_leak_check) __lsan_do_leak_check();  // a leak report ends the child non-zero
  _exit(rc);
}

std::string read_all(int fd) {
  std::string s;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n > 0) s.append(buf, static_cast<size_t>(n));
    else if (n < 0 && errno == EINTR) continue;
    else break;
  }
  return s;
}

// The line printed for a child that ended with `status` after writing `out`.
std::string verdict(const Options& o, const std::string& file, int status, bool killed, std::string out) {
  out = out.substr(0, out.find('\n'));
  if (killed) return "failed " + file + ": timeout after " + std::to_string(o.timeout_s) + " s (killed)";
  if (WIFEXITED(status)) {
    const int rc = WEXITSTATUS(status);
    if ((rc == 0 && out.rfind("read ", 0) == 0) || (rc == 3 && out.rfind("rejected ", 0) == 0)) return out;
    if (!out.empty() && out.rfind("failed ", 0) == 0) return out;
    return "failed " + file + ": exit " + std::to_string(rc) + ": " + (out.empty() ? "<no output>" : out);
  }
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (sig == SIGALRM) return "failed " + file + ": timeout after " + std::to_string(o.timeout_s) + " s";
  return "failed " + file + ": signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
}

// The parent leaves with _exit as well: static destructors at exit race with the library's pool
// threads (a "double free" abort at exit, 1 run in 4 here, with no file decoded at all).
[[noreturn]] void leave(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(code);
}

int run(int argc, char** argv) {
  Options o;
  CLI::App app{"Decode each FILE in a forked child; one line per file (read / rejected / failed)"};
  app.add_option("--jobs", o.jobs, "children at once")->check(CLI::PositiveNumber);
  app.add_option("--timeout", o.timeout_s, "seconds per file")->check(CLI::PositiveNumber);
  app.add_option("--memory-mb", o.memory_mb, "address space per child (RLIMIT_AS), 0: none")
      ->check(CLI::NonNegativeNumber);
  app.add_option("FILE", o.files, "files to decode")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::vector<std::string> lines(o.files.size());
  std::map<pid_t, Child> running;
  size_t next = 0;
  std::fflush(stdout);  // nothing buffered may be written twice by a child
  while (next < o.files.size() || !running.empty()) {
    while (next < o.files.size() && static_cast<int>(running.size()) < o.jobs) {
      int fds[2];
      if (pipe(fds) != 0) return std::perror("pipe"), 1;
      const pid_t pid = fork();
      if (pid < 0) return std::perror("fork"), 1;
      if (pid == 0) {
        close(fds[0]);
        run_child(o, o.files[next], fds[1]);
      }
      close(fds[1]);
      running[pid] = Child{next++, fds[0], std::chrono::steady_clock::now() + std::chrono::seconds(o.timeout_s + 5)};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid < 0) {
      if (errno == EINTR) continue;
      return std::perror("waitpid"), 1;
    }
    if (pid == 0) {  // none ended yet: kill the ones past their deadline, look again shortly
      const auto now = std::chrono::steady_clock::now();
      for (auto& [child_pid, child] : running)
        if (!child.killed && now > child.deadline) child.killed = kill(child_pid, SIGKILL) == 0;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    // The child has ended: its one line is in the pipe (far below the pipe's capacity).
    const std::string out = read_all(it->second.out_fd);
    close(it->second.out_fd);
    lines[it->second.index] = verdict(o, o.files[it->second.index], status, it->second.killed, out);
    running.erase(it);
  }
  bool all_ok = true;
  for (const std::string& line : lines) {
    std::printf("%s\n", line.c_str());
    all_ok = all_ok && line.rfind("failed ", 0) != 0;
  }
  return all_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { leave(run(argc, argv)); }
