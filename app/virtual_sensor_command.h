#pragma once
// `testbed virtual sensor`: a serial force sensor on a pseudo-terminal (virtual/sensor/). Prints
// "serial /dev/pts/N" on its first line, then answers as the device until Ctrl-C or --duration.
#include <string>
#include <vector>

namespace testbed::app {

struct VirtualSensorRequest {
  std::string protocol = "arduino";  // arduino | optoforce
  int baud = 0;                      // 0: the protocol's
  std::string force_from;            // FILE.csv[:COLUMN]
  double constant_N = 0.0;
  double noise_sd_N = 0.0;
  std::vector<double> sensitivity_counts_per_N = {50.0, 50.0, 50.0};
  std::vector<std::string> faults;  // KIND@SECONDS[:DURATION]
  double duration_s = 0.0;
  unsigned seed = 1;
};

int virtual_sensor_command(const VirtualSensorRequest& request);

}  // namespace testbed::app
