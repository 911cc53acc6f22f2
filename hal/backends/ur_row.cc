#include <fmt/format.h>

#include "hal/backends/rows.h"
#include "hal/realtime_clock.h"
#include "hal/ur/ur_devices.h"

namespace testbed::hal::backends {

Backend ur_row() {
  Backend b;
  b.name = ur::UrConfig::kName;
  b.summary =
      "A Universal Robots controller (CB3 or e-Series; or `testbed virtual ur`) over RTDE at "
      "the control rate, its dashboard and the script port: servoj streamed through the "
      "project's control program, the tool force from the controller's TCP force. UR5 cell.";
  // A UR controller measures the force on its own TCP: with the arm on `ur`, a tool force left
  // on the simulation is the controller's, so switching the arm is enough.
  b.sensor_follows_arm = [](std::string_view device, const scenario::DeviceConfig&,
                            const CellContext&) { return device == "tool_force"; };
  b.check = [](const DeviceUse& use) {
    if (use.device == "arm") {
      if (use.cell.cell != "ur5_draw") {
        throw BackendConfigError("devices.arm.backend",
                                 fmt::format("the ur backend drives a Universal Robots arm; the "
                                             "{} cell's arm is not one (use abb, sim or mock)",
                                             use.cell.cell));
      }
      if (use.section<ur::UrConfig>().host.empty()) {
        throw BackendConfigError("devices.arm.ur.host",
                                 "the ur backend needs the robot's address (devices.arm.ur.host: "
                                 "192.168.1.10, or 127.0.0.1 for testbed virtual ur)");
      }
      return;
    }
    if (use.devices.arm.backend != ur::UrConfig::kName) {
      throw BackendConfigError(use.key("backend"),
                               fmt::format("a ur {} is the UR arm's TCP force: it needs "
                                           "devices.arm.backend: ur (it is '{}')",
                                           use.device, use.devices.arm.backend));
    }
    if (use.device != "tool_force") {
      throw BackendConfigError(use.key("backend"),
                               fmt::format("a UR controller has no {} sensor", use.device));
    }
  };
  b.make_arm = [](const DeviceUse& use) {
    const CellContext& cell = use.cell;
    const ur::UrOptions options{use.section<ur::UrConfig>(), cell.control_period_s};
    auto signal = std::make_shared<PacketSignal>();
    auto connection = std::make_shared<ur::UrConnection>("arm", options, signal);
    auto arm = std::make_shared<ur::UrArm>("arm", cell.arm_info, connection);
    auto clock = std::make_shared<RealTimeClock>(RealTimeClockOptions{
        cell.control_period_s, cell.watchdog_s,
        fmt::format("arm (ur {}:{})", options.host, options.rtde_port), signal});
    return BuiltArm{clock, arm, nullptr, connection};
  };
  b.make_force_sensor = [](const DeviceUse& use,
                           const BuiltArm& arm) -> std::shared_ptr<ForceSensor> {
    return std::make_shared<ur::UrToolForce>(
        use.device, std::static_pointer_cast<ur::UrConnection>(arm.session));
  };
  return b;
}

}  // namespace testbed::hal::backends
