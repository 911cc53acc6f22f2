#include "kinematics/dh_chain.h"

#include <stdexcept>

namespace testbed::kinematics {

DhChain::DhChain(std::vector<DhJoint> joints) : joints_(std::move(joints)) {
  if (joints_.empty()) throw std::invalid_argument("DhChain: a chain needs at least one joint");
}

std::vector<Eigen::Isometry3d> DhChain::frames(const Eigen::VectorXd& q_rad) const {
  if (q_rad.size() != dof()) {
    throw std::invalid_argument("DhChain: joint vector has the wrong size");
  }
  std::vector<Eigen::Isometry3d> X_base_frame(joints_.size() + 1);
  X_base_frame[0].setIdentity();
  for (size_t i = 0; i < joints_.size(); ++i) {
    const DhJoint& j = joints_[i];
    const double theta = q_rad[static_cast<Eigen::Index>(i)] + j.theta_offset_rad;
    Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
    A.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    A.translate(Eigen::Vector3d(0.0, 0.0, j.d_m));
    A.translate(Eigen::Vector3d(j.a_m, 0.0, 0.0));
    A.rotate(Eigen::AngleAxisd(j.alpha_rad, Eigen::Vector3d::UnitX()));
    X_base_frame[i + 1] = X_base_frame[i] * A;
  }
  return X_base_frame;
}

Eigen::Isometry3d DhChain::flange_pose(const Eigen::VectorXd& q_rad) const {
  return frames(q_rad).back();
}

Eigen::Isometry3d DhChain::tool_pose(const Eigen::VectorXd& q_rad,
                                     const Eigen::Isometry3d& X_flange_tool) const {
  return flange_pose(q_rad) * X_flange_tool;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> DhChain::tool_jacobian(
    const Eigen::VectorXd& q_rad, const Eigen::Isometry3d& X_flange_tool) const {
  const std::vector<Eigen::Isometry3d> X = frames(q_rad);
  const Eigen::Vector3d p_base_tool = (X.back() * X_flange_tool).translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d z = X[static_cast<size_t>(i)].linear().col(2);
    const Eigen::Vector3d p = X[static_cast<size_t>(i)].translation();
    J.col(i).head<3>() = z.cross(p_base_tool - p);
    J.col(i).tail<3>() = z;
  }
  return J;
}

Eigen::Vector3d rotation_error_rad(const Eigen::Matrix3d& R_base_des,
                                   const Eigen::Matrix3d& R_base_cur) {
  const Eigen::AngleAxisd aa(R_base_des * R_base_cur.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace testbed::kinematics
