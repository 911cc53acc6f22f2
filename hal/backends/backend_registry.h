#pragma once
// Backends by name: the scenario's `devices.<device>.backend` picks a row of this registry. A
// row checks a device's settings (its section, `devices.<device>.<backend>`, whose type lives
// in the backend's folder: hal/backends/device_settings.h) against the cell and the other
// devices, and builds the device: the arm (with the clock that paces the loop), a force sensor,
// the fingerprint sensors; a row serves the devices it has a factory for. Devices of one rig
// may use different backends (a sim arm with a serial plate sensor is hardware in the loop).
// check_devices() and assemble_rig() loop over the rows; `testbed backends` prints them with
// every key and its default.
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
#include "scenario/devices_config.h"

namespace testbed::hal::backends {

// What the cell tells the backends (the app builds it from the scenario and the model).
struct CellContext {
  std::string cell;  // "ur5_draw" | "irb120_fingerprint"
  ArmInfo arm_info;
  Eigen::VectorXd q_initial_rad;  // where a mock arm starts (the model's home keyframe)
  // The loop's period (control.rate_hz's), the one the backends are given: each derives what
  // its protocol needs from it (RTDE's frequency, EGM's sample milliseconds).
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

// One device as a row sees it, to check or to build.
struct DeviceUse {
  std::string device;                      // arm | tool_force | plate | wrist | fingerprint
  const scenario::DeviceConfig& config;    // its backend and section
  const scenario::DevicesConfig& devices;  // every device's (a sensor looks at the arm's)
  const CellContext& cell;
  // This device's section, as its backend's type.
  template <class T>
  const T& section() const {
    return config.section<T>();
  }
  // "devices.<device>.<key>", the key path of an error.
  std::string key(std::string_view k) const;
};

// What the arm's backend built: the loop's clock and the arm, and what the rig's other devices
// of the same backend share with it.
struct BuiltArm {
  std::shared_ptr<Clock> clock;
  std::shared_ptr<Arm> arm;
  std::shared_ptr<sim::SimBackend> sim;  // set by a simulated world (renderer, ground truth)
  // The backend's own connection (one UR or IRC5 session), for its sensors: a row's sensor
  // factory casts it back to its type; null for a device of another backend than the arm's.
  std::shared_ptr<void> session;
};

struct Backend {
  std::string name;  // the section type's kName
  std::string summary;
  bool simulated_world = false;  // the device is the simulation (world: and physics: apply)
  // With the arm on this backend, whether a sensor device left on the simulated world (the
  // default) is this backend's too (a UR measures its own TCP force; a recording has the
  // sensors' columns): resolve_followers(). Empty: none follows.
  std::function<bool(std::string_view device, const scenario::DeviceConfig& arm,
                     const CellContext& cell)>
      sensor_follows_arm;
  // What a sensor left on a simulated world could use instead with the arm on this backend
  // (a message's hint, " (serial: ...)"; empty: none).
  std::function<std::string(std::string_view device)> sensor_hint;
  // The backend's own checks of one device it serves (throws BackendConfigError naming the
  // key); empty: none beyond its section's ranges.
  std::function<void(const DeviceUse&)> check;
  // Factories, empty when the backend does not serve that kind of device. Called after
  // check_devices(); a sensor's after the arm's, with what the arm's built.
  std::function<BuiltArm(const DeviceUse&)> make_arm;
  std::function<std::shared_ptr<ForceSensor>(const DeviceUse&, const BuiltArm&)> make_force_sensor;
  std::function<std::shared_ptr<FingerprintSensor>(const DeviceUse&, const BuiltArm&)>
      make_fingerprint_sensor;

  bool provides_arm() const { return static_cast<bool>(make_arm); }
  bool provides_force_sensors() const { return static_cast<bool>(make_force_sensor); }
  bool provides_fingerprint() const { return static_cast<bool>(make_fingerprint_sensor); }
  // Its section's keys with their defaults, as YAML (empty: the backend has no section).
  std::string section_yaml() const;
};

const std::vector<Backend>& registry();
const Backend* find_backend(std::string_view name);
// The row of a device's backend (a DeviceConfig holds only a registered backend's settings).
const Backend& backend_of(const scenario::DeviceConfig& device);

// The rig of a scenario's devices. `sim` is set when any device is simulated (renderer,
// ground truth).
struct AssembledRig {
  std::unique_ptr<Rig> rig;
  std::shared_ptr<sim::SimBackend> sim;
};

// Devices whose backend follows the arm's (Backend::sensor_follows_arm): with the arm on `ur`, a
// tool force left on `sim` is the controller's TCP force; with the arm on `replay`, each of the
// cell's sensors whose column the recording has. The runner applies this to the scenario before
// the checks, so the resolved scenario says which backend served each device.
void resolve_followers(scenario::DevicesConfig& devices, const CellContext& cell);
// Checks the devices' backends and their sections against the cell and each other (throws
// BackendConfigError naming the key). Once per run, before assemble_rig().
void check_devices(const scenario::DevicesConfig& devices, const CellContext& cell);
// Builds the rig of devices check_devices() accepted. Throws testbed::sim::SimError when the
// model cannot be loaded.
AssembledRig assemble_rig(const scenario::DevicesConfig& devices, const CellContext& cell);

}  // namespace testbed::hal::backends
