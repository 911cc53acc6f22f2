#pragma once
// Closed-form forward kinematics and geometric Jacobian of the ABB IRB120 (irb120_chain():
// standard DH with ABB's calibration zero), unrolled by hand for speed: one sincos per joint,
// fixed-size Eigen, no heap, no loop over a joint table. DhChain and PoeChain stay the reference
// implementations; the tests pin these functions to them to 1e-12 over random joints, which also
// pins the constants below to the table in robots.cc.
#include <Eigen/Geometry>

#include "kinematics/dh_chain.h"

namespace testbed::kinematics {

// The DH lengths (m) of irb120_chain(); alpha = (-pi/2, 0, -pi/2, pi/2, -pi/2, 0), and joint 2
// carries a theta offset of -pi/2 (applied as cos(q - pi/2) = sin q, sin(q - pi/2) = -cos q).
struct Irb120Dh {
  static constexpr double kD1_m = 0.290, kA2_m = 0.270, kA3_m = 0.070;
  static constexpr double kD4_m = 0.302, kD6_m = 0.072;
};

// X_base_flange(q): irb120_chain().flange_pose(q).
Eigen::Isometry3d irb120_flange_pose(const Vector6d& q_rad);

// Geometric Jacobian of the point p_flange_tool_m (fixed in the flange frame) in the base frame,
// rows [v (m/s per rad/s); w (rad/s per rad/s)]: irb120_chain().tool_jacobian(q, X_flange_tool)
// for any X_flange_tool whose translation is p_flange_tool_m.
Matrix6d irb120_tool_jacobian(const Vector6d& q_rad,
                              const Eigen::Vector3d& p_flange_tool_m = Eigen::Vector3d::Zero());

}  // namespace testbed::kinematics
