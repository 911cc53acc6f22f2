#include "child_process/tied_child.h"

#include <errno.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace testbed::child_process {

namespace {

// The child's side, between fork and exec: async-signal-safe calls only (the parent may have
// other threads, whose locks the child's copy of memory holds forever). Never returns.
[[noreturn]] void become_child(const TiedChildSpec& spec, char* const* argv, pid_t parent,
                               int error_fd) {
  const auto fail = [error_fd](int err) {
    // The parent reads this instead of the end of file that a successful exec leaves.
    [[maybe_unused]] const ssize_t n = ::write(error_fd, &err, sizeof err);
    ::_exit(127);  // the shell's "command not found"
  };
  if (::prctl(PR_SET_PDEATHSIG, spec.parent_death_signal) != 0) fail(errno);
  // The parent (its forking thread) died before the prctl: no signal will come; end now.
  if (::getppid() != parent) ::_exit(128 + spec.parent_death_signal);
  ::setpgid(0, 0);
  // Default dispositions (a handler is reset by exec anyway, but SIG_IGN is inherited: the
  // console ignores SIGPIPE). Signals stay blocked until just before exec, so one sent to the
  // child now (the parent-death signal) waits and then takes its default action.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  for (int s = 1; s < NSIG; ++s) {
    if (s != SIGKILL && s != SIGSTOP) ::sigaction(s, &dfl, nullptr);  // EINVAL for glibc's own
  }
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null_fd < 0) fail(errno);
  if (null_fd == STDIN_FILENO) {
    ::fcntl(null_fd, F_SETFD, 0);  // the parent had no stdin: dup2 onto itself keeps CLOEXEC
  } else if (::dup2(null_fd, STDIN_FILENO) < 0) {
    fail(errno);
  }
  const auto route = [&](int fd, const std::string& file, int target) {
    if (fd < 0 && !file.empty()) {
      fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (fd < 0) fail(errno);
    }
    if (fd < 0) return;
    if (fd == target) {
      ::fcntl(fd, F_SETFD, 0);  // dup2 onto itself would leave it close-on-exec
    } else if (::dup2(fd, target) < 0) {
      fail(errno);
    }
  };
  route(spec.stdout_fd, spec.stdout_file, STDOUT_FILENO);
  route(spec.stderr_fd, spec.stderr_file, STDERR_FILENO);
  for (const int fd : spec.inherited_fds) {
    if (::fcntl(fd, F_SETFD, 0) != 0) fail(errno);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execv(argv[0], argv);
  fail(errno);
  ::_exit(127);
}

}  // namespace

std::string find_on_path(const std::string& program) {
  if (program.empty()) return {};
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return {};
}

pid_t spawn_tied_child(const TiedChildSpec& spec) {
  if (spec.argv.empty()) throw std::invalid_argument("spawn_tied_child: no argv");
  // Everything the child needs is made before fork: it may not allocate.
  std::vector<char*> argv;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "cannot start " + spec.argv[0]);
  }
  const pid_t parent = ::getpid();
  // Every signal blocked across fork: no handler of the parent's runs in the child.
  sigset_t all, old;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &old);
  const pid_t pid = ::fork();
  if (pid == 0) become_child(spec, argv.data(), parent, error_pipe[1]);
  const int fork_errno = errno;
  ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
  ::close(error_pipe[1]);
  if (pid < 0) {
    ::close(error_pipe[0]);
    throw std::system_error(fork_errno, std::generic_category(), "cannot start " + spec.argv[0]);
  }
  // The group made from both sides (as shells do): it exists when this returns, whichever
  // runs first. EACCES once the child has exec'd: it made the group itself by then.
  ::setpgid(pid, pid);
  int child_errno = 0;
  ssize_t n;
  do {
    n = ::read(error_pipe[0], &child_errno, sizeof child_errno);
  } while (n < 0 && errno == EINTR);
  ::close(error_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof child_errno)) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw std::system_error(child_errno, std::generic_category(), "cannot start " + spec.argv[0]);
  }
  return pid;
}

void signal_child_group(pid_t child, int sig) {
  if (child <= 0) return;
  if (::kill(-child, sig) != 0) ::kill(child, sig);
}

}  // namespace testbed::child_process
