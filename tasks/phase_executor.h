#pragma once
// Turns one phase of a motion plan into a command per control cycle: a joint-space move, a tool
// path tracked by the scenario's pose controller, or a hold. Pure computation.
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "controllers/cartesian_path.h"
#include "controllers/joint_trajectory.h"
#include "controllers/pose_tracker.h"
#include "kinematics/robots.h"
#include "tasks/motion_plan.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

struct PhaseStep {
  Eigen::VectorXd q_cmd_rad, qd_cmd_rad_s;  // the command for one period from now
  Eigen::Isometry3d X_base_tip_ref;         // where the tip should be now (reference)
  bool pen_down = false;                    // the path segment now is drawn
  controllers::TrackerStatus status = controllers::TrackerStatus::ok;
  std::string message;                // when status != ok
  double jacobian_determinant = 0.0;  // from the tracker, on tool paths
};

class PhaseExecutor {
 public:
  PhaseExecutor(const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                controllers::PoseTracker& tracker, double joint_speed_fraction);

  // Starts a phase from the current command (a tool path starts exactly at its tool pose).
  void start(const Phase& phase, const Eigen::VectorXd& q_cmd_rad);
  double duration_s() const { return duration_s_; }
  // The step at t_phase (time since the phase started) for a control period.
  PhaseStep step(double t_phase_s, double period_s);

 private:
  const kinematics::RobotSpec& robot_;
  const tool::ToolModel& tool_;
  controllers::PoseTracker& tracker_;
  double joint_speed_fraction_;
  std::optional<controllers::JointTrajectory> joint_move_;
  std::optional<controllers::CartesianPath> path_;
  Eigen::VectorXd q_hold_rad_;
  double duration_s_ = 0.0;
};

}  // namespace testbed::tasks
