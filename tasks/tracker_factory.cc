#include "tasks/tracker_factory.h"

#include <stdexcept>

#include "controllers/differential_ik.h"
#include "controllers/ik_controller.h"
#include "controllers/jacobian_transpose.h"
#include "controllers/resolved_rate.h"

namespace testbed::tasks {

std::unique_ptr<controllers::PoseTracker> make_pose_tracker(const scenario::Scenario& s,
                                                            const kinematics::RobotSpec& robot,
                                                            const tool::ToolModel& tool) {
  const scenario::ControllerConfig& c = s.controller;
  const Eigen::VectorXd max_speed = robot.max_joint_speed_rad_s * s.safety.speed_limit_fraction;
  if (c.type == "differential_ik") {
    return std::make_unique<controllers::DifferentialIk>(
        robot.chain, tool.X_tool0_tip,
        controllers::DifferentialIkParams{c.position_gain_1_s, c.rotation_gain_1_s, c.damping_m,
                                          max_speed});
  }
  // The seed's three controllers use the UR5's closed-form kinematics.
  if (robot.name != "ur5") {
    throw std::invalid_argument("controller.type '" + c.type + "' is for the UR5 only");
  }
  const double tol = s.safety.singularity_tolerance;
  if (c.type == "ik") {
    return std::make_unique<controllers::IkController>(
        tool.X_tool0_tip, controllers::IkControllerParams{tol, max_speed});
  }
  if (c.type == "resolved_rate") {
    return std::make_unique<controllers::ResolvedRate>(
        tool.X_tool0_tip,
        controllers::ResolvedRateParams{c.position_gain_1_s, c.rotation_gain_1_s, tol, max_speed});
  }
  if (c.type == "jacobian_transpose") {
    return std::make_unique<controllers::JacobianTranspose>(
        tool.X_tool0_tip,
        controllers::JacobianTransposeParams{c.jacobian_transpose_gain, c.rotation_gain_1_s,
                                             c.jacobian_transpose_feed_forward, tol, max_speed});
  }
  throw std::invalid_argument("controller.type '" + c.type + "' is not available");
}

}  // namespace testbed::tasks
