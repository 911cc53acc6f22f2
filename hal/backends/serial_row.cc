#include <fmt/format.h>

#include "hal/backends/rows.h"
#include "hal/serial/serial_force_sensor.h"
#include "net/serial_port.h"

namespace testbed::hal::backends {

namespace {

namespace optoforce = protocols::optoforce;

// The section against what the port and the protocol accept (devices.<device>.serial.<key>).
void check_serial(const DeviceUse& use) {
  const auto& c = use.section<serial::SerialConfig>();
  const auto key = [&](const char* k) { return use.key(fmt::format("serial.{}", k)); };
  if (c.port.empty()) {
    throw BackendConfigError(key("port"),
                             "the serial backend needs the sensor's port (/dev/ttyACM0"
                             ", or the path testbed virtual sensor prints)");
  }
  if (!net::is_standard_baud(serial::baud_of(c))) {
    throw BackendConfigError(
        key("baud"), fmt::format("{} baud is not a standard speed (115200, 1000000, ...)", c.baud));
  }
  if (c.axis_sign != 1.0 && c.axis_sign != -1.0) {
    throw BackendConfigError(key("axis_sign"), fmt::format("{}: +1 or -1", c.axis_sign));
  }
  if (serial::protocol_of(c) != serial::SerialProtocol::optoforce) return;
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

}  // namespace

Backend serial_row() {
  Backend b;
  b.name = serial::SerialConfig::kName;
  b.summary =
      "Force sensors on a serial port (tool_force, plate, wrist; with any arm: a sim arm with a "
      "serial plate sensor is hardware in the loop): seed 2's Arduino strain gauge (protocol "
      "arduino, 't' polled, one axis) or an OptoForce/OnRobot OMD DAQ (optoforce, 3 axes); or "
      "`testbed virtual sensor`'s pty.";
  b.check = check_serial;
  b.make_force_sensor = [](const DeviceUse& use, const BuiltArm&) -> std::shared_ptr<ForceSensor> {
    return std::make_shared<serial::SerialForceSensor>(
        use.device, serial::SerialSensorOptions{use.section<serial::SerialConfig>(),
                                                use.device == "plate" ? "plate" : "tool0"});
  };
  return b;
}

}  // namespace testbed::hal::backends
