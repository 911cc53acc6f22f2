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
  if (q_rad.size() != tool_.dof() || !q_rad.allFinite()) {
    throw std::invalid_argument("ResolvedRate: reset() needs 6 finite joint angles");
  }
  q_cmd_rad_ = q_rad;
}

TrackerOutput ResolvedRate::update(const ToolReference& reference, double dt_s) {
  check_update_args("ResolvedRate", tool_.dof(), q_cmd_rad_, reference, dt_s);
  TrackerOutput out;
  const Eigen::Isometry3d X = tool_.X_base_tool(q_cmd_rad_);
  fill_errors(reference.X_base_tool, X, out);
  const double tol = params_.singularity_tolerance;
  const kinematics::Matrix6d J_flange = tool_.body_jacobian_flange(q_cmd_rad_);
  out.jacobian_determinant = kinematics::jacobian_determinant(J_flange);
  if (std::abs(out.jacobian_determinant) < tol) {
    make_hold(q_cmd_rad_, TrackerStatus::singular,
              singular_message("", out.jacobian_determinant, tol), out);
    return out;
  }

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
