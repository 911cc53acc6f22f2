#pragma once
// The scenario's force_controller section as a controller: presets, limits and, for LQG and MPC,
// the linear design model. Throws std::invalid_argument naming the bad value.
#include <memory>

#include "controllers/force/discrete_model.h"
#include "controllers/force/force_controller.h"
#include "scenario/scenario.h"

namespace testbed::tasks {

// The model a ForceModelConfig describes, at sample time dt_s.
controllers::force::DiscreteModel make_force_model(const scenario::ForceModelConfig& config,
                                                   double dt_s);

std::unique_ptr<controllers::force::ForceController> make_force_controller(
    const scenario::ForceControllerConfig& config, double dt_s);

}  // namespace testbed::tasks
