// OutputFile: where write_image puts its bytes. The file shows up at its path complete or
// not at all, and whatever was at the path stays there until the new file is complete.
//
// On Linux the bytes go to an anonymous O_TMPFILE file in the target folder, which has no
// name until commit() links it in: a process killed mid-write (SIGKILL, OOM killer) leaves
// nothing behind, because the kernel frees an unlinked file when its last descriptor closes.
// Where the file system has no O_TMPFILE (EOPNOTSUPP; EISDIR on kernels before 3.11) or
// /proc is not mounted (linking needs /proc/self/fd/N), a named PATH.tmp-<pid>-<n> is the
// fallback; it is removed on every failure we see, but a SIGKILL can leave it behind.
//
// Writers that take an IOProxy (PNG, EXR) write through FdProxy, which checks every write
// itself: OIIO 2.4's PNG writer reports success after a short write (a full disk,
// RLIMIT_FSIZE), which would commit a truncated file. A writer that must open a name (TIFF,
// see image_write.cpp) gets oiio_name(), and failure_errno() finds the cause afterwards.
// Private to inkwell_gbuffer (OIIO types).
#pragma once

#include <inkwell/gbuffer/status.h>

#include <OpenImageIO/filesystem.h>

#include <memory>
#include <mutex>
#include <string>

namespace inkwell::gbuffer::detail {

/// An OIIO IOProxy over a file descriptor (which it does not own) that keeps the first
/// failed read or write's errno. Thread-safe for pread/pwrite, as IOProxy promises.
class FdProxy final : public OIIO::Filesystem::IOProxy {
 public:
  FdProxy(const std::string& name, int fd) : IOProxy(name, Write), m_fd(fd) {}
  const char* proxytype() const override { return "inkwell_fd"; }
  size_t write(const void* buf, size_t size) override;
  size_t pwrite(const void* buf, size_t size, int64_t offset) override;
  size_t read(void* buf, size_t size) override;
  size_t pread(void* buf, size_t size, int64_t offset) override;
  size_t size() const override;
  /// errno of the first failed or short transfer, 0 if none.
  int first_errno() const;

 private:
  void record(int err);
  int m_fd;
  mutable std::mutex m_mutex;
  int m_errno = 0;
};

class OutputFile {
 public:
  /// A temporary file for `path` in its folder (which must exist). Cost: one open().
  static Expected<std::unique_ptr<OutputFile>> create(const std::string& path);
  /// Not committed: the temporary file goes away (the anonymous one with its descriptor).
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Give this to ImageOutput::set_ioproxy before open().
  FdProxy* proxy() { return m_proxy.get(); }
  /// A name OIIO can open for writing the same file: /proc/self/fd/N (the anonymous file) or
  /// the named temporary. For writers that cannot take proxy().
  const std::string& oiio_name() const { return m_oiio_name; }
  /// errno of the first failed write through proxy() (0 if none); check it after close().
  int write_errno() const { return m_proxy->first_errno(); }
  /// After a failure: write_errno(), or else the errno of a 64 KiB write at the end of the
  /// (discarded) file, which fails the same way when the disk is full or RLIMIT_FSIZE was hit;
  /// 0 if that write succeeds. For writers whose own errno is lost (libtiff's).
  int failure_errno();
  /// fsync, then put the file at its path (replacing what was there). Cost: an fsync.
  /// On error the path holds what it held before.
  Status commit();

 private:
  OutputFile(std::string path, int fd, std::string named_temp);
  std::string m_path;
  int m_fd = -1;
  std::string m_named_temp;  // empty: anonymous (O_TMPFILE)
  std::string m_oiio_name;
  bool m_committed = false;
  std::unique_ptr<FdProxy> m_proxy;
};

}  // namespace inkwell::gbuffer::detail
