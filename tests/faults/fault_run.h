// Running the real `inkwell` executable in a child process under a fault: resource limits
// (RLIMIT_FSIZE, RLIMIT_AS), another user, extra environment, a SIGKILL at a chosen moment.
// fork + exec rather than system(): the limits and the user must apply to the CLI alone,
// and a kill must reach the CLI itself, not a shell in front of it.
#pragma once

#include <inkwell/test/shared_data.h>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace inkwell::test {

/// Exit codes of the child itself when it could not become the CLI (set up in Child).
inline constexpr int kChildCannotDropUser = 123;
inline constexpr int kChildCannotExec = 127;

struct ChildSpec {
  std::vector<std::string> args;        // after the executable
  std::filesystem::path cwd;            // working folder of the child
  std::filesystem::path logs;           // child.stdout / child.stderr are written here
  std::vector<std::pair<std::string, std::string>> env;  // set in the child (added or replaced)
  rlim_t fsize_limit = RLIM_INFINITY;   // RLIMIT_FSIZE in bytes; SIGXFSZ is ignored, so writes fail with EFBIG
  rlim_t as_limit = RLIM_INFINITY;      // RLIMIT_AS in bytes
  int uid = -1, gid = -1;               // drop to this user and group before exec (needs root)
};

struct ChildResult {
  int exit_code = -1;  // -1 when a signal ended it
  int signal = 0;      // the signal that ended it, 0 if it exited
  bool core = false;   // a core was dumped (RLIMIT_CORE is 0, so this should never be true)
  std::string out, err;
  double seconds = 0;  // wall time from fork to reaping
};

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

/// Names in `dir` (no recursion), sorted; empty if `dir` does not exist.
inline std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// True if OIIO reads every pixel of `path` and it is width x height with `channels` channels.
inline bool reads_completely(const std::string& path, int width, int height, int channels) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& s = in->spec();
  if (s.width != width || s.height != height || s.nchannels != channels) return false;
  std::vector<float> px(static_cast<size_t>(s.width) * s.height * s.nchannels);
  return in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data());
}

/// Every pixel of `path` as float (empty if it does not read whole): for comparing outputs
/// whose headers differ by a timestamp (TIFF and EXR carry DateTime).
inline std::vector<float> pixels_of(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  const OIIO::ImageSpec& s = in->spec();
  std::vector<float> px(static_cast<size_t>(s.width) * s.height * s.nchannels);
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return {};
  return px;
}

