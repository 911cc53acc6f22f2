#pragma once
// The hand-over between a device's receive thread and the control thread: the receive thread
// stores each new state, the control thread reads the newest one and never waits for the
// network. A mutex held for one copy is enough here (a state is a few hundred bytes and the
// control thread reads it once per cycle); a lock-free triple buffer would save nothing
// measurable at 500 Hz.
#include <chrono>
#include <cstdint>
#include <mutex>

namespace testbed::hal {

template <class T>
class LatestValue {
 public:
  using Clock = std::chrono::steady_clock;

  void store(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = std::move(value);
    ++sequence_;
    stored_at_ = Clock::now();
  }
  // Copies the newest value; returns its sequence number (0: nothing stored yet).
  std::uint64_t load(T& out) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sequence_ > 0) out = value_;
    return sequence_;
  }
  std::uint64_t sequence() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return sequence_;
  }
  // Seconds since the newest value was stored (since construction when none was).
  double age_s() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::chrono::duration<double>(Clock::now() - stored_at_).count();
  }

 private:
  mutable std::mutex mutex_;
  T value_{};
  std::uint64_t sequence_ = 0;
  Clock::time_point stored_at_ = Clock::now();
};

}  // namespace testbed::hal
