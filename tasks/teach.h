#pragma once
// Seed 1's teach-point protocol (algorithm 2) on hardware: the arm goes into freedrive, the user
// moves the pen tip onto the start point and presses Enter, then onto the end point and presses
// Enter; freedrive ends and the arm holds. The clock keeps ticking while waiting (a real
// controller needs its packets), so the Enter key is polled, not waited for.
#include <Eigen/Core>
#include <functional>
#include <ostream>
#include <string>

#include "hal/rig.h"

namespace testbed::tasks {

struct TaughtConfigurations {
  Eigen::VectorXd start_q_rad, end_q_rad;
};

struct TeachResult {
  hal::Result result;  // not ok: why (no freedrive, lost link, timeout)
  TaughtConfigurations taught;
};

// enter_pressed: polled once per tick, true when the user pressed Enter since the last poll.
// Gives up after timeout_s of clock time per point.
TeachResult teach_two_points(hal::Rig& rig, const std::function<bool()>& enter_pressed,
                             std::ostream& prompt, double timeout_s = 600.0);

}  // namespace testbed::tasks
