#include "app/peer_run_loop.h"

#include <chrono>
#include <csignal>
#include <thread>

namespace testbed::app {

namespace {

// Lock-free, so a signal handler may set it.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

void request_stop(int) { g_stop.store(true); }

}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop.store(false);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>& StopOnSignal::stop() const { return g_stop; }

void run_until_stopped(double duration_s) {
  const StopOnSignal signals;
  const auto start = std::chrono::steady_clock::now();
  while (!signals.stop().load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (duration_s > 0.0 && elapsed >= duration_s) break;
  }
}

}  // namespace testbed::app
