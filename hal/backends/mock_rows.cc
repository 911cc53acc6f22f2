#include <fmt/format.h>

#include <cmath>

#include "hal/backends/rows.h"
#include "hal/mock/mock_backend.h"
#include "hal/mock/streaming_mock.h"
#include "hal/realtime_clock.h"

namespace testbed::hal::backends {

namespace {

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

ForceSensorInfo mock_sensor_info(std::string_view device) {
  return {device == "plate" ? "plate" : "tool0", device == "wrist" ? 3 : 1, 0.0};
}

mock::StreamFaults faults(const mock::MockRtConfig& c) {
  return {c.drop_every_n, c.delay_every_n, c.delay_s, c.silent_after_s};
}

double stream_rate_hz(const mock::MockRtConfig& c, const CellContext& cell) {
  return c.rate_hz > 0.0 ? c.rate_hz : 1.0 / cell.control_period_s;
}

}  // namespace

Backend mock_row() {
  Backend b;
  b.name = mock::MockConfig::kName;
  b.summary =
      "No physics, stepped with the loop: the arm is a perfect servo (its state is the last "
      "command one period later); a force sensor reads a constant.";
  b.make_arm = [](const DeviceUse& use) {
    const CellContext& cell = use.cell;
    auto clock = std::make_shared<mock::MockClock>(cell.control_period_s);
    auto arm = std::make_shared<mock::MockArm>("arm", cell.arm_info, cell.q_initial_rad, clock);
    if (cell.flange_pose) arm->set_tool_pose_source(cell.flange_pose);
    return BuiltArm{clock, arm, nullptr, nullptr};
  };
  b.make_force_sensor = [](const DeviceUse& use,
                           const BuiltArm& arm) -> std::shared_ptr<ForceSensor> {
    auto s = std::make_shared<mock::MockForceSensor>(use.device, mock_sensor_info(use.device),
                                                     arm.clock);
    s->set_force(vec3(use.section<mock::MockConfig>().force_N));
    return s;
  };
  return b;
}

Backend mock_rt_row() {
  Backend b;
  b.name = mock::MockRtConfig::kName;
  b.summary =
      "No physics, streaming on its own thread at its own rate, as a networked controller or "
      "sensor does: the arm paces the loop in real time; packets can be dropped, delayed or "
      "stop (fault injection, for testing the real-time loop and its watchdog).";
  b.check = [](const DeviceUse& use) {
    const double rate_hz = stream_rate_hz(use.section<mock::MockRtConfig>(), use.cell);
    if (use.device == "arm" && std::abs(rate_hz * use.cell.control_period_s - 1.0) > 1e-9) {
      throw BackendConfigError(
          use.key("mock_rt.rate_hz"),
          fmt::format("{} Hz: the arm's stream paces the loop, so it must run at the control "
                      "rate {} Hz",
                      rate_hz, 1.0 / use.cell.control_period_s));
    }
  };
  b.make_arm = [](const DeviceUse& use) {
    const CellContext& cell = use.cell;
    const auto& c = use.section<mock::MockRtConfig>();
    auto signal = std::make_shared<PacketSignal>();
    auto arm = std::make_shared<mock::StreamingMockArm>("arm", cell.arm_info, cell.q_initial_rad,
                                                        stream_rate_hz(c, cell), faults(c), signal,
                                                        cell.flange_pose);
    auto clock = std::make_shared<RealTimeClock>(
        RealTimeClockOptions{cell.control_period_s, cell.watchdog_s, "arm (mock_rt)", signal});
    return BuiltArm{clock, arm, nullptr, nullptr};
  };
  b.make_force_sensor = [](const DeviceUse& use, const BuiltArm&) -> std::shared_ptr<ForceSensor> {
    const auto& c = use.section<mock::MockRtConfig>();
    return std::make_shared<mock::StreamingMockForceSensor>(
        use.device, mock_sensor_info(use.device), vec3(c.force_N), stream_rate_hz(c, use.cell),
        faults(c));
  };
  return b;
}

}  // namespace testbed::hal::backends
