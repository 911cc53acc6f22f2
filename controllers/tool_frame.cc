#include "controllers/tool_frame.h"

#include "kinematics/manipulability.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace testbed::controllers {

using kinematics::Matrix6d;
using kinematics::Vector6d;

ToolFrame::ToolFrame(const Eigen::Isometry3d& X_flange_tool)
    : chain_(kinematics::ur5_poe()),
      X_flange_tool_(X_flange_tool),
      Ad_tool_flange_(kinematics::adjoint(X_flange_tool.inverse())) {
  if (!X_flange_tool.matrix().allFinite()) {
    throw std::invalid_argument("ToolFrame: X_flange_tool must be finite");
  }
}

Eigen::Isometry3d ToolFrame::X_base_tool(const Eigen::VectorXd& q_rad) const {
  return chain_.forward(q_rad) * X_flange_tool_;
}

Eigen::Isometry3d ToolFrame::X_base_flange_for(const Eigen::Isometry3d& X_base_tool) const {
  return X_base_tool * X_flange_tool_.inverse();
}

Matrix6d ToolFrame::body_jacobian_flange(const Eigen::VectorXd& q_rad) const {
  return chain_.body_jacobian(q_rad);
}

Matrix6d ToolFrame::body_jacobian_tool(const Eigen::VectorXd& q_rad) const {
  return Ad_tool_flange_ * chain_.body_jacobian(q_rad);
}

Eigen::Isometry3d propagate_reference(const ToolReference& reference, double dt_s) {
  Eigen::Isometry3d X = reference.X_base_tool;
  X.translation() += reference.V_base_tool.head<3>() * dt_s;
  X.linear() = kinematics::so3_exp(reference.V_base_tool.tail<3>() * dt_s) * X.linear();
  return X;
}

Vector6d body_feed_forward(const ToolReference& reference, const Eigen::Isometry3d& X_base_cur) {
  const Eigen::Vector3d v = reference.V_base_tool.head<3>();
  const Eigen::Vector3d w = reference.V_base_tool.tail<3>();
  Vector6d V_s;
  V_s.head<3>() = v - w.cross(reference.X_base_tool.translation());
  V_s.tail<3>() = w;
  return kinematics::adjoint(X_base_cur.inverse()) * V_s;
}

double speed_limit_scale(const Eigen::VectorXd& qd_rad_s, const Eigen::VectorXd& max_rad_s) {
  double scale = 1.0;
  for (Eigen::Index i = 0; i < qd_rad_s.size(); ++i) {
    const double speed = std::abs(qd_rad_s[i]);
    if (speed * scale > max_rad_s[i]) scale = max_rad_s[i] / speed;
  }
  return scale;
}

void check_common_params(const char* who, int dof, double singularity_tolerance,
                         const Eigen::VectorXd& max_joint_speed_rad_s) {
  if (!std::isfinite(singularity_tolerance) || singularity_tolerance < 0.0) {
    throw std::invalid_argument(std::string(who) +
                                ": singularity_tolerance must be finite and >= 0");
  }
  if (max_joint_speed_rad_s.size() != dof || !max_joint_speed_rad_s.allFinite() ||
      (max_joint_speed_rad_s.array() <= 0.0).any()) {
    throw std::invalid_argument(std::string(who) + ": max_joint_speed_rad_s needs " +
                                std::to_string(dof) + " finite entries > 0");
  }
}

void check_gain(const char* who, const char* name, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string(who) + ": " + name + " must be finite and >= 0");
  }
}

void check_update_args(const char* who, int dof, const Eigen::VectorXd& q_cmd_rad,
                       const ToolReference& reference, double dt_s) {
  if (q_cmd_rad.size() != dof) {
    throw std::logic_error(std::string(who) + ": update() before reset()");
  }
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument(std::string(who) + ": dt_s must be finite and > 0");
  }
  if (!reference.X_base_tool.matrix().allFinite() || !reference.V_base_tool.allFinite()) {
    throw std::invalid_argument(std::string(who) + ": reference must be finite");
  }
}

