#pragma once
// One run as a child process (the testbed binary's own `run` command), watched from a thread:
// its stdout and stderr lines are kept (the last few, bounded) and handed to a callback as they
// come; its exit is reaped by that thread alone, so a signal never reaches a reused pid. Stop
// is the run's own Ctrl-C (SIGINT: safe stop, log kept, exit 130) to its process group, then
// SIGKILL after a bounded wait. The child dies with the console however that ends (SIGKILL,
// SIGHUP included): it is tied to the watcher thread (child_process/tied_child.h), which
// forks it and lives until it is reaped.
#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace testbed::console {

struct ChildExit {
  int code = -1;  // the exit code, or 128 + signal (the shell's convention)
  std::vector<std::string> last_stderr;
  std::vector<std::string> last_stdout;
};

class ChildRun {
 public:
  using LineCallback = std::function<void(bool is_stderr, const std::string& line)>;
  using ExitCallback = std::function<void(const ChildExit&)>;

  // Starts argv (argv[0]: the executable); throws std::runtime_error when it cannot.
  ChildRun(const std::vector<std::string>& argv, LineCallback on_line, ExitCallback on_exit);
  ~ChildRun();  // stops a running child (SIGINT, then SIGKILL) and joins
  ChildRun(const ChildRun&) = delete;
  ChildRun& operator=(const ChildRun&) = delete;

  pid_t pid() const { return pid_; }
  bool running() const;
  // SIGINT now; SIGKILL if the child has not exited after `grace`. Returns at once.
  void stop(std::chrono::milliseconds grace = std::chrono::seconds(10));
  // Waits up to `timeout` for the exit; the exit if it happened.
  std::optional<ChildExit> wait_for(std::chrono::milliseconds timeout) const;

 private:
  void watch(int out_fd, int err_fd);

  pid_t pid_ = -1;
  LineCallback on_line_;
  ExitCallback on_exit_;
  mutable std::mutex mutex_;
  mutable std::condition_variable exited_cv_;
  bool exited_ = false;
  ChildExit exit_;
  std::optional<std::chrono::steady_clock::time_point> kill_at_;
  std::thread watcher_;
};

}  // namespace testbed::console
