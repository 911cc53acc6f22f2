#pragma once
// A scenario's sensor section as the sensor model's parameters (update rate left to the user:
// the sim backend, or the linear-plant run at the control rate).
#include "scenario/scenario.h"
#include "sensing/sensor_model.h"

namespace testbed::tasks {

sensing::SensorModelParams sensor_model_params(const scenario::SensorModelConfig& config);

}  // namespace testbed::tasks
