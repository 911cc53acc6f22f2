#include "kinematics/poe_chain.h"

#include <cmath>
#include <stdexcept>

#include "kinematics/robots.h"

namespace testbed::kinematics {
namespace {

// adjoint(X) * xi without forming the 6 x 6 matrix: [R v + p x (R w); R w].
Vector6d transform_twist(const Eigen::Isometry3d& X, const Vector6d& xi) {
  const Eigen::Vector3d Rw = X.linear() * xi.tail<3>();
  Vector6d out;
  out.head<3>() = X.linear() * xi.head<3>() + X.translation().cross(Rw);
  out.tail<3>() = Rw;
  return out;
}

}  // namespace

PoeChain::PoeChain(std::vector<Vector6d> xi_base, const Eigen::Isometry3d& X_base_tool_zero)
    : xi_base_(std::move(xi_base)), X_base_tool_zero_(X_base_tool_zero) {
  if (xi_base_.empty()) throw std::invalid_argument("PoeChain: a chain needs at least one joint");
  for (const Vector6d& xi : xi_base_) {
    // Revolute joints only: exp(xi q) with q in rad needs a unit rotation axis.
    if (std::abs(xi.tail<3>().norm() - 1.0) > 1e-9) {
      throw std::invalid_argument("PoeChain: joint twists need a unit rotation axis");
    }
    const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>();
    const Eigen::Matrix3d W = hat(w);
    joint_.push_back({W, W * W, w.cross(v), w * w.dot(v)});
  }
}

Eigen::Isometry3d PoeChain::joint_exp(int i, double theta_rad) const {
  // Murray, Li and Sastry (2.36) with |w| = 1: R = I + sin W + (1 - cos) W^2,
  // p = (I - R)(w x v) + w w^T v theta.
  const JointConstants& c = joint_[static_cast<size_t>(i)];
  const double s = std::sin(theta_rad), one_minus_cos = 1.0 - std::cos(theta_rad);
  Eigen::Isometry3d X;
  X.linear() = Eigen::Matrix3d::Identity() + s * c.W + one_minus_cos * c.W2;
  X.translation() = -(s * c.W + one_minus_cos * c.W2) * c.p_axis_m + theta_rad * c.w_pitch_m;
  X.makeAffine();
  return X;
}

PoeChain PoeChain::from_dh(const DhChain& chain) {
  const Eigen::VectorXd q_zero = Eigen::VectorXd::Zero(chain.dof());
  const Eigen::Isometry3d X_base_flange_zero = chain.flange_pose(q_zero);
  // A "tool" whose origin sits at the base origin at q = 0: its geometric Jacobian columns are
  // [z_{i-1} x (0 - p_{i-1}); z_{i-1}] = [-w_i x p_i; w_i], the PoE twists.
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      chain.tool_jacobian(q_zero, X_base_flange_zero.inverse());
  std::vector<Vector6d> xi(static_cast<size_t>(chain.dof()));
  for (int i = 0; i < chain.dof(); ++i) xi[static_cast<size_t>(i)] = J.col(i);
  return PoeChain(std::move(xi), X_base_flange_zero);
}

void PoeChain::check_size(const Eigen::VectorXd& q_rad) const {
  if (q_rad.size() != dof()) {
    throw std::invalid_argument("PoeChain: joint vector has the wrong size");
  }
}

Eigen::Isometry3d PoeChain::forward(const Eigen::VectorXd& q_rad) const {
  check_size(q_rad);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) X = X * joint_exp(i, q_rad[i]);
  return X * X_base_tool_zero_;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> PoeChain::spatial_jacobian(
    const Eigen::VectorXd& q_rad) const {
  check_size(q_rad);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, dof());
  Eigen::Isometry3d X_prefix = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) {
    J.col(i) = transform_twist(X_prefix, twist(i));
    X_prefix = X_prefix * joint_exp(i, q_rad[i]);
  }
  return J;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> PoeChain::body_jacobian(
    const Eigen::VectorXd& q_rad) const {
  check_size(q_rad);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, dof());
  Eigen::Isometry3d X_suffix = X_base_tool_zero_;  // exp(xi_i q_i) ... exp(xi_n q_n) X(0)
  for (int i = dof() - 1; i >= 0; --i) {
    X_suffix = joint_exp(i, q_rad[i]) * X_suffix;
    J.col(i) = transform_twist(X_suffix.inverse(), twist(i));
  }
  return J;
}

PoeChain ur5_poe() { return PoeChain::from_dh(ur5_chain()); }

}  // namespace testbed::kinematics
