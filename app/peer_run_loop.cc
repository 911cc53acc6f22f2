#include "app/peer_run_loop.h"

#include <chrono>
#include <thread>

namespace testbed::app {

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
