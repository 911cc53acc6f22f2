#include "app/backends_command.h"

#include <fmt/format.h>

#include <sstream>
#include <string>

#include "hal/backends/backend_registry.h"

namespace testbed::app {

int backends_command() {
  fmt::print(
      "Backends for devices.<device>.backend (devices: arm, tool_force; in the IRB120 cell also "
      "plate, wrist, fingerprint).\nThe arm's backend paces the loop; devices may mix backends, "
      "except that "
      "a simulated sensor needs the simulated arm.\n");
  for (const auto& b : testbed::hal::backends::registry()) {
    fmt::print("\n{}\n  {}\n", b.name, b.summary);
    std::string devices;
    if (b.provides_arm()) devices += "arm";
    for (const auto& [provides, kind] :
         {std::pair{b.provides_force_sensors(), "force sensors"},
          std::pair{b.provides_fingerprint(), "fingerprint sensors"}}) {
      if (provides) devices += devices.empty() ? kind : std::string(", ") + kind;
    }
    fmt::print("  devices: {}\n", devices);
    const std::string section = b.section_yaml();
    if (section.empty()) {
      fmt::print("  section: none{}\n",
                 b.simulated_world ? " (configured by world: and physics:)" : "");
      continue;
    }
    fmt::print("  section devices.<device>.{}: (defaults)\n", b.name);
    std::istringstream lines(section);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty()) fmt::print("    {}\n", line);
    }
  }
  return 0;
}

}  // namespace testbed::app
