#include "controllers/differential_ik.h"

#include <stdexcept>

namespace testbed::controllers {

DifferentialIk::DifferentialIk(kinematics::DhChain chain, const Eigen::Isometry3d& X_flange_tool,
                               DifferentialIkParams params)
    : chain_(std::move(chain)), X_flange_tool_(X_flange_tool), params_(std::move(params)) {
  if (params_.position_gain_1_s < 0 || params_.rotation_gain_1_s < 0) {
    throw std::invalid_argument("DifferentialIk: gains must be >= 0");
  }
  if (params_.damping < 0) throw std::invalid_argument("DifferentialIk: damping must be >= 0");
  if (params_.max_joint_speed_rad_s.size() != chain_.dof() ||
      (params_.max_joint_speed_rad_s.array() <= 0).any()) {
    throw std::invalid_argument("DifferentialIk: need one positive speed limit per joint");
  }
}

void DifferentialIk::reset(const Eigen::VectorXd& q_rad) {
  state_.q_cmd_rad = q_rad;
  state_.initialised = true;
}

TrackerOutput DifferentialIk::update(const ToolReference& reference, double dt_s) {
  if (!state_.initialised) throw std::logic_error("DifferentialIk: update() before reset()");
  const Eigen::Isometry3d X = chain_.tool_pose(state_.q_cmd_rad, X_flange_tool_);
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = reference.X_base_tool.translation() - X.translation();
  error.tail<3>() = kinematics::rotation_error_rad(reference.X_base_tool.linear(), X.linear());

  Eigen::Matrix<double, 6, 1> v = reference.V_base_tool;
  v.head<3>() += params_.position_gain_1_s * error.head<3>();
  v.tail<3>() += params_.rotation_gain_1_s * error.tail<3>();

  const auto J = chain_.tool_jacobian(state_.q_cmd_rad, X_flange_tool_);
  const Eigen::Matrix<double, 6, 6> JJt =
      J * J.transpose() +
      params_.damping * params_.damping * Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::VectorXd qd = J.transpose() * JJt.ldlt().solve(v);

  double scale = 1.0;
  for (Eigen::Index i = 0; i < qd.size(); ++i) {
    const double limit = params_.max_joint_speed_rad_s[i];
    if (std::abs(qd[i]) * scale > limit) scale = limit / std::abs(qd[i]);
  }
  qd *= scale;
  state_.q_cmd_rad += qd * dt_s;

  TrackerOutput out;
  out.jacobian_determinant = J.cols() == 6 ? Eigen::Matrix<double, 6, 6>(J).determinant() : 0.0;
  out.q_cmd_rad = state_.q_cmd_rad;
  out.qd_cmd_rad_s = qd;
  out.position_error_m = error.head<3>().norm();
  out.rotation_error_rad = error.tail<3>().norm();
  out.speed_scale = scale;
  return out;
}

}  // namespace testbed::controllers
