#include "console/child_run.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <future>
#include <stdexcept>

#include "child_process/tied_child.h"

namespace testbed::console {

namespace {

constexpr std::size_t kKeptLines = 40;
constexpr std::size_t kMaxLineBytes = 4096;  // a longer line is cut (a runaway print)

void keep(std::deque<std::string>& lines, std::string line) {
  lines.push_back(std::move(line));
  while (lines.size() > kKeptLines) lines.pop_front();
}

}  // namespace

ChildRun::ChildRun(const std::vector<std::string>& argv, LineCallback on_line, ExitCallback on_exit)
    : on_line_(std::move(on_line)), on_exit_(std::move(on_exit)) {
  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    throw std::runtime_error("pipe failed");
  }
  // The watcher thread forks the child: the parent-death signal follows the forking thread,
  // and this one lives exactly as long as the child (it reaps it), whereas the caller is an
  // HTTP worker of a pool. The child dies with the console (SIGHUP: the run's safe stop)
  // however the console ends, SIGKILL included.
  std::promise<void> started;
  std::future<void> started_result = started.get_future();
  watcher_ = std::thread([this, argv, out_pipe, err_pipe, started = std::move(started)]() mutable {
    child_process::TiedChildSpec spec;
    spec.argv = argv;
    spec.stdout_fd = out_pipe[1];
    spec.stderr_fd = err_pipe[1];
    // SIGHUP, the hang-up: the run stops safely and knows that nobody reads its output any
    // more (the pipes to this console are gone), so it does not die of SIGPIPE at its next line
    // (app/stop_on_signal.h).
    spec.parent_death_signal = SIGHUP;
    try {
      pid_ = child_process::spawn_tied_child(spec);
    } catch (const std::exception& e) {
      for (const int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
      started.set_exception(std::make_exception_ptr(std::runtime_error(e.what())));
      return;
    }
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    started.set_value();  // pid_ is published to the constructor's thread by the future
    watch(out_pipe[0], err_pipe[0]);
  });
  try {
    started_result.get();
  } catch (...) {
    watcher_.join();
    throw;
  }
}

ChildRun::~ChildRun() {
  if (running()) stop(std::chrono::seconds(5));
  if (watcher_.joinable()) watcher_.join();
}

bool ChildRun::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !exited_;
}

void ChildRun::stop(std::chrono::milliseconds grace) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (exited_) return;
  // Not yet reaped (the watcher reaps under this mutex): the group is still our child's.
  child_process::signal_child_group(pid_, SIGINT);
  const auto at = std::chrono::steady_clock::now() + grace;
  if (!kill_at_ || at < *kill_at_) kill_at_ = at;
}

std::optional<ChildExit> ChildRun::wait_for(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!exited_cv_.wait_for(lock, timeout, [&] { return exited_; })) return std::nullopt;
  return exit_;
}

void ChildRun::watch(int out_fd, int err_fd) {
  std::deque<std::string> out_lines, err_lines;
  std::string partial[2];
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  int open_fds = 2;
  int status = 0;
  bool reaped = false;
  char buf[4096];
  while (!reaped) {
    if (open_fds > 0) ::poll(fds, 2, 50);
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n <= 0) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
        continue;
      }
      partial[i].append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = partial[i].find('\n')) != std::string::npos;) {
        std::string line = partial[i].substr(0, std::min(nl, kMaxLineBytes));
        partial[i].erase(0, nl + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        // A progress bar redraws with \r: the last state of the line is what counts.
        if (const auto cr = line.rfind('\r'); cr != std::string::npos) line.erase(0, cr + 1);
        if (on_line_) on_line_(i == 1, line);
        keep(i == 1 ? err_lines : out_lines, std::move(line));
      }
      if (partial[i].size() > kMaxLineBytes) partial[i].erase(0, partial[i].size() - kMaxLineBytes);
    }
    if (open_fds == 0) {
      // Both pipes closed: the child is exiting (or closed them and goes on: keep checking).
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped = true;
    } else if (kill_at_ && std::chrono::steady_clock::now() >= *kill_at_) {
      child_process::signal_child_group(pid_, SIGKILL);
      kill_at_.reset();
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (!partial[i].empty()) keep(i == 1 ? err_lines : out_lines, partial[i]);
    if (fds[i].fd >= 0) ::close(fds[i].fd);
  }
  ChildExit e;
  e.code = WIFEXITED(status)     ? WEXITSTATUS(status)
           : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                 : -1;
  e.last_stderr.assign(err_lines.begin(), err_lines.end());
  e.last_stdout.assign(out_lines.begin(), out_lines.end());
  if (on_exit_) on_exit_(e);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    exited_ = true;
    exit_ = e;
  }
  exited_cv_.notify_all();
}

}  // namespace testbed::console
