#include <fmt/format.h>

#include "hal/backends/rows.h"
#include "hal/replay/replay_backend.h"
#include "hal/replay/replay_columns.h"

namespace testbed::hal::backends {

namespace {

using replay::ReplayBackendConfig;

replay::ReplayContext replay_context(const CellContext& cell) {
  return {cell.arm_info, cell.flange_pose, cell.control_period_s, cell.scenario_dir};
}

}  // namespace

Backend replay_row() {
  Backend b;
  b.name = ReplayBackendConfig::kName;
  b.summary =
      "A recorded run's log.csv played back (a run on hardware re-analysed, re-reported or "
      "watched without the robot): the arm's joints and flange pose, the sensors' forces; "
      "commands are ignored; the run ends with the recording. As fast as the loop runs, or in "
      "real time by the recording's timestamps.";
  // A sensor left on the sim followed the arm unless the recording lacks its column.
  b.sensor_hint = [](std::string_view device) -> std::string {
    const std::string column = replay::default_force_column(device);
    return fmt::format(
        " (the recording has no {} column to replay: replay with column: naming "
        "another, or mock)",
        column.empty() ? std::string(device) + " force" : column);
  };
  // The cell's sensors left on the sim replay their recorded columns with the arm.
  b.sensor_follows_arm = [](std::string_view device, const scenario::DeviceConfig& arm,
                            const CellContext& cell) {
    return replay::recording_has_column_of(device, arm.section<ReplayBackendConfig>(),
                                           replay_context(cell));
  };
  b.check = [](const DeviceUse& use) {
    const ReplayBackendConfig* arm = use.devices.arm.backend == ReplayBackendConfig::kName
                                         ? &use.devices.arm.section<ReplayBackendConfig>()
                                         : nullptr;
    if (auto problem = replay::check_replay_device(use.device, use.section<ReplayBackendConfig>(),
                                                   arm, replay_context(use.cell))) {
      throw BackendConfigError(problem->key, problem->message);
    }
  };
  b.make_arm = [](const DeviceUse& use) {
    replay::ReplayArmParts parts =
        replay::make_replay_arm(use.section<ReplayBackendConfig>(), replay_context(use.cell));
    return BuiltArm{parts.clock, parts.arm, nullptr, nullptr};
  };
  b.make_force_sensor = [](const DeviceUse& use,
                           const BuiltArm& arm) -> std::shared_ptr<ForceSensor> {
    return replay::make_replay_force_sensor(use.device, use.section<ReplayBackendConfig>(),
                                            arm.clock);
  };
  return b;
}

}  // namespace testbed::hal::backends
