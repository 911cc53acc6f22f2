// The registry's two loops over a scenario's devices: check them, then build the rig.
#include <fmt/format.h>

#include <algorithm>

#include "hal/backends/backend_registry.h"

namespace testbed::hal::backends {

namespace {

// Whether a device's backend has a factory for it.
bool serves(const Backend& backend, std::string_view device) {
  if (device == "arm") return backend.provides_arm();
  if (device == "fingerprint") return backend.provides_fingerprint();
  return backend.provides_force_sensors();
}

void check_device(const std::string& name, const scenario::DevicesConfig& devices,
                  const CellContext& cell) {
  const scenario::DeviceConfig& c = devices.device(name);
  const Backend& backend = backend_of(c);
  if (!serves(backend, name)) {
    throw BackendConfigError(fmt::format("devices.{}.backend", name),
                             fmt::format("backend '{}' cannot serve the {}", c.backend, name));
  }
  if (backend.check) backend.check(DeviceUse{name, c, devices, cell});
}

}  // namespace

void check_devices(const scenario::DevicesConfig& devices, const CellContext& cell) {
  check_device("arm", devices, cell);
  std::vector<std::string> names = cell.force_sensors;
  // A device the cell does not have must stay on the default (the simulated world, which then
  // builds nothing for it).
  for (const char* optional : {"plate", "wrist"}) {
    const bool in_cell = std::find(names.begin(), names.end(), optional) != names.end();
    if (!in_cell && !backend_of(devices.device(optional)).simulated_world) {
      throw BackendConfigError(fmt::format("devices.{}.backend", optional),
                               fmt::format("the {} cell has no {} sensor", cell.cell, optional));
    }
  }
  if (cell.fingerprint_sensor_ids.empty()) {
    if (!backend_of(devices.fingerprint).simulated_world) {
      throw BackendConfigError("devices.fingerprint.backend",
                               fmt::format("the {} cell has no fingerprint sensors", cell.cell));
    }
  } else {
    names.emplace_back("fingerprint");
  }
  for (const std::string& name : names) check_device(name, devices, cell);
}

AssembledRig assemble_rig(const scenario::DevicesConfig& devices, const CellContext& cell) {
  const BuiltArm arm =
      backend_of(devices.arm).make_arm(DeviceUse{"arm", devices.arm, devices, cell});
  // What a device's factory is given: the arm's parts, its session only for the same backend.
  const auto use_arm = [&](const scenario::DeviceConfig& c) {
    BuiltArm shared = arm;
    if (c.backend != devices.arm.backend) shared.session = nullptr;
    return shared;
  };
  const auto make_sensor = [&](const std::string& name) {
    const scenario::DeviceConfig& c = devices.device(name);
    return backend_of(c).make_force_sensor(DeviceUse{name, c, devices, cell}, use_arm(c));
  };
  std::shared_ptr<ForceSensor> tool_force;
  for (const std::string& name : cell.force_sensors) {
    if (name == "tool_force") tool_force = make_sensor(name);
  }
  AssembledRig out;
  out.sim = arm.sim;
  out.rig = std::make_unique<Rig>(arm.clock, arm.arm, tool_force);
  out.rig->set_backend_name("arm", devices.arm.backend);
  for (const std::string& name : cell.force_sensors) {
    if (name == "tool_force") {
      out.rig->set_backend_name(name, devices.tool_force.backend);
      continue;
    }
    if (auto s = make_sensor(name)) {
      out.rig->add_force_sensor(name, s);
      out.rig->set_backend_name(name, devices.device(name).backend);
    }
  }
  if (!cell.fingerprint_sensor_ids.empty()) {
    const scenario::DeviceConfig& c = devices.fingerprint;
    out.rig->set_fingerprint(backend_of(c).make_fingerprint_sensor(
        DeviceUse{"fingerprint", c, devices, cell}, use_arm(c)));
    out.rig->set_backend_name("fingerprint", c.backend);
  }
  return out;
}

}  // namespace testbed::hal::backends
