#pragma once
// Wakes the console's tailer as soon as the run writes to its folder (Linux inotify), rather
// than on a fixed poll: the log's rows reach the page within a millisecond or so of reaching
// the file. (The tailer still bounds its own rate.)
#include <chrono>
#include <filesystem>

namespace testbed::console {

class FolderWatch {
 public:
  FolderWatch();
  ~FolderWatch();
  FolderWatch(const FolderWatch&) = delete;
  FolderWatch& operator=(const FolderWatch&) = delete;
  // Watches `dir` (files written, created, moved in) instead of the previous folder; an empty
  // path or a folder that cannot be watched leaves wait() a plain timeout.
  void watch(const std::filesystem::path& dir);
  // True when the folder changed within `timeout` (the change is consumed).
  bool wait(std::chrono::milliseconds timeout);

 private:
  int fd_ = -1;
  int wd_ = -1;
};

}  // namespace testbed::console
