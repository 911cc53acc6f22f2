#pragma once
// The `replay` backend's checks and factories, called by its row of the backend registry
// (hal/backends). The arm's section names the recording; its devices (clock, arm) share it with
// the replayed sensors, which read their columns of the same file. A replayed sensor needs the
// replayed arm: the recording's clock paces the rig, and a live arm's forces are not in it.
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "hal/arm.h"
#include "hal/clock.h"
#include "hal/force_sensor.h"
#include "hal/replay/replay_config.h"

namespace testbed::hal::replay {

// What the backend needs of the cell (the registry fills it from its CellContext).
struct ReplayContext {
  ArmInfo arm_info;
  // The cell's kinematics, for a recording without the flange pose (a force task's log).
  std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose;
  double control_period_s = 0.008;
  std::filesystem::path scenario_dir;  // a relative log path is relative to the scenario file
};

// A section that cannot work: `key` is the scenario key at fault.
struct ReplayProblem {
  std::string key;
  std::string message;
};

// Checks device `device`'s section (the arm's, or a sensor's with `arm` the arm's section, null
// when the arm is not on replay), reading the recording: every column it needs there, a number
// in every row, the rows one control period apart.
std::optional<ReplayProblem> check_replay_device(std::string_view device,
                                                 const ReplayBackendConfig& config,
                                                 const ReplayBackendConfig* arm,
                                                 const ReplayContext& cell);

// Whether the arm's recording has the column `device` reads by default (its sensor can follow
// the arm onto replay); false when the recording cannot be read (the arm's check says why).
bool recording_has_column_of(std::string_view device, const ReplayBackendConfig& arm,
                             const ReplayContext& cell);

struct ReplayArmParts {
  std::shared_ptr<Clock> clock;
  std::shared_ptr<Arm> arm;
};
// The clock and the arm of a recording (read when the arm configures).
ReplayArmParts make_replay_arm(const ReplayBackendConfig& config, const ReplayContext& cell);
// A sensor reading the recording of `rig_clock` (the replayed arm's clock).
std::shared_ptr<ForceSensor> make_replay_force_sensor(const std::string& device,
                                                      const ReplayBackendConfig& config,
                                                      const std::shared_ptr<Clock>& rig_clock);

}  // namespace testbed::hal::replay
