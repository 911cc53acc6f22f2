#pragma once
// Backends by name: the scenario's `devices.<device>.backend` picks an entry of this registry,
// whose factory builds the device from its own section (`devices.<device>.<backend>: {...}`),
// read and validated only when that backend is chosen. Devices of one rig may use different
// backends (a sim arm with a streaming plate sensor; later a real arm with a serial sensor);
// the arm's backend provides the clock that paces the loop. `testbed backends` prints this
// registry with every key and its default.
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hal/rig.h"
#include "hal/sim/sim_backend.h"
#include "scenario/scenario.h"

namespace testbed::hal::backends {

// What the cell tells the backends (the app builds it from the scenario and the model).
struct CellContext {
  std::string cell;  // "ur5_draw" | "irb120_fingerprint"
  ArmInfo arm_info;
  Eigen::VectorXd q_initial_rad;  // where a mock arm starts (the model's home keyframe)
  double control_period_s = 0.008;
  double watchdog_s = 0.1;  // a pacing device silent this long: connection error
  // Forward kinematics to the flange, for arms without a model of their own (mock).
  std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose;
  sim::SimCellSpec sim_spec;               // for the sim backend
  std::vector<std::string> force_sensors;  // the cell's sensor devices: tool_force, plate, ...
  // The bench's fingerprint sensors (device `fingerprint`; empty: the cell has none), and where
  // a capture tool may write its images.
  std::vector<std::string> fingerprint_sensor_ids;
  std::string fingerprint_work_dir = "/tmp";
  std::filesystem::path scenario_dir;  // where a section's relative file paths start
};

// A device's configuration is wrong: `key` is the scenario key path at fault.
class BackendConfigError : public std::runtime_error {
 public:
  BackendConfigError(std::string key, const std::string& message)
      : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

struct Backend {
  std::string name;
  std::string summary;
  bool provides_arm = false;
  bool provides_force_sensors = false;
  bool simulated_world = false;  // the device is the simulation (world: keys apply)
  // Its section's keys with their defaults, as YAML (empty: no section).
  std::function<std::string()> section_yaml;
  bool provides_fingerprint = false;  // serves the `fingerprint` device
};

const std::vector<Backend>& registry();
const Backend* find_backend(std::string_view name);

// The rig of a scenario's devices. `sim` is set when any device is simulated (renderer,
// ground truth).
struct AssembledRig {
  std::unique_ptr<Rig> rig;
  std::shared_ptr<sim::SimBackend> sim;
};

// Devices whose backend follows another's: with the arm on `ur`, a tool force left on `sim` is
// the controller's TCP force (`ur`). The app applies this to the scenario before the checks, so
// the resolved scenario says which backend really served each device.
void resolve_followers(scenario::DevicesConfig& devices);
// Checks the devices' backends and their sections (throws BackendConfigError naming the key),
// then builds the rig. Throws testbed::sim::SimError when the model cannot be loaded.
AssembledRig assemble_rig(const scenario::DevicesConfig& devices, const CellContext& cell);
// The checks alone (validate).
void check_devices(const scenario::DevicesConfig& devices, const CellContext& cell);

}  // namespace testbed::hal::backends
