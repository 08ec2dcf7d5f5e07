// Output faults: a file-size limit (EFBIG), a full file system (ENOSPC), a read-only mount
// (EROFS) and a folder the user may not write (EACCES). Each runs `inkwell composite` on the
// sample G-buffer and expects: exit 3 (the environment is at fault: exit_codes.h), no signal,
// stderr naming the output file and the cause (strerror of the errno the fault produces),
// nothing new in the output folder (no output, no temporary file), a previous output byte for
// byte as it was, and the input unchanged.
#include "fault_run.h"
#include "private_mounts.h"
#include <inkwell/test/scratch_dir.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace fs = std::filesystem;
using namespace inkwell::test;

namespace {

struct OutCase {
  std::string name;                // output file name, picks the format
  std::vector<std::string> flags;  // extra composite flags
};

// One of each writer: OIIO's PNG writer ignores short writes (the bug output_file.h guards
// against), TIFF and EXR report them.
const std::vector<OutCase> kCases = {
    {"out.png", {"--bits", "16"}}, {"out.tif", {"--bits", "16"}}, {"out.exr", {}}};

constexpr int kNobody = 65534;  // uid and gid of nobody/nogroup on Debian

std::string previous_output() {
  std::string s;
  for (int i = 0; i < 100; ++i) s += "a previous output, which must survive byte for byte " + std::to_string(i) + "\n";
  return s;
}

/// Under the sanitizers (ASAN_OPTIONS set: scripts/asan.sh), with /proc hidden: the sanitizer
/// runtime reads its options from /proc/self/environ, not from environ, and LeakSanitizer
/// needs /proc/PID/task to stop threads, so the child would end in an LSan fatal error.
/// This puts a file at /proc/self/environ in the empty tmpfs (every process sees the same
/// file there) holding the sanitizer options with leak checking off; /proc/self/fd still
/// does not exist, which is what the test is about. Returns "" or what failed.
/// Nothing is done outside sanitizer runs.
std::string sanitizer_options_without_proc() {
  const char* asan = std::getenv("ASAN_OPTIONS");
  if (!asan) return "";
  std::string env = std::string("ASAN_OPTIONS=") + asan + ":detect_leaks=0";
  env.push_back('\0');
  for (const char* name : {"UBSAN_OPTIONS", "LSAN_OPTIONS"}) {
    if (const char* v = std::getenv(name)) {
      env += std::string(name) + "=" + v;
      env.push_back('\0');
    }
  }
  std::error_code ec;
  fs::create_directories("/proc/self", ec);
  if (ec) return "cannot create /proc/self: " + ec.message();
  std::ofstream("/proc/self/environ", std::ios::binary) << env;
  return fs::file_size("/proc/self/environ", ec) == env.size() ? "" : "cannot write /proc/self/environ";
}

class DiskFault : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(sample_gbuffer())) << sample_gbuffer();
    fs::create_directories(m_in);
    fs::create_directories(m_out);
    fs::create_directories(m_logs);
    fs::copy_file(sample_gbuffer(), m_in / "shot.exr");
    m_input = read_bytes(m_in / "shot.exr");
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(m_out, fs::perms::owner_all, fs::perm_options::add, ec);  // so ScratchDir can remove it
  }

  ChildSpec composite(const OutCase& c, const fs::path& out_dir) const {
    ChildSpec s;
    s.args = {"composite", (m_in / "shot.exr").string(), "-o", (out_dir / c.name).string()};
    s.args.insert(s.args.end(), c.flags.begin(), c.flags.end());
    s.cwd = m_dir.path();
    s.logs = m_logs;
    return s;
  }

  /// Bytes of the file the CLI writes for `c` with nothing in its way.
  size_t reference_size(const OutCase& c) {
    const fs::path ref = m_dir.path() / "ref";
    fs::create_directories(ref);
    const ChildResult r = run_child(composite(c, ref));
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    const size_t size = fs::exists(ref / c.name) ? fs::file_size(ref / c.name) : 0;
    fs::remove_all(ref);
    return size;
  }

  /// The checks every fault shares; `old` is what was at the output before ("" = nothing).
  // `folder_cause`: the fault is the folder's (EROFS, EACCES), which composite_file checks before
  // any work and reports as "folder F is not writable"; that counts as naming the cause too.
  void expect_clean_failure(const ChildResult& r, const OutCase& c, const std::string& cause, const std::string& old,
                            bool folder_cause = false) const {
    EXPECT_EQ(r.signal, 0) << describe(r);
    EXPECT_FALSE(r.core);
    EXPECT_EQ(r.exit_code, 3) << describe(r);
    EXPECT_NE(r.err.find(c.name), std::string::npos) << "stderr does not name the output: " << r.err;
    EXPECT_TRUE(r.err.find(cause) != std::string::npos || (folder_cause && r.err.find("is not writable") != std::string::npos))
        << "stderr does not give the cause \"" << cause << "\": " << r.err;
    const std::vector<std::string> expected = old.empty() ? std::vector<std::string>{} : std::vector<std::string>{c.name};
    EXPECT_EQ(names_in(m_out), expected) << "a temporary or partial file was left behind";
    if (!old.empty()) {
      EXPECT_TRUE(read_bytes(m_out / c.name) == old) << "the previous output was changed";
    }
    EXPECT_TRUE(read_bytes(m_in / "shot.exr") == m_input) << "the input was changed";
    EXPECT_EQ(names_in(m_in), std::vector<std::string>{"shot.exr"});
  }

  ScratchDir m_dir;
  fs::path m_in = m_dir.path() / "in", m_out = m_dir.path() / "out", m_logs = m_dir.path() / "logs";
  std::string m_input;
};

}  // namespace

