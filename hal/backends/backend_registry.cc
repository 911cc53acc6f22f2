#include "hal/backends/backend_registry.h"

#include <fmt/format.h>

#include <type_traits>

#include "hal/backends/rows.h"
#include "scenario/yaml_writer.h"

namespace testbed::hal::backends {

const std::vector<Backend>& registry() {
  // One row per backend, in `testbed backends`' order; each row's file is
  // hal/backends/<backend>_row.cc, its section type is in hal/backends/device_settings.h.
  static const std::vector<Backend> backends = {
      sim_row(), mock_row(),    mock_rt_row(), ur_row(),
      abb_row(), command_row(), serial_row(),  replay_row(),
  };
  return backends;
}

const Backend* find_backend(std::string_view name) {
  for (const Backend& b : registry()) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

const Backend& backend_of(const scenario::DeviceConfig& device) {
  if (const Backend* b = find_backend(device.backend)) return *b;
  throw std::logic_error(
      fmt::format("backend '{}' has a section type (hal/backends/"
                  "device_settings.h) but no registry row",
                  device.backend));
}

std::string DeviceUse::key(std::string_view k) const {
  return fmt::format("devices.{}.{}", device, k);
}

std::string Backend::section_yaml() const {
  scenario::DeviceConfig device;
  if (!device.choose(name)) return {};
  return std::visit(
      [](const auto& section) -> std::string {
        using S = std::decay_t<decltype(section)>;
        return scenario::has_section<S>() ? scenario::to_yaml(section) : std::string();
      },
      device.settings);
}

void resolve_followers(scenario::DevicesConfig& devices, const CellContext& cell) {
  const Backend& arm = backend_of(devices.arm);
  if (!arm.sensor_follows_arm) return;
  for (const std::string& device : cell.force_sensors) {
    scenario::DeviceConfig& sensor = devices.device(device);
    if (backend_of(sensor).simulated_world && arm.sensor_follows_arm(device, devices.arm, cell)) {
      sensor.choose(arm.name);
    }
  }
}

}  // namespace testbed::hal::backends
