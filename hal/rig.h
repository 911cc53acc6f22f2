#pragma once
// The devices of one run and the clock that paces them. Built by a backend factory from the
// scenario; tasks see only this.
#include <memory>
#include <vector>

#include "hal/arm.h"
#include "hal/clock.h"
#include "hal/force_sensor.h"

namespace testbed::hal {

class Rig {
 public:
  Rig(std::shared_ptr<Clock> clock, std::shared_ptr<Arm> arm,
      std::shared_ptr<ForceSensor> tool_force)
      : clock_(std::move(clock)), arm_(std::move(arm)), tool_force_(std::move(tool_force)) {}

  Clock& clock() { return *clock_; }
  Arm& arm() { return *arm_; }
  bool has_tool_force() const { return static_cast<bool>(tool_force_); }
  ForceSensor& tool_force() { return *tool_force_; }

  // configure + activate every device; on failure the devices already up are brought down.
  Result start();
  // The safe stop: the arm holds where it is (one more tick to send it), then all deactivate.
  Result stop();

 private:
  std::vector<Device*> devices();

  std::shared_ptr<Clock> clock_;
  std::shared_ptr<Arm> arm_;
  std::shared_ptr<ForceSensor> tool_force_;
};

}  // namespace testbed::hal
