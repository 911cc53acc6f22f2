#include <fmt/format.h>

#include "hal/abb/abb_devices.h"
#include "hal/abb/egm_sample_period.h"
#include "hal/backends/rows.h"
#include "hal/realtime_clock.h"

namespace testbed::hal::backends {

Backend abb_row() {
  Backend b;
  b.name = abb::AbbConfig::kName;
  b.summary =
      "An ABB IRC5 with an IRB120 (RobotWare 6; or `testbed virtual abb`) over Robot Web "
      "Services 1.0 (digest auth: motors on, the project's RAPID module started) and EGM in "
      "joint mode (UDP, one EgmSensor per EgmRobot at the control rate); tool_force and wrist "
      "from EGM's measuredForce (needs the Force Control option). IRB120 cell.";
  // EGM's measuredForce exists only with the Force Control option: no silent follower, the
  // user chooses.
  b.sensor_hint = [](std::string_view device) -> std::string {
    return device == "plate" ? " (serial: a load cell on this PC's serial port; or mock)"
                             : " (abb: the robot's force sensor through EGM's measuredForce, "
                               "which needs the Force Control option on the IRC5 and which "
                               "testbed virtual abb reports; serial: a sensor on this PC's "
                               "serial port; or mock)";
  };
  b.check = [](const DeviceUse& use) {
    if (use.device == "arm") {
      if (use.cell.cell != "irb120_fingerprint") {
        throw BackendConfigError("devices.arm.backend",
                                 fmt::format("the abb backend drives an ABB IRB120 over EGM; the "
                                             "{} cell's arm is not one (use ur, sim or mock)",
                                             use.cell.cell));
      }
      if (use.section<abb::AbbConfig>().host.empty()) {
        throw BackendConfigError("devices.arm.abb.host",
                                 "the abb backend needs the controller's address "
                                 "(devices.arm.abb.host: 192.168.125.1, or 127.0.0.1 for testbed "
                                 "virtual abb)");
      }
      if (!abb::egm_sample_ms(use.cell.control_period_s)) {
        throw BackendConfigError(
            "control.rate_hz",
            fmt::format("{:.6g} Hz: with the arm on abb the loop runs at EGM's sample rate, "
                        "whose period is a multiple of 4 ms (250, 125, 83.33, 62.5, 50 Hz ...)",
                        1.0 / use.cell.control_period_s));
      }
      return;
    }
    if (use.devices.arm.backend != abb::AbbConfig::kName) {
      throw BackendConfigError(use.key("backend"),
                               fmt::format("an abb {} is the ABB robot's force sensor (EGM "
                                           "measuredForce): it needs devices.arm.backend: "
                                           "abb (it is '{}')",
                                           use.device, use.devices.arm.backend));
    }
    if (use.device == "plate") {
      throw BackendConfigError(use.key("backend"),
                               "an ABB controller has no plate sensor: give the plate a "
                               "sensor of its own (serial, mock)");
    }
  };
  b.make_arm = [](const DeviceUse& use) {
    const CellContext& cell = use.cell;
    const abb::AbbOptions options{use.section<abb::AbbConfig>(), cell.control_period_s,
                                  cell.flange_pose};
    auto signal = std::make_shared<PacketSignal>();
    auto connection = std::make_shared<abb::AbbConnection>("arm", options, signal);
    auto arm = std::make_shared<abb::AbbArm>("arm", cell.arm_info, connection);
    auto clock = std::make_shared<RealTimeClock>(RealTimeClockOptions{
        cell.control_period_s, cell.watchdog_s,
        fmt::format("arm (abb {}, EGM on UDP {})", options.host, options.egm_port), signal});
    return BuiltArm{clock, arm, nullptr, connection};
  };
  b.make_force_sensor = [](const DeviceUse& use,
                           const BuiltArm& arm) -> std::shared_ptr<ForceSensor> {
    return std::make_shared<abb::AbbForceSensor>(
        use.device, std::static_pointer_cast<abb::AbbConnection>(arm.session));
  };
  return b;
}

}  // namespace testbed::hal::backends
