#pragma once
// A virtual controller's fixed cycle (the UR's 500/125 Hz, the IRC5's 4 ms motion cycle) on
// the steady clock, and the real-time priority its thread asks for: what a robot controller's
// cycle does, shared by the virtual UR and the virtual IRC5.
#include <pthread.h>

#include <chrono>
#include <thread>

namespace testbed::virtual_peer {

// SCHED_FIFO above the PC-side loop (which asks for 50, tasks/control_loop.cc), best effort (it
// needs root or CAP_SYS_NICE; refused, the thread runs as a normal one). True when granted.
inline bool request_realtime_priority(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
}

// The ticks are counted from construction: wait() sleeps until the next one, so the cycle's
// rate holds whatever each cycle's work took.
class CyclePacer {
 public:
  using Clock = std::chrono::steady_clock;

  explicit CyclePacer(double period_s)
      : period_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s))),
        next_(Clock::now()) {}

  // At the top of a cycle.
  void wait() {
    next_ += period_;
    std::this_thread::sleep_until(next_);
  }

  // At the end of a cycle: behind by more than a cycle (a slow machine), catch up without a
  // burst.
  void skip_if_behind() {
    if (Clock::now() > next_ + period_) next_ = Clock::now();
  }

 private:
  Clock::duration period_;
  Clock::time_point next_;
};

}  // namespace testbed::virtual_peer
