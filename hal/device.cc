#include "hal/device.h"

#include <fmt/format.h>

namespace testbed::hal {

const char* to_string(LifecycleState s) {
  switch (s) {
    case LifecycleState::unconfigured:
      return "unconfigured";
    case LifecycleState::inactive:
      return "inactive";
    case LifecycleState::active:
      return "active";
    case LifecycleState::fault:
      return "fault";
  }
  return "?";
}

Result Device::configure() {
  if (state_ != LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused,
                         fmt::format("{}: configure while {}", name_, to_string(state_)));
  }
  Result r = on_configure();
  if (r)
    state_ = LifecycleState::inactive;
  else
    last_error_ = r.message;
  return r;
}

Result Device::activate() {
  if (state_ != LifecycleState::inactive) {
    return Result::error(ErrorKind::refused,
                         fmt::format("{}: activate while {}", name_, to_string(state_)));
  }
  Result r = on_activate();
  if (r)
    state_ = LifecycleState::active;
  else
    last_error_ = r.message;
  return r;
}

Result Device::deactivate() {
  // Deactivating is always allowed from active or fault: it is how a run ends safely.
  if (state_ != LifecycleState::active && state_ != LifecycleState::fault) return Result::ok();
  Result r = on_deactivate();
  state_ = LifecycleState::inactive;
  if (!r) last_error_ = r.message;
  return r;
}

Result Device::cleanup() {
  if (state_ == LifecycleState::unconfigured) return Result::ok();
  if (state_ == LifecycleState::active) {
    if (Result r = deactivate(); !r) last_error_ = r.message;
  }
  Result r = on_cleanup();
  state_ = LifecycleState::unconfigured;
  if (!r) last_error_ = r.message;
  return r;
}

Result Device::enter_fault(Result error) {
  state_ = LifecycleState::fault;
  last_error_ = error.message;
  return error;
}

Result Device::refuse_unless_active(const char* what) const {
  if (state_ == LifecycleState::active) return Result::ok();
  return Result::error(ErrorKind::refused,
                       fmt::format("{}: {} refused while {}", name_, what, to_string(state_)));
}

}  // namespace testbed::hal
