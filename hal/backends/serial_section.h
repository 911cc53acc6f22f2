#pragma once
// The scenario's `devices.<device>.serial` section, checked and turned into the sensor's options.
#include <string>

#include "hal/serial/serial_force_sensor.h"
#include "scenario/scenario.h"

namespace testbed::hal::backends {

// Throws backends::BackendConfigError naming the key (devices.<device>.serial.<key>) and value.
void check_serial_config(const scenario::SerialBackendConfig& c, const std::string& device);
serial::SerialSensorOptions serial_options(const scenario::SerialBackendConfig& c,
                                           const std::string& frame);

}  // namespace testbed::hal::backends
