#pragma once
// The checks that stop a motion, run every control cycle on every backend (sim exactly as on
// hardware): joint window, commanded speed, tool force, tracking error, tool below the work
// surface. A violation names the check, the time and the values.
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "kinematics/robots.h"
#include "scenario/scenario.h"

namespace testbed::tasks {

struct SafetyViolation {
  std::string check;  // "joint_limit", "speed_limit", "tool_force", "tracking_error",
                      // "below_surface"
  double t_s = 0.0;
  std::string message;  // with the values
};

struct SafetyInputs {
  double t_s = 0.0;
  Eigen::VectorXd q_measured_rad;
  Eigen::VectorXd q_command_rad;
  Eigen::VectorXd qd_command_rad_s;
  Eigen::Vector3d p_tip_measured_base_m;   // tip at rest, from the measured flange pose
  Eigen::Vector3d p_tip_commanded_base_m;  // tip at rest, from the commanded joints
  double tool_force_N = 0.0;
  double jacobian_determinant = 1.0;  // of the arm at the measured joints
};

class SafetyMonitor {
 public:
  SafetyMonitor(const scenario::SafetyConfig& config, const kinematics::RobotSpec& robot,
                double surface_height_base_m, double tool_travel_m);
  std::optional<SafetyViolation> check(const SafetyInputs& in) const;

 private:
  scenario::SafetyConfig config_;
  kinematics::RobotSpec robot_;
  Eigen::VectorXd q_window_min_rad_, q_window_max_rad_;
  double surface_height_base_m_;
  double tool_travel_m_;
};

}  // namespace testbed::tasks
