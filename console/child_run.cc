#include "console/child_run.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstring>
#include <stdexcept>

extern char** environ;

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
  std::vector<char*> c;
  for (const std::string& a : argv) c.push_back(const_cast<char*>(a.c_str()));
  c.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  // The child's own stdin is /dev/null: a run that asks the user (freedrive teach) does not
  // wait on the console's terminal.
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  // Default signal handling in the child whatever the console's, and its own process group, so
  // a Ctrl-C at the console's terminal reaches the console, which stops the run itself.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETPGROUP);
  const int rc = ::posix_spawn(&pid_, c[0], &actions, &attr, c.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (rc != 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(rc));
  }
  watcher_ = std::thread([this, o = out_pipe[0], e = err_pipe[0]] { watch(o, e); });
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
  ::kill(pid_, SIGINT);  // not yet reaped (the watcher reaps under this mutex): our child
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
      ::kill(pid_, SIGKILL);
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
