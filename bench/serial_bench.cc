// The serial force sensors through a pty: `testbed virtual sensor`'s device (in a thread of this
// process) and the host side as the `serial` backend reads it (SerialPort and the codecs).
//   arduino:   request-to-line latency ('t' written -> the whole line parsed), p50/p99/max,
//              polled back to back for the duration.
//   optoforce: data frames per second at the 1000 Hz setting, and the inter-frame interval's
//              p50/p99/max as the host receives them.
// Usage: serial_bench [seconds per protocol, default 10]. A timed run, not a Google Benchmark
// loop: the figures are percentiles of one run, as the README quotes them.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "analysis/statistics.h"
#include "net/serial_port.h"
#include "protocols/arduino/force_line.h"
#include "protocols/optoforce/daq.h"
#include "virtual/sensor/virtual_sensor.h"

namespace {

using namespace testbed;
using Clock = std::chrono::steady_clock;
using net::Milliseconds;

struct Device {
  explicit Device(const char* protocol)
      : sensor([&] {
          virtual_sensor::VirtualSensorOptions o;
          o.protocol = protocol;
          o.profile = virtual_sensor::ForceProfile::constant(2.5);
          return o;
        }()) {
    thread = std::thread([this] { sensor.serve(stop); });
  }
  ~Device() {
    stop = true;
    thread.join();
  }
  virtual_sensor::VirtualSensor sensor;
  std::atomic<bool> stop{false};
  std::thread thread;
};

void bench_arduino(double seconds) {
  Device device("arduino");
  net::SerialPort port = net::SerialPort::open(device.sensor.port(), 115200);
  protocols::arduino::LineSplitter lines;
  std::vector<double> latency_s;
  long timeouts = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  std::uint8_t buf[64];
  while (Clock::now() < end) {
    const auto t0 = Clock::now();
    const std::uint8_t t = 't';
    port.write_all(&t, 1, Milliseconds(100));
    bool done = false;
    for (int k = 0; k < 100 && !done; ++k) {
      std::size_t got = 0;
      if (port.read_some(buf, sizeof buf, got, Milliseconds(100)) != net::IoStatus::ok) break;
      for (std::size_t i = 0; i < got; ++i) done = lines.push(buf[i]).has_value() || done;
    }
    if (done) {
      latency_s.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    } else {
      ++timeouts;
    }
  }
  std::printf(
      "arduino (pty, 115200 baud set): %zu requests in %.0f s = %.0f lines/s; "
      "request-to-line latency p50 %.1f us, p99 %.1f us, max %.1f us; %ld timeouts, "
      "%lld bad lines\n",
      latency_s.size(), seconds, static_cast<double>(latency_s.size()) / seconds,
      analysis::percentile(latency_s, 0.5) * 1e6, analysis::percentile(latency_s, 0.99) * 1e6,
      latency_s.empty() ? 0.0 : *std::max_element(latency_s.begin(), latency_s.end()) * 1e6,
      timeouts, static_cast<long long>(lines.stats().bad));
}

void bench_optoforce(double seconds) {
  namespace optoforce = protocols::optoforce;
  Device device("optoforce");
  net::SerialPort port = net::SerialPort::open(device.sensor.port(), 1000000);
  const optoforce::Bytes config =
      optoforce::encode_config({optoforce::Speed::hz1000, optoforce::Filter::none, false});
  port.write_all(config.data(), config.size(), Milliseconds(100));
  optoforce::FrameScanner frames(optoforce::kDataHeader, optoforce::kDataFrameBytes);
  std::vector<double> interval_s;
  Clock::time_point previous{};
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  std::uint8_t buf[256];
  long count = 0;
  while (Clock::now() < end) {
    std::size_t got = 0;
    if (port.read_some(buf, sizeof buf, got, Milliseconds(100)) != net::IoStatus::ok) continue;
    const auto now = Clock::now();
    for (std::size_t i = 0; i < got; ++i) {
      if (!frames.push(buf[i])) continue;
      if (count++ > 0) interval_s.push_back(std::chrono::duration<double>(now - previous).count());
      previous = now;
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf(
      "optoforce (pty, 1000 Hz setting): %ld frames in %.1f s = %.1f frames/s; "
      "inter-frame p50 %.3f ms, p99 %.3f ms, max %.3f ms; %lld bad frames\n",
      count, elapsed, static_cast<double>(count) / elapsed,
      analysis::percentile(interval_s, 0.5) * 1e3, analysis::percentile(interval_s, 0.99) * 1e3,
      interval_s.empty() ? 0.0 : *std::max_element(interval_s.begin(), interval_s.end()) * 1e3,
      static_cast<long long>(frames.stats().bad));
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  if (!(seconds > 0.0)) {
    std::fprintf(stderr, "usage: serial_bench [seconds per protocol]\n");
    return 2;
  }
  bench_arduino(seconds);
  bench_optoforce(seconds);
  return 0;
}
