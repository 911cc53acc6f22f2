#include "controllers/jacobian_transpose.h"

#include <Eigen/LU>
#include <stdexcept>

#include "kinematics/manipulability.h"

namespace testbed::controllers {

JacobianTranspose::JacobianTranspose(const Eigen::Isometry3d& X_flange_tool,
                                     JacobianTransposeParams params)
    : tool_(X_flange_tool), params_(std::move(params)) {
  check_gain("JacobianTranspose", "position_gain_1_s_m2", params_.position_gain_1_s_m2);
  check_gain("JacobianTranspose", "rotation_gain_1_s", params_.rotation_gain_1_s);
  check_common_params("JacobianTranspose", tool_.dof(), params_.singularity_tolerance,
                      params_.max_joint_speed_rad_s);
}

void JacobianTranspose::reset(const Eigen::VectorXd& q_rad) {
  reset_command("JacobianTranspose", tool_, q_rad, q_cmd_rad_);
}

TrackerOutput JacobianTranspose::update(const ToolReference& reference, double dt_s) {
  TrackerOutput out;
  const double tol = params_.singularity_tolerance;
  StepStart start;
  if (!begin_step("JacobianTranspose", tool_, q_cmd_rad_, reference, dt_s, tol, start, out))
    return out;
  const Eigen::Isometry3d& X = start.X_base_tool;
  const kinematics::Matrix6d& J_flange = start.J_flange;

  const kinematics::Vector6d xi = kinematics::body_error_twist(X, reference.X_base_tool);
  kinematics::Vector6d F;  // the virtual spring wrench K_jt xi
  F.head<3>() = params_.position_gain_1_s_m2 * xi.head<3>();
  F.tail<3>() = params_.rotation_gain_1_s * xi.tail<3>();
  const kinematics::Matrix6d J_tool = tool_.Ad_tool_flange() * J_flange;
  Eigen::VectorXd qd = J_tool.transpose() * F;
  if (params_.feed_forward) qd += J_tool.partialPivLu().solve(body_feed_forward(reference, X));
  take_step(tool_, std::move(qd), dt_s, tol, params_.max_joint_speed_rad_s, q_cmd_rad_, out);
  return out;
}

}  // namespace testbed::controllers
