#include "hal/rig.h"

#include <fmt/format.h>

namespace testbed::hal {

std::vector<Device*> Rig::devices() {
  std::vector<Device*> all{arm_.get()};
  if (tool_force_) all.push_back(tool_force_.get());
  for (auto& entry : force_sensors_) all.push_back(entry.second.get());
  if (fingerprint_) all.push_back(fingerprint_.get());
  return all;
}

void Rig::set_backend_name(std::string device, std::string backend) {
  for (auto& [d, b] : backend_names_) {
    if (d == device) {
      b = std::move(backend);
      return;
    }
  }
  backend_names_.emplace_back(std::move(device), std::move(backend));
}

std::string Rig::describe(const Device& device) const {
  for (const auto& [d, b] : backend_names_) {
    if (d == device.name()) return fmt::format("{} ({})", device.name(), b);
  }
  return device.name();
}

Result Rig::start() {
  std::vector<Device*> configured_here, activated_here;
  const auto undo = [&] {
    for (auto it = activated_here.rbegin(); it != activated_here.rend(); ++it) (*it)->deactivate();
    for (auto it = configured_here.rbegin(); it != configured_here.rend(); ++it) (*it)->cleanup();
  };
  for (Device* d : devices()) {
    if (d->state() != LifecycleState::unconfigured) continue;  // started already (teaching)
    if (Result r = d->configure(); !r) {
      undo();
      return Result::error(r.kind,
                           fmt::format("{}: configure failed: {}", describe(*d), r.message));
    }
    configured_here.push_back(d);
  }
  for (Device* d : devices()) {
    if (d->state() == LifecycleState::active) continue;
    if (Result r = d->activate(); !r) {
      undo();
      return Result::error(r.kind, fmt::format("{}: activate failed: {}", describe(*d), r.message));
    }
    activated_here.push_back(d);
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
      // A recording that has ended holds nothing: there is no hold to confirm.
      if (Result r = clock_->wait_for_tick();
          !r && r.kind != ErrorKind::end_of_recording && first_error) {
        first_error =
            Result::error(r.kind, fmt::format("the hold command was not confirmed: {}", r.message));
      }
    }
  }
  for (Device* d : devices()) {
    if (Result r = d->deactivate(); !r && first_error) first_error = r;
  }
  return first_error;
}

}  // namespace testbed::hal
