#include "hal/rig.h"

namespace testbed::hal {

std::vector<Device*> Rig::devices() {
  std::vector<Device*> all{arm_.get()};
  if (tool_force_) all.push_back(tool_force_.get());
  for (auto& entry : force_sensors_) all.push_back(entry.second.get());
  return all;
}

Result Rig::start() {
  for (Device* d : devices()) {
    if (d->state() == LifecycleState::unconfigured) {
      if (Result r = d->configure(); !r) return r;
    }
  }
  for (Device* d : devices()) {
    if (d->state() == LifecycleState::active) continue;  // started already (e.g. for teaching)
    if (Result r = d->activate(); !r) {
      stop();
      return r;
    }
  }
  return Result::ok();
}

Result Rig::stop() {
  Result first_error = Result::ok();
  // Hold the measured position: a zero-velocity target where the arm is now.
  if (arm_->state() == LifecycleState::active) {
    ArmState s;
    if (arm_->read(s)) {
      ArmCommand hold{s.q_rad, Eigen::VectorXd::Zero(s.q_rad.size())};
      if (Result r = arm_->write(hold); !r) first_error = r;
      if (Result r = clock_->wait_for_tick(); !r && first_error) first_error = r;
    }
  }
  for (Device* d : devices()) {
    if (Result r = d->deactivate(); !r && first_error) first_error = r;
  }
  return first_error;
}

}  // namespace testbed::hal
