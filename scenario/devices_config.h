#pragma once
// The scenario's `devices:` section: which backend serves each device of the rig, and that
// backend's own settings. The settings' types live beside their backends (hal/<backend>/
// <backend>_config.h, listed in hal/backends/device_settings.h); `testbed backends` lists them
// with their keys.
#include <stdexcept>
#include <string>
#include <string_view>

#include "hal/backends/device_settings.h"
#include "scenario/choice.h"

namespace testbed::scenario {

// One device of the rig and the backend that serves it: `devices.<name>.backend` picks the
// backend, and only that backend's section (`devices.<name>.<backend>: {...}`) is read; a
// section of another backend is an error naming both keys.
struct DeviceConfig {
  std::string backend = "sim";
  // The chosen backend's section; backend and settings change together (choose()).
  hal::backends::DeviceSettings settings;

  // Chooses a backend, with its section's defaults unless it is the chosen one already. False
  // (nothing changed) when there is no backend of that name.
  bool choose(std::string_view name) {
    if (!Choices<hal::backends::DeviceSettings>::select(settings, name)) return false;
    backend = std::string(name);
    return true;
  }
  // The chosen backend's section, as its type (std::logic_error if the type is another's).
  template <class T>
  const T& section() const {
    if (const T* s = std::get_if<T>(&settings)) return *s;
    throw std::logic_error("device settings of backend '" + backend + "' read as '" + T::kName +
                           "'");
  }
  template <class V>
  void visit(V& v) {
    v.choice("backend", backend, settings);
  }
};

// Devices may use different backends: a real arm with the sim's sensors is refused (the sim's
// sensors measure the sim's arm), a sim arm with a real sensor is hardware in the loop.
struct DevicesConfig {
  DeviceConfig arm;
  DeviceConfig tool_force;   // pen (UR5 cell) or probe (IRB120 cell) contact force
  DeviceConfig plate;        // IRB120 cell: the load cell under the sensor plate
  DeviceConfig wrist;        // IRB120 cell: the sensor between flange and probe
  DeviceConfig fingerprint;  // IRB120 cell: the fingerprint sensors under test (sim | command)
  // The device named `name` (one of the five above; throws std::out_of_range otherwise).
  DeviceConfig& device(std::string_view name) {
    if (name == "arm") return arm;
    if (name == "tool_force") return tool_force;
    if (name == "plate") return plate;
    if (name == "wrist") return wrist;
    if (name == "fingerprint") return fingerprint;
    throw std::out_of_range("no device '" + std::string(name) + "'");
  }
  const DeviceConfig& device(std::string_view name) const {
    return const_cast<DevicesConfig*>(this)->device(name);
  }
  template <class V>
  void visit(V& v) {
    v.field("arm", arm);
    v.field("tool_force", tool_force);
    v.field("plate", plate);
    v.field("wrist", wrist);
    v.field("fingerprint", fingerprint);
  }
};

}  // namespace testbed::scenario
