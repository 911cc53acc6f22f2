#pragma once
// `testbed virtual sensor`: a pseudo-terminal that answers as a serial force sensor does.
//   arduino:   each 't' is answered with one line, the force in newtons with 5 decimals.
//   optoforce: nothing until a valid configuration frame; then 16-byte data frames at the
//              configured rate (counts = force x sensitivity, z only), zeroed when asked.
// A host at another speed than the device's (the pty carries the speed the host set) is not
// understood: the device stays silent, as a UART at the wrong baud rate reads only framing
// errors. Faults at times from the host's first request or configuration: garbage (malformed
// lines or random bytes), silent (no answers), unplug (the pty closed).
#include <array>
#include <atomic>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "net/pty.h"
#include "protocols/optoforce/daq.h"
#include "virtual/sensor/force_profile.h"

namespace testbed::virtual_sensor {

struct SensorFault {
  enum class Kind { garbage, silent, unplug };
  Kind kind = Kind::silent;
  double at_s = 0.0;
  double for_s = 0.0;  // 0: until the end
};
// KIND@SECONDS[:DURATION]: garbage@2, silent@1.5:0.5, unplug@3. Throws std::invalid_argument
// naming the text at fault (virtual/fault_spec.h, as the other virtual peers' faults).
SensorFault parse_fault(const std::string& text);

struct VirtualSensorOptions {
  std::string protocol = "arduino";  // arduino | optoforce
  int baud = 0;                      // 0: the protocol's
  ForceProfile profile = ForceProfile::constant(0.0);
  double noise_sd_N = 0.0;
  std::vector<SensorFault> faults;
  std::array<double, 3> sensitivity_counts_per_N = {50.0, 50.0, 50.0};  // optoforce
  double duration_s = 0.0;                                              // 0: until stopped
  unsigned seed = 1;
};

class VirtualSensor {
 public:
  // Opens the pty (throws net::NetError).
  explicit VirtualSensor(VirtualSensorOptions options);
  const std::string& port() const { return pty_.slave_path(); }
  // Answers until `stop`, the duration or an unplug; returns 0.
  int serve(const std::atomic<bool>& stop);

  long answers() const { return answers_; }

 private:
  double force_at(double t_s);
  bool fault_active(SensorFault::Kind kind, double t_s) const;
  void handle_arduino(const std::uint8_t* data, std::size_t n, double t_s);
  void handle_optoforce_bytes(const std::uint8_t* data, std::size_t n, double t_s);
  void send_data_frame(double t_s);
  void send_garbage(std::size_t n);
  bool host_speed_matches() const;

  VirtualSensorOptions options_;
  int baud_;
  net::Pty pty_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  protocols::optoforce::FrameScanner config_frames_;
  bool streaming_ = false;
  double frame_period_s_ = 0.0;
  double zero_offset_N_ = 0.0;
  std::uint16_t sample_counter_ = 0;
  long answers_ = 0;
};

}  // namespace testbed::virtual_sensor
