#include "tasks/phase_executor.h"

namespace testbed::tasks {

PhaseExecutor::PhaseExecutor(const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                             controllers::PoseTracker& tracker, double joint_speed_fraction)
    : robot_(robot), tool_(tool), tracker_(tracker), joint_speed_fraction_(joint_speed_fraction) {}

void PhaseExecutor::start(const Phase& phase, const Eigen::VectorXd& q_cmd_rad) {
  joint_move_.reset();
  path_.reset();
  q_hold_rad_ = q_cmd_rad;
  duration_s_ = phase.hold_s;
  if (phase.kind == Phase::Kind::joint_move) {
    joint_move_.emplace(q_cmd_rad, phase.q_goal_rad, robot_.max_joint_speed_rad_s,
                        joint_speed_fraction_);
    duration_s_ = joint_move_->duration_s();
  } else if (phase.kind == Phase::Kind::tool_path) {
    std::vector<controllers::PathWaypoint> wp = phase.waypoints;
    wp.front().X_base_tool = robot_.chain.tool_pose(q_cmd_rad, tool_.X_tool0_tip);
    path_.emplace(std::move(wp), phase.path_limits);
    tracker_.reset(q_cmd_rad);
    duration_s_ = path_->duration_s();
  }
}

PhaseStep PhaseExecutor::step(double t_phase_s, double period_s) {
  PhaseStep s;
  if (joint_move_) {
    // The trajectory is sampled one period ahead: the command is the target for then.
    const auto next = joint_move_->at(t_phase_s + period_s);
    s.q_cmd_rad = next.q_rad;
    s.qd_cmd_rad_s = next.qd_rad_s;
    s.X_base_tip_ref = robot_.chain.tool_pose(joint_move_->at(t_phase_s).q_rad, tool_.X_tool0_tip);
  } else if (path_) {
    // The tracker's state is the command for now: it takes the reference for now and
    // integrates it to the command for one period later.
    const controllers::ToolReference ref = path_->at(t_phase_s);
    const int seg = path_->segment_at(t_phase_s);
    s.pen_down = seg >= 0 && path_->waypoints()[static_cast<size_t>(seg) + 1].pen_down;
    const controllers::TrackerOutput out = tracker_.update(ref, period_s);
    s.q_cmd_rad = out.q_cmd_rad;
    s.qd_cmd_rad_s = out.qd_cmd_rad_s;
    s.X_base_tip_ref = ref.X_base_tool;
    s.status = out.status;
    s.message = out.message;
    s.jacobian_determinant = out.jacobian_determinant;
  } else {
    s.q_cmd_rad = q_hold_rad_;
    s.qd_cmd_rad_s = Eigen::VectorXd::Zero(q_hold_rad_.size());
    s.X_base_tip_ref = robot_.chain.tool_pose(q_hold_rad_, tool_.X_tool0_tip);
  }
  return s;
}

}  // namespace testbed::tasks
