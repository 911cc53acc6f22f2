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
  reset_command("IkController", tool_, q_rad, q_cmd_rad_);
}

TrackerOutput IkController::update(const ToolReference& reference, double dt_s) {
  TrackerOutput out;
  const double tol = params_.singularity_tolerance;
  StepStart start;
  if (!begin_step("IkController", tool_, q_cmd_rad_, reference, dt_s, tol, start, out)) return out;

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
