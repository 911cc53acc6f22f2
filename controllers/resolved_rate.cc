#include "controllers/resolved_rate.h"

#include <Eigen/LU>
#include <stdexcept>

#include "kinematics/manipulability.h"

namespace testbed::controllers {

ResolvedRate::ResolvedRate(const Eigen::Isometry3d& X_flange_tool, ResolvedRateParams params)
    : tool_(X_flange_tool), params_(std::move(params)) {
  check_gain("ResolvedRate", "position_gain_1_s", params_.position_gain_1_s);
  check_gain("ResolvedRate", "rotation_gain_1_s", params_.rotation_gain_1_s);
  check_common_params("ResolvedRate", tool_.dof(), params_.singularity_tolerance,
                      params_.max_joint_speed_rad_s);
}

void ResolvedRate::reset(const Eigen::VectorXd& q_rad) {
  reset_command("ResolvedRate", tool_, q_rad, q_cmd_rad_);
}

TrackerOutput ResolvedRate::update(const ToolReference& reference, double dt_s) {
  TrackerOutput out;
  const double tol = params_.singularity_tolerance;
  StepStart start;
  if (!begin_step("ResolvedRate", tool_, q_cmd_rad_, reference, dt_s, tol, start, out)) return out;
  const Eigen::Isometry3d& X = start.X_base_tool;
  const kinematics::Matrix6d& J_flange = start.J_flange;

  const kinematics::Vector6d xi = kinematics::body_error_twist(X, reference.X_base_tool);
  kinematics::Vector6d V = body_feed_forward(reference, X);
  V.head<3>() += params_.position_gain_1_s * xi.head<3>();
  V.tail<3>() += params_.rotation_gain_1_s * xi.tail<3>();
  const kinematics::Matrix6d J_tool = tool_.Ad_tool_flange() * J_flange;
  take_step(tool_, J_tool.partialPivLu().solve(V), dt_s, tol, params_.max_joint_speed_rad_s,
            q_cmd_rad_, out);
  return out;
}

}  // namespace testbed::controllers
