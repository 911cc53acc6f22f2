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
#include <string>
#include <thread>

#include "hal/force_sensor.h"
#include "hal/latest_value.h"
#include "net/serial_port.h"
#include "protocols/optoforce/daq.h"

namespace testbed::hal::serial {

enum class SerialProtocol { arduino, optoforce };

struct SerialSensorOptions {
  std::string port;
  SerialProtocol protocol = SerialProtocol::arduino;
  int baud = 115200;
  double request_rate_hz = 100.0;    // arduino
  protocols::optoforce::Config daq;  // optoforce: speed, filter, zero
  Eigen::Vector3d sensitivity_counts_per_N = Eigen::Vector3d::Ones();  // optoforce
  double axis_sign = 1.0;
  double timeout_s = 0.5;
  int max_bad_frames_in_row = 10;
  std::string frame = "plate";  // the reading's frame (ForceSensorInfo::frame)
};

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
