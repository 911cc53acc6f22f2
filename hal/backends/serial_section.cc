#include "hal/backends/serial_section.h"

#include <fmt/format.h>

#include "hal/backends/backend_registry.h"
#include "net/serial_port.h"
#include "protocols/arduino/force_line.h"

namespace testbed::hal::backends {

namespace optoforce = protocols::optoforce;

namespace {

int baud_of(const scenario::SerialBackendConfig& c) {
  if (c.baud > 0) return c.baud;
  return c.protocol == "optoforce" ? optoforce::kDefaultBaud : protocols::arduino::kDefaultBaud;
}

}  // namespace

void check_serial_config(const scenario::SerialBackendConfig& c, const std::string& device) {
  const auto key = [&](const char* k) { return fmt::format("devices.{}.serial.{}", device, k); };
  if (c.port.empty()) {
    throw BackendConfigError(key("port"),
                             "the serial backend needs the sensor's port (/dev/ttyACM0"
                             ", or the path testbed virtual sensor prints)");
  }
  if (!net::is_standard_baud(baud_of(c))) {
    throw BackendConfigError(
        key("baud"), fmt::format("{} baud is not a standard speed (115200, 1000000, ...)", c.baud));
  }
  if (c.axis_sign != 1.0 && c.axis_sign != -1.0) {
    throw BackendConfigError(key("axis_sign"), fmt::format("{}: +1 or -1", c.axis_sign));
  }
  if (c.protocol != "optoforce") return;
  if (!optoforce::speed_for_rate_hz(c.rate_hz)) {
    throw BackendConfigError(key("rate_hz"), fmt::format("{} Hz: the DAQ runs at 1000, 333, 100, "
                                                         "30 or 10 Hz",
                                                         c.rate_hz));
  }
  if (!optoforce::filter_for_cutoff_hz(c.filter_hz)) {
    throw BackendConfigError(key("filter_hz"), fmt::format("{} Hz: the DAQ's filters are 0 (none), "
                                                           "500, 150, 50, 15, 5 and 1.5 Hz",
                                                           c.filter_hz));
  }
  if (c.sensitivity_counts_per_N.size() != 3) {
    throw BackendConfigError(key("sensitivity_counts_per_N"),
                             "the optoforce protocol needs the sensor's counts per newton for x, "
                             "y and z (its calibration sheet), e.g. [66.7, 66.7, 6.0]");
  }
  for (double v : c.sensitivity_counts_per_N) {
    if (!(v > 0.0)) {
      throw BackendConfigError(key("sensitivity_counts_per_N"),
                               fmt::format("{}: counts per newton must be positive", v));
    }
  }
}

serial::SerialSensorOptions serial_options(const scenario::SerialBackendConfig& c,
                                           const std::string& frame) {
  serial::SerialSensorOptions o;
  o.port = c.port;
  o.protocol = c.protocol == "optoforce" ? serial::SerialProtocol::optoforce
                                         : serial::SerialProtocol::arduino;
  o.baud = baud_of(c);
  o.request_rate_hz = c.request_rate_hz;
  if (o.protocol == serial::SerialProtocol::optoforce) {
    o.daq.speed = optoforce::speed_for_rate_hz(c.rate_hz).value_or(optoforce::Speed::hz1000);
    o.daq.filter = optoforce::filter_for_cutoff_hz(c.filter_hz).value_or(optoforce::Filter::none);
    o.daq.zero = c.zero;
    const auto& s = c.sensitivity_counts_per_N;
    if (s.size() == 3) o.sensitivity_counts_per_N = {s[0], s[1], s[2]};
  }
  o.axis_sign = c.axis_sign;
  o.timeout_s = c.timeout_s;
  o.max_bad_frames_in_row = c.max_bad_frames_in_row;
  o.frame = frame;
  return o;
}

}  // namespace testbed::hal::backends
