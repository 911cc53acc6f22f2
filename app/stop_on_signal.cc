#include "app/stop_on_signal.h"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>

namespace testbed::app {

namespace {

// Lock-free, so a signal handler may set it.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int) { g_stop.store(true); }

// open, dup2 and close are async-signal-safe; errno is kept for the code the signal interrupted.
extern "C" void hang_up(int) {
  const int saved_errno = errno;
  g_stop.store(true);
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null_fd >= 0) {
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
    ::close(null_fd);
  }
  errno = saved_errno;
}

}  // namespace

void install_hangup_handler() {
  struct sigaction action {};
  action.sa_handler = hang_up;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGHUP, &action, nullptr);
}

StopOnSignal::StopOnSignal() {
  g_stop.store(false);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  install_hangup_handler();
}

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>& StopOnSignal::stop() const { return g_stop; }

}  // namespace testbed::app
