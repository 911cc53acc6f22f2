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
  if (q_rad.size() != tool_.dof() || !q_rad.allFinite()) {
    throw std::invalid_argument("JacobianTranspose: reset() needs 6 finite joint angles");
  }
  q_cmd_rad_ = q_rad;
}

TrackerOutput JacobianTranspose::update(const ToolReference& reference, double dt_s) {
  check_update_args("JacobianTranspose", tool_.dof(), q_cmd_rad_, reference, dt_s);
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