TEST_F(DiskFault, FileSizeLimitFailsCleanlyWithAndWithoutAPreviousOutput) {
  for (const OutCase& c : kCases) {
    SCOPED_TRACE(c.name);
    const size_t full = reference_size(c);
    ASSERT_GT(full, 8192u) << "the reference output is too small to cut in half meaningfully";
    // Without a previous output only for PNG (the writer that used to report success); with
    // one the folder check below also proves that no temporary file stayed.
    std::vector<std::string> olds = {previous_output()};
    if (c.name == "out.png") olds.push_back("");
    for (const std::string& old : olds) {
      SCOPED_TRACE(old.empty() ? "no previous output" : "a previous output");
      if (!old.empty()) write_bytes(m_out / c.name, old);
      ChildSpec s = composite(c, m_out);
      s.fsize_limit = full / 2;  // the new file cannot be written whole; the old one is never written
      expect_clean_failure(run_child(s), c, std::strerror(EFBIG), old);
      fs::remove(m_out / c.name);
    }
  }
}

TEST_F(DiskFault, FullFileSystemFailsCleanly) {
  if (const std::string why = enter_private_mount_namespace(); !why.empty()) {
    GTEST_SKIP() << "cannot mount a small tmpfs to fill (" << why << "); FileSizeLimit covers EFBIG";
  }
  const std::string old = previous_output();
  // PNG (written through our IOProxy) and TIFF (by name); EXR takes the PNG path.
  for (const OutCase& c : {kCases[0], kCases[1]}) {
    SCOPED_TRACE(c.name);
    const size_t full = reference_size(c);
    ASSERT_GT(full, 8192u);
    // Room for the previous output plus half of the new one (tmpfs counts 4 KiB pages).
    const unsigned long room = ((old.size() + 4095) / 4096 + full / 2 / 4096) * 4096;
    ScopedMount disk = ScopedMount::tmpfs(m_out.string(), room);
    ASSERT_EQ(disk.error(), "");
    write_bytes(m_out / c.name, old);
    ASSERT_TRUE(read_bytes(m_out / c.name) == old) << "the previous output does not fit the tmpfs";
    expect_clean_failure(run_child(composite(c, m_out)), c, std::strerror(ENOSPC), old);
  }
}

TEST_F(DiskFault, ReadOnlyMountFailsCleanly) {
  if (const std::string why = enter_private_mount_namespace(); !why.empty()) {
    GTEST_SKIP() << "cannot bind-mount read-only (" << why << "); FolderWithoutWritePermission covers EACCES";
  }
  const std::string old = previous_output();
  const OutCase& c = kCases[0];
  write_bytes(m_out / c.name, old);
  ScopedMount ro = ScopedMount::read_only(m_out.string());
  ASSERT_EQ(ro.error(), "");
  expect_clean_failure(run_child(composite(c, m_out)), c, std::strerror(EROFS), old, true);
}

