#pragma once
// The HAL owns time. One control cycle is: clock.wait_for_tick() (blocks until the next tick:
// in sim it advances the physics by one control period; on hardware it waits for the robot
// controller's next packet), read the devices, compute, write the commands. The same loop runs
// unchanged on every backend.
#include "hal/result.h"

namespace testbed::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Result wait_for_tick() = 0;
  virtual double time_s() const = 0;    // time of the latest tick
  virtual double period_s() const = 0;  // control period
};

}  // namespace testbed::hal
