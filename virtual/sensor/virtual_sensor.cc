#include "virtual/sensor/virtual_sensor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <thread>

#include "protocols/arduino/force_line.h"
#include "virtual/fault_spec.h"

namespace testbed::virtual_sensor {

namespace arduino = protocols::arduino;
namespace optoforce = protocols::optoforce;
using net::IoStatus;
using net::Milliseconds;
using SteadyClock = std::chrono::steady_clock;

namespace {

// In SensorFault::Kind's order: parse_fault_spec's kind index is the enum's value.
constexpr virtual_peer::FaultKindName kFaultKinds[] = {
    {"garbage", false}, {"silent", false}, {"unplug", false}};
static_assert(std::size(kFaultKinds) == static_cast<std::size_t>(SensorFault::Kind::unplug) + 1);

constexpr virtual_peer::FaultGrammar kFaultGrammar{
    kFaultKinds, "KIND@SECONDS[:DURATION] (e.g. silent@1.5:0.5)", "seconds"};

}  // namespace

SensorFault parse_fault(const std::string& text) {
  const virtual_peer::FaultSpec spec = virtual_peer::parse_fault_spec(text, kFaultGrammar);
  return SensorFault{static_cast<SensorFault::Kind>(spec.kind), spec.at_s, spec.argument};
}

VirtualSensor::VirtualSensor(VirtualSensorOptions options)
    : options_(std::move(options)),
      baud_(options_.baud > 0                  ? options_.baud
            : options_.protocol == "optoforce" ? optoforce::kDefaultBaud
                                               : arduino::kDefaultBaud),
      pty_(net::Pty::open()),
      rng_(options_.seed),
      config_frames_(optoforce::kConfigHeader, optoforce::kConfigFrameBytes) {}

bool VirtualSensor::host_speed_matches() const { return pty_.host_baud() == baud_; }

double VirtualSensor::force_at(double t_s) {
  double f = options_.profile.at(t_s);
  if (options_.noise_sd_N > 0.0) f += options_.noise_sd_N * noise_(rng_);
  return f;
}

bool VirtualSensor::fault_active(SensorFault::Kind kind, double t_s) const {
  return std::any_of(options_.faults.begin(), options_.faults.end(), [&](const SensorFault& f) {
    return f.kind == kind && t_s >= f.at_s && (f.for_s == 0.0 || t_s < f.at_s + f.for_s);
  });
}

void VirtualSensor::send_garbage(std::size_t n) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> junk(n);
  for (auto& b : junk) b = static_cast<std::uint8_t>(byte(rng_));
  pty_.write_all(junk.data(), junk.size(), Milliseconds(50));
}

void VirtualSensor::handle_arduino(const std::uint8_t* data, std::size_t n, double t_s) {
  for (std::size_t i = 0; i < n; ++i) {
    if (data[i] != arduino::kRequestByte) continue;  // the sketch ignores anything else
    if (fault_active(SensorFault::Kind::silent, t_s)) continue;
    std::string reply;
    if (fault_active(SensorFault::Kind::garbage, t_s)) {
      // A malformed line: never a number (it starts with a letter), sometimes over-long.
      std::uniform_int_distribution<int> length(0, 40), printable(33, 126);
      reply = "x";
      for (int k = length(rng_); k > 0; --k) reply.push_back(static_cast<char>(printable(rng_)));
      reply += "\r\n";
    } else {
      reply = arduino::format_force_line(force_at(t_s));
    }
    pty_.write_all(reply.data(), reply.size(), Milliseconds(50));
    ++answers_;
  }
}

void VirtualSensor::handle_optoforce_bytes(const std::uint8_t* data, std::size_t n, double t_s) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!config_frames_.push(data[i])) continue;
    const std::optional<optoforce::Config> c = optoforce::decode_config(config_frames_.frame());
    if (!c) continue;
    streaming_ = c->speed != optoforce::Speed::stop;
    frame_period_s_ = streaming_ ? 1.0 / optoforce::rate_hz(c->speed) : 0.0;
    if (c->zero) zero_offset_N_ = options_.profile.at(t_s);
  }
}

void VirtualSensor::send_data_frame(double t_s) {
  if (fault_active(SensorFault::Kind::silent, t_s)) return;
  if (fault_active(SensorFault::Kind::garbage, t_s))
    return send_garbage(optoforce::kDataFrameBytes);
  optoforce::DataFrame f;
  f.sample_counter = sample_counter_++;
  const double force_N = force_at(t_s) - zero_offset_N_;
  const double counts = std::round(force_N * options_.sensitivity_counts_per_N[2]);
  f.counts[2] = static_cast<std::int16_t>(std::clamp(counts, -32768.0, 32767.0));
  const optoforce::Bytes bytes = optoforce::encode_data(f);
  pty_.write_all(bytes.data(), bytes.size(), Milliseconds(50));
  ++answers_;
}

int VirtualSensor::serve(const std::atomic<bool>& stop) {
  const auto started = SteadyClock::now();
  std::optional<SteadyClock::time_point> contact;  // the host's first request or configuration
  auto next_frame = SteadyClock::now();
  std::uint8_t buf[256];
  const bool is_arduino = options_.protocol == "arduino";
  for (long cycle = 0; !stop && cycle < (1L << 40); ++cycle) {
    const auto now = SteadyClock::now();
    if (options_.duration_s > 0.0 &&
        std::chrono::duration<double>(now - started).count() >= options_.duration_s) {
      break;
    }
    const double t_s = contact ? std::chrono::duration<double>(now - *contact).count() : 0.0;
    if (contact && fault_active(SensorFault::Kind::unplug, t_s)) {
      pty_.close();
      // Unplugged: nothing more to serve; stay until stopped so the run that saw it can end.
      while (!stop && (options_.duration_s <= 0.0 ||
                       std::chrono::duration<double>(SteadyClock::now() - started).count() <
                           options_.duration_s)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      return 0;
    }
    Milliseconds wait(10);
    if (streaming_) {
      // The DAQ samples on its own clock: a late thread sends the frames it owes (up to 0.1 s
      // of them, then it skips), so the rate holds on average as on the device.
      const auto period = std::chrono::duration_cast<SteadyClock::duration>(
          std::chrono::duration<double>(frame_period_s_));
      for (int owed = 0; now >= next_frame && owed < 100; ++owed) {
        send_data_frame(t_s);
        next_frame += period;
      }
      if (next_frame < now - std::chrono::milliseconds(100)) next_frame = now;
      const auto left = next_frame - SteadyClock::now();
      if (left < std::chrono::milliseconds(1)) {
        std::this_thread::sleep_until(next_frame);
        wait = Milliseconds(0);
      } else {
        wait = std::min(wait, std::chrono::duration_cast<Milliseconds>(left));
      }
    }
    std::size_t got = 0;
    const IoStatus s = pty_.read_some(buf, sizeof buf, got, wait);
    if (s == IoStatus::closed || s == IoStatus::error) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    if (got == 0) continue;
    // What the host sent at another speed is noise to this device.
    if (!host_speed_matches()) continue;
    if (!contact) {
      contact = SteadyClock::now();
      next_frame = *contact;
    }
    const double t_rx = std::chrono::duration<double>(SteadyClock::now() - *contact).count();
    if (is_arduino) {
      handle_arduino(buf, got, t_rx);
    } else {
      handle_optoforce_bytes(buf, got, t_rx);
    }
  }
  return 0;
}

}  // namespace testbed::virtual_sensor
