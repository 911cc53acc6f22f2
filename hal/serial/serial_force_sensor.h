#pragma once
// The `serial` backend: a force sensor on a serial port, read by a thread of its own.
//   arduino:   seed 2's strain-gauge Arduino, polled with 't' at request_rate_hz, one line of
//              newtons per request: one axis, the device frame's z (times axis_sign).
//   optoforce: an OptoForce/OnRobot OMD 3-axis DAQ, configured (rate, filter, zero) and then
//              streaming 16-byte frames: counts / sensitivity per axis (z times axis_sign).
// Bad frames are counted and skipped, never turned into forces. max_bad_frames_in_row of them
// in a row, no good frame for timeout_s, or the port hanging up is a device fault: read() then
// fails with the cause named, "plate (serial /dev/ttyACM0): 10 bad frames in a row (last:
// checksum)", and the loop stops (exit 4). configure() fails the same way, before anything
// moves, when the port is missing or busy or the device gives no good frame within timeout_s.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "hal/force_sensor.h"
#include "hal/latest_value.h"
#include "hal/serial/serial_config.h"
#include "net/serial_port.h"
#include "protocols/optoforce/daq.h"

namespace testbed::hal::serial {

enum class SerialProtocol { arduino, optoforce };

// The sensor's options: its scenario section, and the frame its readings are in.
struct SerialSensorOptions : SerialConfig {
  std::string frame = "plate";  // ForceSensorInfo::frame
};

// What the section's values mean on the wire, the one place that says it (the sensor runs with
// these; the registry's check refuses a section for which one is missing).
SerialProtocol protocol_of(const SerialConfig& c);
int baud_of(const SerialConfig& c);  // baud, or the protocol's default when 0
// optoforce: the DAQ's configuration frame (nothing when rate_hz or filter_hz is not one the
// DAQ has).
std::optional<protocols::optoforce::Config> daq_config_of(const SerialConfig& c);

class SerialForceSensor : public ForceSensor {
 public:
  SerialForceSensor(std::string name, SerialSensorOptions options);
  ~SerialForceSensor() override;
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& out) override;
  // The loop's watchdog is not the judge of a sensor's silence here: timeout_s is (a device's own
  // limit, named in its fault), so this stays 0.
  double seconds_since_update() const override { return 0.0; }

  std::int64_t good_frames() const { return good_frames_.load(); }
  std::int64_t bad_frames() const { return bad_frames_.load(); }
  // "plate (serial /dev/ttyACM0)"
  std::string where() const;

 private:
  Result on_configure() override;
  Result on_cleanup() override;
  void run_arduino();
  void run_optoforce();
  // Reader thread: records the first fault and stops.
  void set_fault(const std::string& cause);
  std::string fault() const;
  // False when the thread must stop (asked to, or a fault was recorded).
  bool check_frames(const protocols::wire::FrameStats& stats);
  void store(const Eigen::Vector3d& force_N);
  void stop_thread();

  SerialSensorOptions options_;
  SerialProtocol protocol_;
  int baud_;
  protocols::optoforce::Config daq_;
  Eigen::Vector3d sensitivity_counts_per_N_ = Eigen::Vector3d::Ones();  // optoforce
  ForceSensorInfo info_;
  net::SerialPort port_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex fault_mutex_;
  std::string fault_;
  LatestValue<ForceReading> latest_;
  std::atomic<std::int64_t> good_frames_{0}, bad_frames_{0};
  std::atomic<std::int64_t> bytes_received_{0};
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_good_;  // reader thread only
};

}  // namespace testbed::hal::serial
