#pragma once
// A point-to-point joint-space move with quintic time scaling, timed so that no joint exceeds
// a fraction of its speed limit. Used to go home before a task and to return after it.
#include <Eigen/Core>

namespace testbed::controllers {

struct JointSetpoint {
  Eigen::VectorXd q_rad;
  Eigen::VectorXd qd_rad_s;
};

class JointTrajectory {
 public:
  // speed_fraction in (0, 1]: the slowest-allowed joint sets the duration.
  JointTrajectory(Eigen::VectorXd q_start_rad, Eigen::VectorXd q_goal_rad,
                  const Eigen::VectorXd& max_joint_speed_rad_s, double speed_fraction);

  double duration_s() const { return duration_s_; }
  JointSetpoint at(double t_s) const;

 private:
  Eigen::VectorXd q_start_rad_, q_goal_rad_;
  double duration_s_ = 0.0;
};

}  // namespace testbed::controllers
