#pragma once
// Backend `serial`'s section, `devices.<device>.serial`: what the sensor
// (hal/serial/serial_force_sensor.h) is configured with, read from the scenario as is.
#include <string>
#include <vector>

#include "scenario/checks.h"

namespace testbed::hal::serial {

namespace checks = scenario::checks;

// A force sensor on a serial port (or `testbed virtual sensor`'s pty). arduino: seed 2's
// strain-gauge Arduino, polled with 't', one axis (the frame's z); optoforce: an
// OptoForce/OnRobot OMD 3-axis DAQ streaming binary frames.
struct SerialConfig {
  static constexpr const char* kName = "serial";
  std::string port;                  // /dev/ttyACM0, /dev/ttyUSB0, /dev/pts/7 (required)
  std::string protocol = "arduino";  // arduino | optoforce
  int baud = 0;                      // 0: the protocol's (arduino 115200, optoforce 1000000)
  double request_rate_hz = 100.0;    // arduino: 't' requests per second
  double rate_hz = 1000.0;           // optoforce: the DAQ's rate (1000, 333, 100, 30 or 10 Hz)
  double filter_hz = 150.0;          // optoforce: the DAQ's low-pass (0 none, 500, 150, 50, 15,
                                     // 5, 1.5 Hz)
  bool zero = true;                  // optoforce: tare the DAQ when the run starts
  // optoforce: counts per newton per axis, from the sensor's calibration sheet (required).
  std::vector<double> sensitivity_counts_per_N;
  double axis_sign = 1.0;  // +1 or -1: the sensor's z as mounted against the device frame's z
  double timeout_s = 0.5;  // no good frame for this long (or none at start) is a device fault
  int max_bad_frames_in_row = 10;  // that many bad frames in a row is a device fault
  template <class V>
  void visit(V& v) {
    v.field("port", port);
    v.field("protocol", protocol, checks::one_of({"arduino", "optoforce"}));
    v.field("baud", baud, checks::int_in_range(0, 4000000));
    v.field("request_rate_hz", request_rate_hz, checks::in_range(0.1, 2000.0));
    v.field("rate_hz", rate_hz, checks::in_range(10.0, 1000.0));
    v.field("filter_hz", filter_hz, checks::in_range(0.0, 500.0));
    v.field("zero", zero);
    v.field("sensitivity_counts_per_N", sensitivity_counts_per_N);
    v.field("axis_sign", axis_sign, checks::in_range(-1.0, 1.0));
    v.field("timeout_s", timeout_s, checks::in_range(0.01, 60.0));
    v.field("max_bad_frames_in_row", max_bad_frames_in_row, checks::int_in_range(1, 100000));
  }
};

}  // namespace testbed::hal::serial
