#include "controllers/joint_trajectory.h"

#include <stdexcept>

#include "controllers/time_scaling.h"

namespace testbed::controllers {

JointTrajectory::JointTrajectory(Eigen::VectorXd q_start_rad, Eigen::VectorXd q_goal_rad,
                                 const Eigen::VectorXd& max_joint_speed_rad_s,
                                 double speed_fraction)
    : q_start_rad_(std::move(q_start_rad)), q_goal_rad_(std::move(q_goal_rad)) {
  if (q_start_rad_.size() != q_goal_rad_.size() ||
      max_joint_speed_rad_s.size() != q_start_rad_.size()) {
    throw std::invalid_argument("JointTrajectory: joint vectors differ in size");
  }
  if (!(speed_fraction > 0.0 && speed_fraction <= 1.0)) {
    throw std::invalid_argument("JointTrajectory: speed_fraction must be in (0, 1]");
  }
  for (Eigen::Index i = 0; i < q_start_rad_.size(); ++i) {
    const double distance = std::abs(q_goal_rad_[i] - q_start_rad_[i]);
    duration_s_ = std::max(duration_s_,
                           quintic_duration_s(distance, speed_fraction * max_joint_speed_rad_s[i]));
  }
}

JointSetpoint JointTrajectory::at(double t_s) const {
  const Scaling sc = quintic_scaling(t_s, duration_s_);
  const Eigen::VectorXd delta = q_goal_rad_ - q_start_rad_;
  return {q_start_rad_ + sc.s * delta, sc.ds_dt * delta};
}

}  // namespace testbed::controllers
