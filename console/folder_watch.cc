#include "console/folder_watch.h"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <thread>

namespace testbed::console {

FolderWatch::FolderWatch() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {}

FolderWatch::~FolderWatch() {
  if (fd_ >= 0) ::close(fd_);
}

void FolderWatch::watch(const std::filesystem::path& dir) {
  if (fd_ < 0) return;
  if (wd_ >= 0) inotify_rm_watch(fd_, wd_);
  wd_ = dir.empty() ? -1
                    : inotify_add_watch(fd_, dir.c_str(),
                                        IN_MODIFY | IN_CREATE | IN_CLOSE_WRITE | IN_MOVED_TO);
}

bool FolderWatch::wait(std::chrono::milliseconds timeout) {
  if (fd_ < 0 || wd_ < 0) {
    std::this_thread::sleep_for(timeout);
    return false;
  }
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return false;
  // A writer's batch reaches the file in several write()s (the stream's buffer): wait a moment
  // for the rest, so one wake reads the whole batch.
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  alignas(inotify_event) char buf[4096];
  while (::read(fd_, buf, sizeof buf) > 0) {
  }
  return true;
}

}  // namespace testbed::console
