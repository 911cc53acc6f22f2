#pragma once
// Serial chains as a product of exponentials (Murray, Li and Sastry ch. 3; seed 1 section 2):
//   X_base_tool(q) = exp(xi_1^ q_1) ... exp(xi_n^ q_n) X_base_tool(0),
// with the joint twists xi_i = [-w_i x p_i; w_i] in the base frame at the chain's zero pose.
// The zero pose is the robot's own (for the UR5, the controller's DH zero with the arm stretched
// horizontally), not the arm-up zero used in the seed, so PoE and DhChain agree joint for joint.
#include <Eigen/Geometry>
#include <vector>

#include "kinematics/dh_chain.h"
#include "kinematics/se3.h"

namespace testbed::kinematics {

class PoeChain {
 public:
  // xi_base: one unit twist per revolute joint in the base frame at q = 0 ([v; w], |w| = 1);
  // X_base_tool_zero: the tool pose at q = 0.
  PoeChain(std::vector<Vector6d> xi_base, const Eigen::Isometry3d& X_base_tool_zero);

  // The same kinematics as a standard-DH chain, tool = its flange. The DH frames at q = 0 give
  // joint i its axis w_i = z_{i-1} through p_{i-1}; xi_i = [-z_{i-1} x p_{i-1}; z_{i-1}] is
  // exactly the geometric-Jacobian column of a point fixed at the base origin, which
  // DhChain::tool_jacobian(0, X_base_flange(0)^-1) returns, and X_base_tool(0) =
  // X_base_flange(0). So no DH number is copied here.
  static PoeChain from_dh(const DhChain& chain);

  int dof() const { return static_cast<int>(xi_base_.size()); }
  const Vector6d& twist(int i) const { return xi_base_[static_cast<size_t>(i)]; }
  const Eigen::Isometry3d& X_base_tool_zero() const { return X_base_tool_zero_; }

  // X_base_tool(q).
  Eigen::Isometry3d forward(const Eigen::VectorXd& q_rad) const;

  // Spatial Jacobian: column i = Ad(exp(xi_1 q_1) ... exp(xi_{i-1} q_{i-1})) xi_i, so that
  // V_s = J_s q_dot with V_s^ = (d/dt X) X^-1 (the tool's velocity seen at the base origin,
  // base axes). Rows [v; w].
  Eigen::Matrix<double, 6, Eigen::Dynamic> spatial_jacobian(const Eigen::VectorXd& q_rad) const;

  // Body Jacobian: V_b = J_b q_dot with V_b^ = X^-1 (d/dt X) (tool frame). Computed from the
  // suffix products, column i = Ad((exp(xi_i q_i) ... exp(xi_n q_n) X(0))^-1) xi_i, which equals
  // Ad(X^-1) J_s (the tests check both against finite differences and against each other).
  Eigen::Matrix<double, 6, Eigen::Dynamic> body_jacobian(const Eigen::VectorXd& q_rad) const;

 private:
  void check_size(const Eigen::VectorXd& q_rad) const;
  // exp(xi_i^ theta) by the unit-axis closed form, from the per-joint constants below; the
  // same result as se3_exp(xi_i * theta) at a third of the cost (this is the FK inner loop).
  Eigen::Isometry3d joint_exp(int i, double theta_rad) const;

  // Per joint, precomputed: hat(w), hat(w)^2, the axis point closest to the base origin
  // (w x v) and the pitch term w (w . v) (zero for the revolute joints of a DH chain).
  struct JointConstants {
    Eigen::Matrix3d W, W2;
    Eigen::Vector3d p_axis_m, w_pitch_m;
  };

  std::vector<Vector6d> xi_base_;
  std::vector<JointConstants> joint_;
  Eigen::Isometry3d X_base_tool_zero_;
};

// The UR5 (ur5_chain(): UR's published DH) as a PoE chain, tool = tool0 (the flange).
PoeChain ur5_poe();

}  // namespace testbed::kinematics
