#include "app/virtual_sensor_command.h"

#include <fmt/format.h>

#include <cstdio>

#include "app/run_command.h"
#include "app/stop_on_signal.h"
#include "net/serial_port.h"
#include "virtual/sensor/virtual_sensor.h"

namespace testbed::app {

int virtual_sensor_command(const VirtualSensorRequest& request) {
  virtual_sensor::VirtualSensorOptions o;
  try {
    if (request.protocol != "arduino" && request.protocol != "optoforce") {
      throw std::invalid_argument(
          fmt::format("--protocol {}: arduino or optoforce", request.protocol));
    }
    if (request.baud != 0 && !net::is_standard_baud(request.baud)) {
      throw std::invalid_argument(fmt::format("--baud {}: not a standard speed", request.baud));
    }
    if (request.sensitivity_counts_per_N.size() != 3 ||
        !(request.sensitivity_counts_per_N[2] > 0.0)) {
      throw std::invalid_argument("--sensitivity: three positive counts per newton (x y z)");
    }
    o.protocol = request.protocol;
    o.baud = request.baud;
    if (!request.force_from.empty()) {
      std::string file = request.force_from, column;
      if (const auto colon = file.rfind(':'); colon != std::string::npos) {
        column = file.substr(colon + 1);
        file = file.substr(0, colon);
      }
      o.profile = virtual_sensor::ForceProfile::from_csv(file, column);
    } else {
      o.profile = virtual_sensor::ForceProfile::constant(request.constant_N);
    }
    o.noise_sd_N = request.noise_sd_N;
    for (const std::string& f : request.faults) o.faults.push_back(virtual_sensor::parse_fault(f));
    o.sensitivity_counts_per_N = {request.sensitivity_counts_per_N[0],
                                  request.sensitivity_counts_per_N[1],
                                  request.sensitivity_counts_per_N[2]};
    o.duration_s = request.duration_s;
    o.seed = request.seed;
  } catch (const std::exception& e) {
    fmt::print(stderr, "testbed virtual sensor: {}\n", e.what());
    return kExitBadInput;
  }
  try {
    virtual_sensor::VirtualSensor sensor(std::move(o));
    // The first line is the port, for scripts and tests to read.
    fmt::print("serial {}\n", sensor.port());
    std::fflush(stdout);
    int code = 0;
    {
      const StopOnSignal signals;
      code = sensor.serve(signals.stop());  // the sensor keeps its own --duration
    }
    fmt::print("answered {} requests/frames\n", sensor.answers());
    return code;
  } catch (const std::exception& e) {
    fmt::print(stderr, "testbed virtual sensor: {}\n", e.what());
    return kExitHardwareFault;
  }
}

}  // namespace testbed::app
