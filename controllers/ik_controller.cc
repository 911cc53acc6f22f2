#include "controllers/ik_controller.h"

#include <cstdio>
#include <stdexcept>

#include "kinematics/manipulability.h"

namespace testbed::controllers {

IkController::IkController(const Eigen::Isometry3d& X_flange_tool, IkControllerParams params)
    : tool_(X_flange_tool), params_(std::move(params)) {
  check_common_params("IkController", tool_.dof(), params_.singularity_tolerance,
                      params_.max_joint_speed_rad_s);
}

void IkController::reset(const Eigen::VectorXd& q_rad) {
  if (q_rad.size() != tool_.dof() || !q_rad.allFinite()) {
    throw std::invalid_argument("IkController: reset() needs 6 finite joint angles");
  }
  q_cmd_rad_ = q_rad;
}

TrackerOutput IkController::update(const ToolReference& reference, double dt_s) {
  check_update_args("IkController", tool_.dof(), q_cmd_rad_, reference, dt_s);
  TrackerOutput out;
  fill_errors(reference.X_base_tool, tool_.X_base_tool(q_cmd_rad_), out);
  const double tol = params_.singularity_tolerance;
  out.jacobian_determinant =
      kinematics::jacobian_determinant(tool_.body_jacobian_flange(q_cmd_rad_));
  if (std::abs(out.jacobian_determinant) < tol) {
    make_hold(q_cmd_rad_, TrackerStatus::singular,
              singular_message("", out.jacobian_determinant, tol), out);
    return out;
  }

  const Eigen::Isometry3d X_base_flange_des =
      tool_.X_base_flange_for(propagate_reference(reference, dt_s));
  const kinematics::Vector6d q_cmd = q_cmd_rad_;
  const auto q_new =
      kinematics::closest_solution(ik_.solve(X_base_flange_des, q_cmd).solutions(), q_cmd);
  if (!q_new) {
    const Eigen::Vector3d p = X_base_flange_des.translation();
    char buffer[160];
    std::snprintf(buffer, sizeof(buffer),
                  "no IK solution: flange target (%.3f, %.3f, %.3f) m, %.3f m from the base", p.x(),
                  p.y(), p.z(), p.norm());
    make_hold(q_cmd_rad_, TrackerStatus::no_solution, buffer, out);
    return out;
  }

  take_step(tool_, (*q_new - q_cmd) / dt_s, dt_s, tol, params_.max_joint_speed_rad_s, q_cmd_rad_,
            out);
  return out;
}

}  // namespace testbed::controllers
