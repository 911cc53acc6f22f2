#pragma once
// The clock of a rig on real hardware: ticks when the pacing device's next state arrives (a UR
// controller's RTDE packet, an IRC5's EgmRobot message), or on a monotonic timer where no
// device streams. Its watchdog: no state within watchdog_s seconds ends the wait
// with ErrorKind::connection naming the silent source. Timing is measured, never assumed:
// dt_s() is the real interval, missed_ticks() the periods without a state.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "hal/clock.h"

namespace testbed::hal {

// A receive thread calls notify() for every new state it stores; the clock waits on it.
class PacketSignal {
 public:
  void notify();
  // Waits until a packet newer than `seen` arrives or `timeout` passes; returns the newest
  // sequence number (== seen on a timeout).
  std::uint64_t wait_newer(std::uint64_t seen, std::chrono::nanoseconds timeout);
  std::uint64_t sequence() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t sequence_ = 0;
};

struct RealTimeClockOptions {
  double period_s = 0.008;
  double watchdog_s = 0.1;              // no state for this long: connection error
  std::string source = "timer";         // the pacing device, named in the watchdog's message
  std::shared_ptr<PacketSignal> pacer;  // null: a monotonic timer paces the loop
};

class RealTimeClock : public Clock {
 public:
  explicit RealTimeClock(RealTimeClockOptions options);
  Result wait_for_tick() override;
  double time_s() const override { return time_s_; }
  double period_s() const override { return options_.period_s; }
  double dt_s() const override { return dt_s_; }
  long missed_ticks() const override { return missed_; }
  bool real_time() const override { return true; }
  const std::string& source() const { return options_.source; }

 private:
  using SteadyClock = std::chrono::steady_clock;
  Result wait_for_packet();
  Result wait_for_timer();
  void stamp(SteadyClock::time_point now, long extra_missed);

  RealTimeClockOptions options_;
  SteadyClock::time_point start_;
  SteadyClock::time_point last_tick_;
  SteadyClock::time_point next_deadline_;
  std::uint64_t seen_ = 0;
  bool ticked_ = false;
  double time_s_ = 0.0;
  double dt_s_;
  long missed_ = 0;
};

}  // namespace testbed::hal
