#include "kinematics/irb120_fast.h"

#include "kinematics/dh_unrolled.h"

namespace testbed::kinematics {
namespace {

using dh_unrolled::Link;
using G = Irb120Dh;
// alpha = (-pi/2, 0, -pi/2, pi/2, -pi/2, 0); joint 2's theta = q2 - pi/2.
using Irb120Links =
    dh_unrolled::Chain<Link<-1, 0.0, G::kD1_m>, Link<0, G::kA2_m, 0.0, -1>, Link<-1, G::kA3_m, 0.0>,
                       Link<1, 0.0, G::kD4_m>, Link<-1, 0.0, 0.0>, Link<0, 0.0, G::kD6_m>>;

}  // namespace

Eigen::Isometry3d irb120_flange_pose(const Vector6d& q_rad) {
  return Irb120Links::flange_pose(q_rad);
}

Matrix6d irb120_tool_jacobian(const Vector6d& q_rad, const Eigen::Vector3d& p_flange_tool_m) {
  return Irb120Links::tool_jacobian(q_rad, p_flange_tool_m);
}

}  // namespace testbed::kinematics
