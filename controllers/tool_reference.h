#pragma once
// Desired tool motion at one instant, in the robot base frame.
#include <Eigen/Geometry>

namespace testbed::controllers {

struct ToolReference {
  Eigen::Isometry3d X_base_tool = Eigen::Isometry3d::Identity();
  // Spatial velocity of the tool frame's origin in the base frame: [v (m/s); w (rad/s)].
  Eigen::Matrix<double, 6, 1> V_base_tool = Eigen::Matrix<double, 6, 1>::Zero();
};

}  // namespace testbed::controllers