/// A started child process running the CLI; killed and reaped on destruction if still running.
class Child {
 public:
  explicit Child(const ChildSpec& spec) : m_logs(spec.logs) {
    // Everything the child needs is built before fork: after it, only async-signal-safe calls.
    std::vector<std::string> argv_s{cli_path()};
    argv_s.insert(argv_s.end(), spec.args.begin(), spec.args.end());
    std::vector<std::string> env_s;
    for (char** e = environ; *e; ++e) {
      const std::string kv = *e;
      const bool replaced = std::any_of(spec.env.begin(), spec.env.end(),
                                        [&](const auto& p) { return kv.rfind(p.first + "=", 0) == 0; });
      if (!replaced) env_s.push_back(kv);
    }
    for (const auto& [k, v] : spec.env) env_s.push_back(k + "=" + v);
    std::vector<char*> argv, envp;
    for (auto& s : argv_s) argv.push_back(s.data());
    argv.push_back(nullptr);
    for (auto& s : env_s) envp.push_back(s.data());
    envp.push_back(nullptr);
    const std::string out = (spec.logs / "child.stdout").string(), err = (spec.logs / "child.stderr").string();
    const std::string cwd = spec.cwd.string();

    m_start = std::chrono::steady_clock::now();
    m_pid = ::fork();
    if (m_pid == 0) {
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int n = ::open("/dev/null", O_RDONLY);
      if (o < 0 || e < 0 || n < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0 || ::dup2(n, 0) < 0) ::_exit(126);
      const struct rlimit no_core {0, 0};
      ::setrlimit(RLIMIT_CORE, &no_core);
      if (spec.fsize_limit != RLIM_INFINITY) {
        ::signal(SIGXFSZ, SIG_IGN);  // survives exec: the write fails with EFBIG instead of killing
        const struct rlimit l {spec.fsize_limit, spec.fsize_limit};
        if (::setrlimit(RLIMIT_FSIZE, &l) != 0) ::_exit(125);
      }
      if (spec.as_limit != RLIM_INFINITY) {
        const struct rlimit l {spec.as_limit, spec.as_limit};
        if (::setrlimit(RLIMIT_AS, &l) != 0) ::_exit(125);
      }
      if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(124);
      if (spec.gid >= 0 && (::setgroups(0, nullptr) != 0 || ::setgid(static_cast<gid_t>(spec.gid)) != 0)) {
        ::_exit(kChildCannotDropUser);
      }
      if (spec.uid >= 0 && ::setuid(static_cast<uid_t>(spec.uid)) != 0) ::_exit(kChildCannotDropUser);
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(kChildCannotExec);
    }
  }
  ~Child() {
    if (m_pid > 0 && !m_reaped) {
      ::kill(m_pid, SIGKILL);
      int st = 0;
      ::waitpid(m_pid, &st, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return m_pid; }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }
  /// True once the child has ended (reaps it without blocking).
  bool finished() {
    if (m_reaped) return true;
    if (::waitpid(m_pid, &m_status, WNOHANG) == m_pid) {
      m_reaped = true;
      m_seconds = elapsed();
    }
    return m_reaped;
  }
  void kill(int sig) {
    if (!m_reaped) ::kill(m_pid, sig);
  }
  ChildResult wait() {
    if (!m_reaped) {
      while (::waitpid(m_pid, &m_status, 0) < 0 && errno == EINTR) {
      }
      m_reaped = true;
      m_seconds = elapsed();
    }
    ChildResult r;
    if (WIFEXITED(m_status)) r.exit_code = WEXITSTATUS(m_status);
    if (WIFSIGNALED(m_status)) {
      r.signal = WTERMSIG(m_status);
      r.core = WCOREDUMP(m_status);
    }
    r.out = read_bytes(m_logs / "child.stdout");
    r.err = read_bytes(m_logs / "child.stderr");
    r.seconds = m_seconds;
    return r;
  }

  /// Paths the child has open under `dir` (from /proc/PID/fd); an O_TMPFILE file shows as
  /// "DIR/#INODE (deleted)".
  std::vector<std::string> open_files_under(const std::filesystem::path& dir) const {
    std::vector<std::string> hits;
    const std::string prefix = dir.string() + "/";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/proc/" + std::to_string(m_pid) + "/fd", ec)) {
      std::error_code ec2;
      const std::string target = std::filesystem::read_symlink(e.path(), ec2).string();
      if (!ec2 && target.rfind(prefix, 0) == 0) hits.push_back(target);
    }
    return hits;
  }

 private:
  std::filesystem::path m_logs;
  pid_t m_pid = -1;
  int m_status = 0;
  bool m_reaped = false;
  double m_seconds = 0;
  std::chrono::steady_clock::time_point m_start;
};

inline ChildResult run_child(const ChildSpec& spec) {
  Child c(spec);
  return c.wait();
}

/// Why RLIMIT_AS cannot be tested in this build ("" if it can): AddressSanitizer reserves
/// terabytes of shadow address space at start-up, so any sane limit kills it first.
inline std::string address_space_limit_unusable() {
#if defined(__SANITIZE_ADDRESS__)
  return "built with AddressSanitizer (its shadow memory needs more address space than any limit)";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return "built with AddressSanitizer (its shadow memory needs more address space than any limit)";
#endif
#endif
  return "";
}

/// "exit 3" / "signal 9" plus stderr, for assertion messages.
inline std::string describe(const ChildResult& r) {
  return (r.signal ? "signal " + std::to_string(r.signal) : "exit " + std::to_string(r.exit_code)) +
         "; stderr: " + r.err;
}

/// The sample G-buffer shipped in samples/ (no ../shared needed): 480x270, Blender layout.
inline std::filesystem::path sample_gbuffer() {
  return std::filesystem::path(source_dir()) / "samples/gbuffers/suzanne_trio_480x270.exr";
}

}  // namespace inkwell::test
