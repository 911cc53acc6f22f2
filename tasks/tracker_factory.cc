#include "tasks/tracker_factory.h"

#include <stdexcept>

#include "controllers/differential_ik.h"

namespace testbed::tasks {

std::unique_ptr<controllers::PoseTracker> make_pose_tracker(const scenario::Scenario& s,
                                                            const kinematics::RobotSpec& robot,
                                                            const ToolModel& tool) {
  const scenario::ControllerConfig& c = s.controller;
  const Eigen::VectorXd max_speed = robot.max_joint_speed_rad_s * s.safety.speed_limit_fraction;
  if (c.type == "differential_ik") {
    return std::make_unique<controllers::DifferentialIk>(
        robot.chain, tool.X_tool0_tip,
        controllers::DifferentialIkParams{c.position_gain_1_s, c.rotation_gain_1_s, c.damping_m,
                                          max_speed});
  }
  throw std::invalid_argument("controller.type '" + c.type + "' is not available");
}

}  // namespace testbed::tasks
