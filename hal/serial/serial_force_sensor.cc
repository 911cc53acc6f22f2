#include "hal/serial/serial_force_sensor.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "protocols/arduino/force_line.h"

namespace testbed::hal::serial {

namespace arduino = protocols::arduino;
namespace optoforce = protocols::optoforce;
using SteadyClock = std::chrono::steady_clock;
using net::IoStatus;
using net::Milliseconds;

namespace {

double seconds_between(SteadyClock::time_point a, SteadyClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Milliseconds ms(double s) { return Milliseconds(static_cast<long>(std::max(0.0, s) * 1e3)); }

}  // namespace

SerialProtocol protocol_of(const SerialConfig& c) {
  return c.protocol == "optoforce" ? SerialProtocol::optoforce : SerialProtocol::arduino;
}

int baud_of(const SerialConfig& c) {
  if (c.baud > 0) return c.baud;
  return protocol_of(c) == SerialProtocol::optoforce ? optoforce::kDefaultBaud
                                                     : arduino::kDefaultBaud;
}

std::optional<optoforce::Config> daq_config_of(const SerialConfig& c) {
  const auto speed = optoforce::speed_for_rate_hz(c.rate_hz);
  const auto filter = optoforce::filter_for_cutoff_hz(c.filter_hz);
  if (!speed || !filter) return std::nullopt;
  return optoforce::Config{*speed, *filter, c.zero};
}

SerialForceSensor::SerialForceSensor(std::string name, SerialSensorOptions options)
    : ForceSensor(std::move(name)),
      options_(std::move(options)),
      protocol_(protocol_of(options_)),
      baud_(baud_of(options_)) {
  if (protocol_ == SerialProtocol::optoforce) {
    daq_ = daq_config_of(options_).value_or(
        optoforce::Config{optoforce::Speed::hz1000, optoforce::Filter::none, options_.zero});
    const auto& s = options_.sensitivity_counts_per_N;
    if (s.size() == 3) sensitivity_counts_per_N_ = {s[0], s[1], s[2]};
  }
  info_.frame = options_.frame;
  info_.axes = protocol_ == SerialProtocol::arduino ? 1 : 3;
  // How old a reading is: arduino, half a request period on average (the line answers the last
  // request; the sketch's moving average adds its own group delay, which depends on its loop
  // rate and is not known here); optoforce, one DAQ frame.
  info_.latency_s = protocol_ == SerialProtocol::arduino
                        ? 0.5 / options_.request_rate_hz
                        : 1.0 / std::max(1.0, protocols::optoforce::rate_hz(daq_.speed));
}

SerialForceSensor::~SerialForceSensor() { stop_thread(); }

std::string SerialForceSensor::where() const {
  return fmt::format("{} (serial {})", name(), options_.port);
}

Result SerialForceSensor::on_configure() {
  try {
    port_ = net::SerialPort::open(options_.port, baud_);
  } catch (const net::SerialError& e) {
    return Result::error(ErrorKind::connection, fmt::format("{}: {}", where(), e.what()));
  }
  {
    std::lock_guard<std::mutex> lock(fault_mutex_);
    fault_.clear();
  }
  stop_ = false;
  started_ = SteadyClock::now();
  last_good_ = started_;
  thread_ = std::thread([this] {
    if (protocol_ == SerialProtocol::arduino) {
      run_arduino();
    } else {
      run_optoforce();
    }
  });
  // Nothing moves until the sensor has answered at this speed.
  const auto deadline = started_ + ms(options_.timeout_s);
  while (latest_.sequence() == 0 && fault().empty() && SteadyClock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (latest_.sequence() > 0) return Result::ok();
  std::string cause = fault();
  stop_thread();
  port_.close();
  if (cause.empty() || cause.find("no good frame") != std::string::npos) {
    cause = bytes_received_ == 0
                ? fmt::format("no answer at {} baud (nothing received in {:g} s)", baud_,
                              options_.timeout_s)
                : fmt::format("no answer at {} baud (no good frame in {:g} s: {} bad)", baud_,
                              options_.timeout_s, bad_frames_.load());
    cause = fmt::format("{}: {}", where(), cause);
  }
  return Result::error(ErrorKind::connection, cause);
}

Result SerialForceSensor::on_cleanup() {
  stop_thread();
  port_.close();
  return Result::ok();
}

void SerialForceSensor::stop_thread() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

Result SerialForceSensor::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  if (const std::string f = fault(); !f.empty()) {
    const Result error = Result::error(ErrorKind::fault, f);
    return state() == LifecycleState::active ? enter_fault(error) : error;
  }
  latest_.load(out);
  return Result::ok();
}

void SerialForceSensor::set_fault(const std::string& cause) {
  std::lock_guard<std::mutex> lock(fault_mutex_);
  if (fault_.empty()) fault_ = fmt::format("{}: {}", where(), cause);
  stop_ = true;
}

std::string SerialForceSensor::fault() const {
  std::lock_guard<std::mutex> lock(fault_mutex_);
  return fault_;
}

void SerialForceSensor::store(const Eigen::Vector3d& force_N) {
  const auto now = SteadyClock::now();
  last_good_ = now;
  ForceReading r;
  r.t_s = seconds_between(started_, now);
  r.force_N = force_N;
  latest_.store(r);
}

bool SerialForceSensor::check_frames(const protocols::wire::FrameStats& stats) {
  good_frames_ = stats.good;
  bad_frames_ = stats.bad;
  if (stats.bad_in_row >= options_.max_bad_frames_in_row) {
    set_fault(fmt::format("{} bad frames in a row (last: {})", stats.bad_in_row, stats.last_error));
    return false;
  }
  const double quiet_s = seconds_between(last_good_, SteadyClock::now());
  if (quiet_s > options_.timeout_s) {
    set_fault(stats.good == 0
                  ? fmt::format("no good frame in {:g} s", options_.timeout_s)
                  : fmt::format("no good frame for {:.3f} s (limit {:g} s{})", quiet_s,
                                options_.timeout_s,
                                stats.bad > 0 ? fmt::format(", last bad: {}", stats.last_error)
                                              : std::string()));
    return false;
  }
  return !stop_;
}

void SerialForceSensor::run_arduino() {
  arduino::LineSplitter lines;
  const auto period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(1.0 / options_.request_rate_hz));
  // A reply may take up to one request period, but at least 20 ms (a USB-serial adapter's
  // latency timer is up to 16 ms).
  const auto reply_wait = std::max<SteadyClock::duration>(period, std::chrono::milliseconds(20));
  auto next_request = SteadyClock::now();
  std::uint8_t buf[64];
  for (long cycle = 0; !stop_ && cycle < (1L << 40); ++cycle) {
    const std::uint8_t request = arduino::kRequestByte;
    const IoStatus w = port_.write_all(&request, 1, Milliseconds(100));
    if (w == IoStatus::closed) return set_fault("the port hung up (unplugged?)");
    const auto reply_deadline = SteadyClock::now() + reply_wait;
    bool answered = false;
    while (!answered && !stop_ && SteadyClock::now() < reply_deadline) {
      std::size_t got = 0;
      const auto left =
          std::chrono::duration_cast<Milliseconds>(reply_deadline - SteadyClock::now());
      const IoStatus s = port_.read_some(buf, sizeof buf, got, std::max(left, Milliseconds(1)));
      if (s == IoStatus::closed) return set_fault("the port hung up (unplugged?)");
      if (s == IoStatus::error) return set_fault("read error on the port");
      bytes_received_ += static_cast<std::int64_t>(got);
      for (std::size_t i = 0; i < got; ++i) {
        if (auto line = lines.push(buf[i])) {
          if (line->error == arduino::LineError::none) {
            store({0.0, 0.0, options_.axis_sign * line->force_N});
            answered = true;
          }
          if (!check_frames(lines.stats())) return;
        }
      }
    }
    if (!check_frames(lines.stats())) return;
    next_request += period;
    const auto now = SteadyClock::now();
    if (next_request < now) next_request = now;  // behind: no burst of requests to catch up
    std::this_thread::sleep_until(next_request);
  }
}

void SerialForceSensor::run_optoforce() {
  const optoforce::Bytes config = optoforce::encode_config(daq_);
  if (port_.write_all(config.data(), config.size(), Milliseconds(200)) != IoStatus::ok) {
    return set_fault("the configuration frame could not be sent");
  }
  optoforce::FrameScanner frames(optoforce::kDataHeader, optoforce::kDataFrameBytes);
  const Eigen::Vector3d sensitivity = sensitivity_counts_per_N_;
  std::uint8_t buf[256];
  for (long chunk = 0; !stop_ && chunk < (1L << 40); ++chunk) {
    std::size_t got = 0;
    const IoStatus s = port_.read_some(buf, sizeof buf, got, Milliseconds(20));
    if (s == IoStatus::closed) return set_fault("the port hung up (unplugged?)");
    if (s == IoStatus::error) return set_fault("read error on the port");
    bytes_received_ += static_cast<std::int64_t>(got);
    for (std::size_t i = 0; i < got; ++i) {
      if (!frames.push(buf[i])) continue;
      const optoforce::DataFrame f = optoforce::decode_data(frames.frame());
      Eigen::Vector3d force_N(f.counts[0] / sensitivity.x(), f.counts[1] / sensitivity.y(),
                              f.counts[2] / sensitivity.z());
      force_N.z() *= options_.axis_sign;
      store(force_N);
    }
    if (!check_frames(frames.stats())) return;
  }
}

}  // namespace testbed::hal::serial
