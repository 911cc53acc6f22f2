#include "hal/realtime_clock.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace testbed::hal {

void PacketSignal::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++sequence_;
  }
  cv_.notify_all();
}

std::uint64_t PacketSignal::wait_newer(std::uint64_t seen, std::chrono::nanoseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, timeout, [&] { return sequence_ > seen; });
  return sequence_;
}

std::uint64_t PacketSignal::sequence() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sequence_;
}

RealTimeClock::RealTimeClock(RealTimeClockOptions options)
    : options_(std::move(options)), start_(SteadyClock::now()), dt_s_(options_.period_s) {
  if (!(options_.period_s > 0.0) || !(options_.watchdog_s > 0.0)) {
    throw std::invalid_argument("RealTimeClock: need period_s > 0 and watchdog_s > 0");
  }
  last_tick_ = start_;
  next_deadline_ = start_;
  if (options_.pacer) seen_ = options_.pacer->sequence();
}

void RealTimeClock::stamp(SteadyClock::time_point now, long extra_missed) {
  const double dt = std::chrono::duration<double>(now - last_tick_).count();
  if (ticked_) {
    dt_s_ = dt;
    // A gap of k periods means k - 1 states that never came (or came and were overtaken). A
    // state late by less than three quarters of a period is late, not missed.
    const long gap = static_cast<long>(std::floor(dt / options_.period_s + 0.25)) - 1;
    missed_ += std::max(gap, extra_missed);
  }
  if (!ticked_) {
    // Time starts at the first state, one period in (as the sim's first tick): connecting,
    // powering on and starting the robot's program happen before and are not run time.
    start_ = now - std::chrono::duration_cast<SteadyClock::duration>(
                       std::chrono::duration<double>(options_.period_s));
  }
  ticked_ = true;
  last_tick_ = now;
  time_s_ = std::chrono::duration<double>(now - start_).count();
}

Result RealTimeClock::wait_for_tick() {
  return options_.pacer ? wait_for_packet() : wait_for_timer();
}

Result RealTimeClock::wait_for_packet() {
  const auto limit = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(options_.watchdog_s));
  const std::uint64_t newest = options_.pacer->wait_newer(seen_, limit);
  if (newest == seen_) {
    return Result::error(
        ErrorKind::connection,
        fmt::format("watchdog: {} went quiet: no state for {:.1f} ms ({:.1f} control periods of "
                    "{:.1f} ms)",
                    options_.source, options_.watchdog_s * 1e3,
                    options_.watchdog_s / options_.period_s, options_.period_s * 1e3));
  }
  // More than one new packet: the loop was late and the older ones were overtaken.
  const long overtaken = static_cast<long>(newest - seen_) - 1;
  seen_ = newest;
  stamp(SteadyClock::now(), overtaken);
  return Result::ok();
}

Result RealTimeClock::wait_for_timer() {
  const auto period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.period_s));
  next_deadline_ += period;
  const auto now = SteadyClock::now();
  if (now > next_deadline_ + period) {
    // The loop overran by more than a period: skip the deadlines that passed (counted as
    // missed by stamp) instead of running a burst of back-to-back cycles to catch up.
    const auto behind = (now - next_deadline_) / period;
    next_deadline_ += behind * period;
  }
  std::this_thread::sleep_until(next_deadline_);
  stamp(SteadyClock::now(), 0);
  return Result::ok();
}

}  // namespace testbed::hal
