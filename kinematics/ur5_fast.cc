#include "kinematics/ur5_fast.h"

#include "kinematics/dh_unrolled.h"

namespace testbed::kinematics {
namespace {

using dh_unrolled::Link;
using G = Ur5Dh;
// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), no theta offsets.
using Ur5Links =
    dh_unrolled::Chain<Link<1, 0.0, G::kD1_m>, Link<0, G::kA2_m, 0.0>, Link<0, G::kA3_m, 0.0>,
                       Link<1, 0.0, G::kD4_m>, Link<-1, 0.0, G::kD5_m>, Link<0, 0.0, G::kD6_m>>;

}  // namespace

Eigen::Isometry3d ur5_flange_pose(const Vector6d& q_rad) { return Ur5Links::flange_pose(q_rad); }

Matrix6d ur5_tool_jacobian(const Vector6d& q_rad, const Eigen::Vector3d& p_flange_tool_m) {
  return Ur5Links::tool_jacobian(q_rad, p_flange_tool_m);
}

}  // namespace testbed::kinematics