// As root, permissions do not stop a write: the CLI runs as nobody, in a folder nobody owns
// with mode 555. As anyone else, mode 555 on our own folder is enough.
TEST_F(DiskFault, FolderWithoutWritePermissionFailsCleanly) {
  const bool root = ::geteuid() == 0;
  const OutCase& c = kCases[0];
  auto as_user = [&](ChildSpec s) {
    if (root) s.uid = s.gid = kNobody;
    return s;
  };
  // Control: the same user writes the same output into a folder it may write, so a failure
  // below comes from the folder's mode, not from reading the input or running the CLI.
  const fs::path writable = m_dir.path() / "writable";
  fs::create_directories(writable);
  if (root) {
    ASSERT_EQ(::chown(writable.c_str(), kNobody, kNobody), 0) << std::strerror(errno);
  }
  const ChildResult control = run_child(as_user(composite(c, writable)));
  if (root && control.exit_code == kChildCannotDropUser) GTEST_SKIP() << "cannot setuid/setgid to 65534 (nobody)";
  if (root && control.exit_code == kChildCannotExec) {
    GTEST_SKIP() << "nobody cannot run " << cli_path() << " (a folder on its path is not world-readable)";
  }
  ASSERT_EQ(control.exit_code, 0) << "control run " << (root ? "as nobody " : "") << "failed: " << describe(control);
  ASSERT_TRUE(fs::exists(writable / c.name));

  const std::string old = previous_output();
  write_bytes(m_out / c.name, old);
  if (root) {
    ASSERT_EQ(::chown(m_out.c_str(), kNobody, kNobody), 0) << std::strerror(errno);
  }
  ASSERT_EQ(::chmod(m_out.c_str(), 0555), 0) << std::strerror(errno);
  expect_clean_failure(run_child(as_user(composite(c, m_out))), c, std::strerror(EACCES), old, true);
}

// Without /proc (hidden by an empty tmpfs in this process's own mount namespace) an anonymous
// file cannot be linked into place, so image_write falls back to a named PATH.tmp-<pid>-<n>.
// That path must put the file in place on success and leave nothing on failure. The test sees
// the named temporary appear during the write, which shows that the fallback is what ran.
TEST_F(DiskFault, WithoutProcTheNamedTemporaryFallbackAlsoLeavesNothing) {
  if (const std::string why = enter_private_mount_namespace(); !why.empty()) {
    GTEST_SKIP() << "cannot hide /proc (" << why << ")";
  }
  const OutCase& c = kCases[1];  // TIFF: the slowest writer, so its temporary is easy to see
  const size_t full = reference_size(c);
  ASSERT_GT(full, 8192u);
  ScopedMount no_proc = ScopedMount::tmpfs("/proc", 4096);
  ASSERT_EQ(no_proc.error(), "");
  ASSERT_EQ(sanitizer_options_without_proc(), "");
  ASSERT_FALSE(fs::exists("/proc/self/fd"));

  bool saw_named_temp = false;
  ChildResult ok;
  {
    Child child(composite(c, m_out));
    while (!child.finished()) {
      for (const std::string& n : names_in(m_out)) saw_named_temp |= n.rfind(c.name + ".tmp-", 0) == 0;
      ::usleep(500);
    }
    ok = child.wait();
  }
  ASSERT_EQ(ok.exit_code, 0) << describe(ok);
  EXPECT_TRUE(saw_named_temp) << "never saw " << c.name << ".tmp-*: was the anonymous file used after all?";
  EXPECT_EQ(names_in(m_out), std::vector<std::string>{c.name});
  EXPECT_TRUE(reads_completely((m_out / c.name).string(), 480, 270, 4));

  const std::string old = previous_output();
  write_bytes(m_out / c.name, old);
  ChildSpec s = composite(c, m_out);
  s.fsize_limit = full / 2;
  expect_clean_failure(run_child(s), c, std::strerror(EFBIG), old);
}
