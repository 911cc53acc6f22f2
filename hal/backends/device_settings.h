#pragma once
// Every backend's section type, one alternative each: a device's settings are the chosen
// backend's (scenario::DeviceConfig). Each type lives in its backend's folder, header-only,
// with its name (kName, the value of `devices.<device>.backend` and its section's key), its
// keys, defaults and range checks in visit(). A new backend adds its type here and its row in
// backend_registry.cc. The first alternative is the default backend.
#include <variant>

#include "hal/abb/abb_config.h"
#include "hal/command/command_config.h"
#include "hal/mock/mock_config.h"
#include "hal/replay/replay_config.h"
#include "hal/serial/serial_config.h"
#include "hal/sim/sim_config.h"
#include "hal/ur/ur_config.h"

namespace testbed::hal::backends {

using DeviceSettings =
    std::variant<sim::SimConfig, mock::MockConfig, mock::MockRtConfig, ur::UrConfig, abb::AbbConfig,
                 command::CommandConfig, serial::SerialConfig, replay::ReplayBackendConfig>;

}  // namespace testbed::hal::backends