void fill_errors(const Eigen::Isometry3d& X_base_ref, const Eigen::Isometry3d& X_base_cur,
                 TrackerOutput& out) {
  out.position_error_m = (X_base_ref.translation() - X_base_cur.translation()).norm();
  out.rotation_error_rad =
      kinematics::so3_log(X_base_ref.linear().transpose() * X_base_cur.linear()).norm();
}

std::string singular_message(const char* prefix, double det, double tolerance) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%s|det J| = %.2e below %.0e", prefix, std::abs(det),
                tolerance);
  return buffer;
}

std::string singular_step_message(double det_cmd, double det_next, double tolerance) {
  if (std::abs(det_next) < tolerance) {
    return singular_message("at the next command: ", det_next, tolerance);
  }
  if ((det_cmd > 0.0) != (det_next > 0.0)) {
    char buffer[128];
    std::snprintf(buffer, sizeof(buffer),
                  "det J changes sign from %.2e to %.2e at the next command: singular in between",
                  det_cmd, det_next);
    return buffer;
  }
  return {};
}

void make_hold(const Eigen::VectorXd& q_cmd_rad, TrackerStatus status, std::string message,
               TrackerOutput& out) {
  out.q_cmd_rad = q_cmd_rad;
  out.qd_cmd_rad_s = Eigen::VectorXd::Zero(q_cmd_rad.size());
  out.status = status;
  out.message = std::move(message);
  out.speed_scale = 1.0;
}

void take_step(const ToolFrame& tool, Eigen::VectorXd qd_rad_s, double dt_s,
               double singularity_tolerance, const Eigen::VectorXd& max_joint_speed_rad_s,
               Eigen::VectorXd& q_cmd_rad, TrackerOutput& out) {
  out.speed_scale = speed_limit_scale(qd_rad_s, max_joint_speed_rad_s);
  qd_rad_s *= out.speed_scale;
  const Eigen::VectorXd q_next = q_cmd_rad + qd_rad_s * dt_s;
  const double det_next = kinematics::jacobian_determinant(tool.body_jacobian_flange(q_next));
  std::string refusal =
      singular_step_message(out.jacobian_determinant, det_next, singularity_tolerance);
  if (!refusal.empty()) {
    make_hold(q_cmd_rad, TrackerStatus::singular, std::move(refusal), out);
    return;
  }
  q_cmd_rad = q_next;
  out.q_cmd_rad = q_cmd_rad;
  out.qd_cmd_rad_s = std::move(qd_rad_s);
}

void reset_command(const char* who, const ToolFrame& tool, const Eigen::VectorXd& q_rad,
                   Eigen::VectorXd& q_cmd_rad) {
  if (q_rad.size() != tool.dof() || !q_rad.allFinite()) {
    throw std::invalid_argument(std::string(who) + ": reset() needs 6 finite joint angles");
  }
  q_cmd_rad = q_rad;
}

bool begin_step(const char* who, const ToolFrame& tool, const Eigen::VectorXd& q_cmd_rad,
                const ToolReference& reference, double dt_s, double singularity_tolerance,
                StepStart& start, TrackerOutput& out) {
  check_update_args(who, tool.dof(), q_cmd_rad, reference, dt_s);
  start.X_base_tool = tool.X_base_tool(q_cmd_rad);
  fill_errors(reference.X_base_tool, start.X_base_tool, out);
  start.J_flange = tool.body_jacobian_flange(q_cmd_rad);
  out.jacobian_determinant = kinematics::jacobian_determinant(start.J_flange);
  if (std::abs(out.jacobian_determinant) < singularity_tolerance) {
    make_hold(q_cmd_rad, TrackerStatus::singular,
              singular_message("", out.jacobian_determinant, singularity_tolerance), out);
    return false;
  }
  return true;
}

}  // namespace testbed::controllers
