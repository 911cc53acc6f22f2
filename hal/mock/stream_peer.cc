#include "hal/mock/stream_peer.h"

#include <stdexcept>

namespace testbed::hal::mock {

StreamPeer::StreamPeer(double rate_hz, StreamFaults faults, std::function<void(double)> produce,
                       std::function<void()> publish)
    : period_s_(1.0 / rate_hz),
      faults_(faults),
      produce_(std::move(produce)),
      publish_(std::move(publish)) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("StreamPeer: rate_hz must be > 0");
}

StreamPeer::~StreamPeer() { stop(); }

void StreamPeer::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void StreamPeer::stop() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
}

void StreamPeer::run() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s_));
  for (long k = 1; running_.load(); ++k) {
    std::this_thread::sleep_until(start + k * period);
    const double t_s = static_cast<double>(k) * period_s_;
    produce_(t_s);
    if (faults_.silent_after_s > 0.0 && t_s > faults_.silent_after_s) continue;
    if (faults_.drop_every_n > 0 && k % faults_.drop_every_n == 0) {
      ++dropped_;
      continue;
    }
    if (faults_.delay_every_n > 0 && k % faults_.delay_every_n == 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(faults_.delay_s));
    }
    publish_();
    ++sent_;
  }
}

}  // namespace testbed::hal::mock
