#pragma once
// The lifecycle every HAL device follows (ros2_control-style):
//
//   unconfigured --configure--> inactive --activate--> active
//        ^  <-----cleanup------    ^   <--deactivate--    |
//        |                         +------ fault <--------+ (any error while active)
//
// configure: open the link, read limits. activate: start accepting commands (an arm holds its
// current position). deactivate: stop (an arm is commanded to hold, then brakes stay as the
// backend does). cleanup: close the link (undoes configure; from inactive or fault). A failed
// configure leaves the device unconfigured with nothing open: the backend's on_configure undoes
// its own partial work, and Rig::start cleans up the devices configured before it. Commands
// are refused unless active.
#include <string>

#include "hal/result.h"

namespace testbed::hal {

enum class LifecycleState { unconfigured, inactive, active, fault };

const char* to_string(LifecycleState s);

class Device {
 public:
  explicit Device(std::string name) : name_(std::move(name)) {}
  virtual ~Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  const std::string& name() const { return name_; }
  LifecycleState state() const { return state_; }
  const std::string& last_error() const { return last_error_; }

  Result configure();
  Result activate();
  Result deactivate();
  Result cleanup();

  // Seconds since the device last heard from its hardware (a streaming backend's newest
  // packet); 0 for devices that are refreshed by the clock's tick (sim, mock). The control
  // loop's watchdog stops the run when this passes its limit.
  virtual double seconds_since_update() const { return 0.0; }

 protected:
  virtual Result on_configure() { return Result::ok(); }
  virtual Result on_activate() { return Result::ok(); }
  virtual Result on_deactivate() { return Result::ok(); }
  virtual Result on_cleanup() { return Result::ok(); }

  // Backends call this when something fails while active; returns the error for chaining.
  Result enter_fault(Result error);
  // A refusal for a command sent outside the active state.
  Result refuse_unless_active(const char* what) const;

 private:
  std::string name_;
  LifecycleState state_ = LifecycleState::unconfigured;
  std::string last_error_;
};

}  // namespace testbed::hal
