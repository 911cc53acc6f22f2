#pragma once
// Serial chains in standard Denavit-Hartenberg form: forward kinematics and the geometric
// Jacobian. No MuJoCo here: this is the robots' published kinematics, used by controllers and
// pinned against the MJCF models by tests.
//
// Convention (standard DH): A_i = Rz(theta_i + offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i);
// X_base_flange = A_1 ... A_n. Joint i rotates about z_{i-1}.
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace testbed::kinematics {

struct DhJoint {
  double d_m = 0.0;
  double a_m = 0.0;
  double alpha_rad = 0.0;
  double theta_offset_rad = 0.0;
};

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

class DhChain {
 public:
  explicit DhChain(std::vector<DhJoint> joints);

  int dof() const { return static_cast<int>(joints_.size()); }

  // Pose of the flange (last DH frame) in the base frame.
  Eigen::Isometry3d flange_pose(const Eigen::VectorXd& q_rad) const;

  // Pose of a tool frame fixed to the flange: X_base_tool = X_base_flange * X_flange_tool.
  Eigen::Isometry3d tool_pose(const Eigen::VectorXd& q_rad,
                              const Eigen::Isometry3d& X_flange_tool) const;

  // Geometric Jacobian of the tool frame's origin, expressed in the base frame:
  // rows 0-2 linear velocity (m/s per rad/s), rows 3-5 angular velocity (rad/s per rad/s).
  Eigen::Matrix<double, 6, Eigen::Dynamic> tool_jacobian(
      const Eigen::VectorXd& q_rad, const Eigen::Isometry3d& X_flange_tool) const;

 private:
  // Frames 0..n in the base frame (frame 0 is the identity).
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q_rad) const;

  std::vector<DhJoint> joints_;
};

// Rotation-vector error R_des * R_cur^T as an axis-angle vector in the base frame (rad).
Eigen::Vector3d rotation_error_rad(const Eigen::Matrix3d& R_base_des,
                                   const Eigen::Matrix3d& R_base_cur);

}  // namespace testbed::kinematics
