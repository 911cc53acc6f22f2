#pragma once
// A run folder's lock: one process writes a run folder at a time. The sweep takes it (flock on
// a file in the folder) before it touches the folder, the run's process inherits it and holds
// it for its whole life, and the sweep lets go only after writing the run's marker. A rerun
// after `kill -9` of a sweep whose runs are still stopping finds their folders held and waits
// for them (they got SIGTERM when the sweep died) instead of starting the same index beside
// them. The lock goes with the last process holding it, however that ends; the file stays.
#include <sys/types.h>

#include <filesystem>
#include <optional>

namespace testbed::sweep {

inline constexpr const char* kRunLockFile = "sweep_run.lock";

class RunFolderLock {
 public:
  // The lock of `dir` (an existing folder), or nullopt at once if another process holds it.
  // Throws std::system_error when the lock file cannot be opened.
  static std::optional<RunFolderLock> try_take(const std::filesystem::path& dir);

  RunFolderLock(RunFolderLock&& other) noexcept;
  RunFolderLock& operator=(RunFolderLock&& other) noexcept;
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;
  ~RunFolderLock();  // this process's hold ends (a child that inherited fd() still holds it)

  // The descriptor a child inherits to hold the lock with us (child_process inherited_fds).
  int fd() const { return fd_; }
  // Writes `pid` (the run's process) into the file, for the message of a rerun that finds it
  // held.
  void record_holder(pid_t pid);

 private:
  explicit RunFolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// The pid last written into dir's lock file (0 if none): who holds it, if anyone does.
pid_t run_folder_holder(const std::filesystem::path& dir);

}  // namespace testbed::sweep
