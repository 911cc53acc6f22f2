#pragma once
// The HAL owns time. One control cycle is: clock.wait_for_tick() (blocks until the next state:
// in sim it advances the physics by one control period; on hardware it waits for the robot
// controller's next packet, or a monotonic timer where no device streams), read the devices,
// compute, write the commands. The same loop (tasks/control_loop.h) runs on every backend.
//
// A clock measures what it paces: dt_s() is the time between the latest two ticks (in sim the
// period exactly, so sim runs stay bit-deterministic; on hardware the interval between packets),
// and missed_ticks() counts the periods that passed without a tick (dropped packets, a loop
// that overran its period). A clock whose source goes quiet for longer than its watchdog limit
// returns ErrorKind::connection from wait_for_tick, naming the source: it never blocks forever.
#include "hal/result.h"

namespace testbed::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Result wait_for_tick() = 0;
  virtual double time_s() const = 0;    // time of the latest tick
  virtual double period_s() const = 0;  // nominal control period
  // Time between the latest tick and the one before (the first tick: the period).
  virtual double dt_s() const { return period_s(); }
  // Periods that passed without a tick, since the clock started.
  virtual long missed_ticks() const { return 0; }
  // True when ticks come from the wall clock (hardware, packet streams): the run cannot wait
  // for disk, and a full log queue drops rows (counted) instead of blocking the loop.
  virtual bool real_time() const { return false; }
};

}  // namespace testbed::hal
