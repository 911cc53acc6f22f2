#include "sweep/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <string>
#include <system_error>

namespace testbed::sweep {

namespace fs = std::filesystem;

std::optional<RunFolderLock> RunFolderLock::try_take(const fs::path& dir) {
  const fs::path file = dir / kRunLockFile;
  // Close-on-exec: only the run it is handed to inherits it, not the sweep's other children.
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::system_error(errno, std::generic_category(), file.string());
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) return std::nullopt;
    throw std::system_error(err, std::generic_category(), "flock " + file.string());
  }
  return RunFolderLock(fd);
}

RunFolderLock::RunFolderLock(RunFolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

RunFolderLock& RunFolderLock::operator=(RunFolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

void RunFolderLock::record_holder(pid_t pid) {
  const std::string text = std::to_string(pid) + "\n";
  // Best effort: the pid is for a message only; the lock itself is the flock.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd_, text.data(), text.size(), 0);
  }
}

pid_t run_folder_holder(const fs::path& dir) {
  std::ifstream in(dir / kRunLockFile);
  long pid = 0;
  in >> pid;
  return in ? static_cast<pid_t>(pid) : 0;
}

}  // namespace testbed::sweep
