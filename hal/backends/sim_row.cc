#include <fmt/format.h>

#include "hal/backends/rows.h"

namespace testbed::hal::backends {

Backend sim_row() {
  Backend b;
  b.name = sim::SimConfig::kName;
  b.summary =
      "MuJoCo: the cell's model stepped in lockstep with the loop (deterministic); arm, tool "
      "force and the cell's plate and wrist sensors, the bench's fingerprint sensors (a "
      "synthetic finger through the probe's contact). Configured by world: (sim only).";
  b.simulated_world = true;
  // A simulated sensor measures the simulated arm's contact: without the sim arm it would
  // measure nothing real.
  b.check = [](const DeviceUse& use) {
    const Backend& arm = backend_of(use.devices.arm);
    if (use.device == "arm" || arm.simulated_world) return;
    // Whatever the arm, only a capture tool serves fingerprint sensors off the simulation.
    const std::string hint = use.device == "fingerprint"
                                 ? std::string(" (command: the vendor's capture tool)")
                             : arm.sensor_hint ? arm.sensor_hint(use.device)
                                               : std::string();
    throw BackendConfigError(
        use.key("backend"),
        fmt::format("a simulated {} needs the simulated arm (devices.arm.backend is '{}'): give "
                    "this device a backend of its own{}",
                    use.device, arm.name, hint));
  };
  b.make_arm = [](const DeviceUse& use) {
    BuiltArm built;
    built.sim = std::make_shared<sim::SimBackend>(use.cell.sim_spec);
    built.clock = built.sim->clock();
    built.arm = built.sim->arm();
    return built;
  };
  b.make_force_sensor = [](const DeviceUse& use, const BuiltArm& arm) {
    return arm.sim->force_sensor(use.device);
  };
  b.make_fingerprint_sensor = [](const DeviceUse&, const BuiltArm& arm) {
    return arm.sim->fingerprint();
  };
  return b;
}

}  // namespace testbed::hal::backends
