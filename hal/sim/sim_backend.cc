#include "hal/sim/sim_backend.h"

#include <fmt/format.h>
#include <cmath>

#include "hal/sim/sim_devices.h"

namespace testbed::hal::sim {

using testbed::sim::SimError;

SimBackend::SimBackend(const SimCellSpec& spec)
    : world_(std::make_shared<testbed::sim::World>(spec.model_path)) {
  mjModel* m = world_->mutable_model();
  if (spec.timestep_s > 0.0) m->opt.timestep = spec.timestep_s;
  if (m->opt.integrator != mjINT_EULER) {
    // Gravity compensation between mj_step1 and mj_step2 needs the Euler integrator.
    throw SimError(fmt::format("{}: the sim backend needs integrator=\"Euler\"", world_->source()));
  }
  const double ratio = spec.control_period_s / m->opt.timestep;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6) {
    throw SimError(fmt::format("control period {} s is not a whole number of physics steps of {} s",
                               spec.control_period_s, m->opt.timestep));
  }
  if (!spec.initial_keyframe.empty() && world_->has(mjOBJ_KEY, spec.initial_keyframe)) {
    world_->reset_to_keyframe(spec.initial_keyframe);
  } else {
    world_->reset();
  }
  clock_ = std::make_shared<SimClock>(world_, spec.control_period_s, substeps_);
  arm_ = std::make_shared<SimArm>("arm", world_, spec);
  clock_->set_arm(arm_.get());
  if (!spec.tool_force_body.empty()) {
    tool_force_ = std::make_shared<SimContactForceSensor>(
        "tool_force", world_, world_->id(mjOBJ_BODY, spec.tool_force_body));
  }
}

SimBackend::~SimBackend() = default;

std::unique_ptr<Rig> SimBackend::make_rig() {
  return std::make_unique<Rig>(clock_, arm_, tool_force_);
}

void SimBackend::add_observer(std::function<void(const testbed::sim::World&)> observer) {
  clock_->add_observer(std::move(observer));
}

}  // namespace testbed::hal::sim
