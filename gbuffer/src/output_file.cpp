// OutputFile and FdProxy (see output_file.h): O_TMPFILE + linkat, or a named temporary.
#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace inkwell::gbuffer::detail {

namespace {

std::string errno_text(int e) { return std::strerror(e); }

std::string unique_temp_path(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

std::string folder_of(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

// -1 with errno set. EOPNOTSUPP/EISDIR/EINVAL (no O_TMPFILE here) and a missing /proc
// (nothing to link from) ask for the named fallback; everything else is a real error.
int open_anonymous(const std::string& folder) {
#ifdef O_TMPFILE
  if (::access("/proc/self/fd", X_OK) != 0) {
    errno = EOPNOTSUPP;
    return -1;
  }
  int fd;
  do {
    fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
  } while (fd < 0 && errno == EINTR);
  return fd;
#else
  (void)folder;
  errno = EOPNOTSUPP;
  return -1;
#endif
}

bool wants_fallback(int e) { return e == EOPNOTSUPP || e == EISDIR || e == EINVAL; }

}  // namespace

// ---- FdProxy ----------------------------------------------------------------------------

void FdProxy::record(int err) {
  std::lock_guard<std::mutex> lock(m_mutex);
  if (m_errno == 0) {
    m_errno = err;
    m_error = errno_text(err);  // IOProxy::error(), for OIIO's own messages
  }
}

int FdProxy::first_errno() const {
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_errno;
}

size_t FdProxy::pwrite(const void* buf, size_t size, int64_t offset) {
  const char* p = static_cast<const char*>(buf);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(m_fd, p + done, size - done, offset + static_cast<int64_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      record(n < 0 ? errno : EIO);  // 0 bytes for a non-empty write: say I/O error
      break;
    }
    done += static_cast<size_t>(n);
  }
  return done;
}

size_t FdProxy::write(const void* buf, size_t size) {
  const size_t n = pwrite(buf, size, m_pos);
  m_pos += static_cast<int64_t>(n);
  return n;
}

size_t FdProxy::pread(void* buf, size_t size, int64_t offset) {
  char* p = static_cast<char*>(buf);
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(m_fd, p + done, size - done, offset + static_cast<int64_t>(done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) record(errno);
    if (n <= 0) break;  // 0: end of file, which a writer reading back its own header may meet
    done += static_cast<size_t>(n);
  }
  return done;
}

size_t FdProxy::read(void* buf, size_t size) {
  const size_t n = pread(buf, size, m_pos);
  m_pos += static_cast<int64_t>(n);
  return n;
}

size_t FdProxy::size() const {
  struct stat st {};
  return ::fstat(m_fd, &st) == 0 ? static_cast<size_t>(st.st_size) : 0;
}

// ---- OutputFile -------------------------------------------------------------------------

OutputFile::OutputFile(std::string path, int fd, std::string named_temp)
    : m_path(std::move(path)), m_fd(fd), m_named_temp(std::move(named_temp)),
      m_oiio_name(m_named_temp.empty() ? "/proc/self/fd/" + std::to_string(fd) : m_named_temp),
      m_proxy(std::make_unique<FdProxy>(m_path, fd)) {}

int OutputFile::failure_errno() {
  if (const int e = write_errno()) return e;
  struct stat st {};
  if (m_fd < 0 || ::fstat(m_fd, &st) != 0) return 0;
  // 64 KiB: more than any file system's block, so a full disk cannot absorb it in a tail block.
  static const std::vector<char> zeros(64 * 1024, 0);
  ssize_t n;
  do {
    n = ::pwrite(m_fd, zeros.data(), zeros.size(), st.st_size);
  } while (n < 0 && errno == EINTR);
  return n < 0 ? errno : 0;
}

OutputFile::~OutputFile() {
  if (m_fd >= 0) ::close(m_fd);
  if (!m_committed && !m_named_temp.empty()) ::unlink(m_named_temp.c_str());
}

Expected<std::unique_ptr<OutputFile>> OutputFile::create(const std::string& path) {
  const std::string folder = folder_of(path);
  int fd = open_anonymous(folder);
  if (fd >= 0) return std::unique_ptr<OutputFile>(new OutputFile(path, fd, ""));
  if (!wants_fallback(errno)) {
    return Status::input_error(path + ": cannot create a file in " + folder + ": " + errno_text(errno));
  }
  const std::string tmp = unique_temp_path(path);
  do {
    fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  } while (fd < 0 && errno == EINTR);
  if (fd < 0) return Status::input_error(path + ": cannot create " + tmp + ": " + errno_text(errno));
  return std::unique_ptr<OutputFile>(new OutputFile(path, fd, tmp));
}

Status OutputFile::commit() {
  // A full disk or a failing device may only say so here (delayed allocation, NFS).
  if (::fsync(m_fd) != 0) return Status::input_error(m_path + ": write failed on flush: " + errno_text(errno));

  if (!m_named_temp.empty()) {
    const int closed = ::close(m_fd);
    m_fd = -1;
    if (closed != 0) return Status::input_error(m_path + ": write failed on close: " + errno_text(errno));
    if (std::rename(m_named_temp.c_str(), m_path.c_str()) != 0) {
      return Status::input_error(m_path + ": cannot rename the temporary file into place: " + errno_text(errno));
    }
    m_committed = true;
    return {};
  }

  // linkat cannot replace a file: a new path is linked directly (no name ever shows a partial
  // file); an existing one gets a named link first and is replaced by rename(). Only a SIGKILL
  // between those two calls (microseconds) can leave PATH.tmp-* behind.
  const std::string& proc = m_oiio_name;  // /proc/self/fd/N
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, m_path.c_str(), AT_SYMLINK_FOLLOW) == 0) {
    m_committed = true;
    return {};
  }
  if (errno != EEXIST) {
    return Status::input_error(m_path + ": cannot link the finished file into place: " + errno_text(errno));
  }
  const std::string tmp = unique_temp_path(m_path);
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    return Status::input_error(m_path + ": cannot link the finished file into place: " + errno_text(errno));
  }
  if (std::rename(tmp.c_str(), m_path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    return Status::input_error(m_path + ": cannot rename the finished file into place: " + errno_text(e));
  }
  m_committed = true;
  return {};
}

}  // namespace inkwell::gbuffer::detail
