#pragma once
// Closed-form forward kinematics and geometric Jacobian of the UR5 (ur5_chain(): UR's standard
// DH), unrolled by hand for speed: one sincos per joint, fixed-size Eigen, no heap, no loop over
// a joint table. DhChain and PoeChain stay the reference implementations; the tests pin these
// functions to them to 1e-12 over random joints, which also pins the constants below to the
// table in robots.cc.
#include <Eigen/Geometry>

#include "kinematics/dh_chain.h"

namespace testbed::kinematics {

// UR's DH lengths (m), the same numbers as ur5_chain(); alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
struct Ur5Dh {
  static constexpr double kD1_m = 0.089159, kA2_m = -0.425, kA3_m = -0.39225;
  static constexpr double kD4_m = 0.10915, kD5_m = 0.09465, kD6_m = 0.0823;
};

// X_base_flange(q): ur5_chain().flange_pose(q) (flange = tool0).
Eigen::Isometry3d ur5_flange_pose(const Vector6d& q_rad);

// Geometric Jacobian of the point p_flange_tool_m (fixed in the flange frame) in the base frame,
// rows [v (m/s per rad/s); w (rad/s per rad/s)]: ur5_chain().tool_jacobian(q, X_flange_tool)
// for any X_flange_tool whose translation is p_flange_tool_m (its rotation does not enter).
Matrix6d ur5_tool_jacobian(const Vector6d& q_rad,
                           const Eigen::Vector3d& p_flange_tool_m = Eigen::Vector3d::Zero());

}  // namespace testbed::kinematics
