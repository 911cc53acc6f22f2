#pragma once
// The devices of one run and the clock that paces them. Built by a backend factory from the
// scenario; tasks see only this.
#include <memory>
#include <string>
#include <string_view>
#include <utility>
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

  // Further force sensors by name ("plate": the load cell under the work piece, "wrist": a
  // sensor between flange and tool). Started and stopped with the rig.
  void add_force_sensor(std::string name, std::shared_ptr<ForceSensor> sensor) {
    force_sensors_.emplace_back(std::move(name), std::move(sensor));
  }
  ForceSensor* force_sensor(std::string_view name) {
    for (auto& [n, s] : force_sensors_) {
      if (n == name) return s.get();
    }
    return nullptr;
  }

  // configure + activate every device; on failure the devices already up are brought down.
  Result start();
  // The safe stop: the arm holds where it is (one more tick to send it), then all deactivate.
  Result stop();

 private:
  std::vector<Device*> devices();

  std::shared_ptr<Clock> clock_;
  std::shared_ptr<Arm> arm_;
  std::shared_ptr<ForceSensor> tool_force_;
  std::vector<std::pair<std::string, std::shared_ptr<ForceSensor>>> force_sensors_;
};

}  // namespace testbed::hal
