#pragma once
// One input-output record sampled at a fixed rate: u(t) is the excitation (the robot velocity
// command or the force reference in the thesis's closed-loop experiments), y(t) the measured
// force. Same length, same sample instants.
#include <Eigen/Core>

namespace testbed::sysid {

struct IoData {
  Eigen::VectorXd u;
  Eigen::VectorXd y;
  double sample_time_s = 0.02;

  int samples() const { return static_cast<int>(y.size()); }

  // Removes the means of u and y, as `detrend(z, 0)` in the thesis's script: the ARX/ARMAX
  // structures have no offset term, so a constant level would otherwise bias the fit.
  IoData without_means() const {
    IoData out = *this;
    out.u.array() -= u.mean();
    out.y.array() -= y.mean();
    return out;
  }
};

}  // namespace testbed::sysid
