#pragma once
// A stand-in for a device that streams on its own clock (a robot controller sending state at
// its rate, a sensor sending readings): a thread that runs `produce` every period and
// publishes the result, with the faults a network shows injected on purpose: dropped packets,
// late packets, and silence. For testing the real-time loop, its watchdog and its accounting
// without hardware.
#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

namespace testbed::hal::mock {

struct StreamFaults {
  int drop_every_n = 0;         // every n-th packet is never sent (0: none)
  int delay_every_n = 0;        // every n-th packet is sent late (0: none)
  double delay_s = 0.0;         // by this much
  double silent_after_s = 0.0;  // the device stops sending after this time (0: never)
};

class StreamPeer {
 public:
  // `produce(t_s)` advances the device by one period and returns false to skip publishing;
  // `publish()` hands the packet to the receiving side.
  StreamPeer(double rate_hz, StreamFaults faults, std::function<void(double t_s)> produce,
             std::function<void()> publish);
  ~StreamPeer();
  StreamPeer(const StreamPeer&) = delete;
  StreamPeer& operator=(const StreamPeer&) = delete;

  void start();
  void stop();  // returns within one period (+ an injected delay)
  long sent() const { return sent_.load(); }
  long dropped() const { return dropped_.load(); }

 private:
  void run();

  double period_s_;
  StreamFaults faults_;
  std::function<void(double)> produce_;
  std::function<void()> publish_;
  std::atomic<bool> running_{false};
  std::atomic<long> sent_{0}, dropped_{0};
  std::thread thread_;
};

}  // namespace testbed::hal::mock
