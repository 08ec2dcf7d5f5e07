// Mounts for one test process only: a small tmpfs (a disk that fills up) and a read-only bind
// mount (a folder even root cannot write). The process first moves to a mount namespace of
// its own, with propagation off, so nothing is seen outside it and nothing outlives it;
// each mount is also undone by its destructor.
#pragma once

#include <sched.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace inkwell::test {

/// "" once this process has a private mount namespace, else why not (not root, no CAP_SYS_ADMIN,
/// a sandbox that forbids it): the caller skips with that reason.
inline std::string enter_private_mount_namespace() {
  static std::string why = [] {
    if (::unshare(CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
      return std::string("mount --make-rprivate /: ") + std::strerror(errno);
    }
    return std::string();
  }();
  return why;
}

class ScopedMount {
 public:
  /// A tmpfs of `bytes` (rounded up to pages by the kernel) on `dir`.
  static ScopedMount tmpfs(const std::string& dir, unsigned long bytes) {
    ScopedMount m;
    const std::string opts = "size=" + std::to_string(bytes) + ",mode=0755";
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) != 0) {
      m.m_error = "mount tmpfs on " + dir + ": " + std::strerror(errno);
    } else {
      m.m_dir = dir;
    }
    return m;
  }
  /// `dir` bound onto itself, read-only.
  static ScopedMount read_only(const std::string& dir) {
    ScopedMount m;
    if (::mount(dir.c_str(), dir.c_str(), nullptr, MS_BIND, nullptr) != 0) {
      m.m_error = "bind mount " + dir + ": " + std::strerror(errno);
      return m;
    }
    m.m_dir = dir;
    if (::mount(nullptr, dir.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0) {
      m.m_error = "remount " + dir + " read-only: " + std::strerror(errno);
    }
    return m;
  }
  ScopedMount(ScopedMount&& o) noexcept : m_dir(std::move(o.m_dir)), m_error(std::move(o.m_error)) { o.m_dir.clear(); }
  ScopedMount(const ScopedMount&) = delete;
  ScopedMount& operator=(const ScopedMount&) = delete;
  ScopedMount& operator=(ScopedMount&&) = delete;
  ~ScopedMount() {
    if (!m_dir.empty()) ::umount2(m_dir.c_str(), MNT_DETACH);
  }
  /// "" if mounted, else what failed.
  const std::string& error() const { return m_error; }

 private:
  ScopedMount() = default;
  std::string m_dir, m_error;
};

}  // namespace inkwell::test
