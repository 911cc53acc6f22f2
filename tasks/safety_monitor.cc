#include "tasks/safety_monitor.h"

#include <fmt/format.h>

namespace testbed::tasks {

SafetyMonitor::SafetyMonitor(const scenario::SafetyConfig& config,
                             const kinematics::RobotSpec& robot, double surface_height_base_m,
                             double tool_travel_m)
    : config_(config),
      robot_(robot),
      surface_height_base_m_(surface_height_base_m),
      tool_travel_m_(tool_travel_m) {
  // The joint window: the scenario's, inside the robot's limits; the robot's when not given.
  q_window_min_rad_ = robot_.q_min_rad;
  q_window_max_rad_ = robot_.q_max_rad;
  for (size_t i = 0; i < config_.joint_window_min_rad.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    q_window_min_rad_[k] = std::max(q_window_min_rad_[k], config_.joint_window_min_rad[i]);
    q_window_max_rad_[k] = std::min(q_window_max_rad_[k], config_.joint_window_max_rad[i]);
  }
}

std::optional<SafetyViolation> SafetyMonitor::check(const SafetyInputs& in) const {
  const double m = config_.joint_limit_margin_rad;
  for (Eigen::Index i = 0; i < in.q_command_rad.size(); ++i) {
    const auto& name = robot_.joint_names[static_cast<size_t>(i)];
    for (const double q : {in.q_measured_rad[i], in.q_command_rad[i]}) {
      if (q < q_window_min_rad_[i] + m || q > q_window_max_rad_[i] - m) {
        return SafetyViolation{
            "joint_limit", in.t_s,
            fmt::format("{} at {:.4f} rad, allowed [{:.4f}, {:.4f}] (window less {} rad margin)",
                        name, q, q_window_min_rad_[i] + m, q_window_max_rad_[i] - m, m)};
      }
    }
    const double limit = config_.speed_limit_fraction * robot_.max_joint_speed_rad_s[i];
    if (std::abs(in.qd_command_rad_s[i]) > limit) {
      return SafetyViolation{"speed_limit", in.t_s,
                             fmt::format("{} commanded {:.3f} rad/s, limit {:.3f} rad/s", name,
                                         in.qd_command_rad_s[i], limit)};
    }
  }
  if (std::abs(in.jacobian_determinant) < config_.singularity_tolerance) {
    return SafetyViolation{
        "singularity", in.t_s,
        fmt::format("|det J| = {:.3g} below the tolerance {:.3g}",
                    std::abs(in.jacobian_determinant), config_.singularity_tolerance)};
  }
  if (in.tool_force_N > config_.max_tool_force_N) {
    return SafetyViolation{"tool_force", in.t_s,
                           fmt::format("tool force {:.2f} N over the limit {:.2f} N",
                                       in.tool_force_N, config_.max_tool_force_N)};
  }
  const double tracking = (in.p_tip_measured_base_m - in.p_tip_commanded_base_m).norm();
  if (tracking > config_.max_tracking_error_m) {
    return SafetyViolation{"tracking_error", in.t_s,
                           fmt::format("tip {:.2f} mm from its commanded position, limit {:.2f} mm",
                                       tracking * 1e3, config_.max_tracking_error_m * 1e3)};
  }
  // The rest tip may go below the surface by at most the tool's travel: beyond it the pen
  // bottoms out and the arm pushes the surface with its full force.
  for (const auto& [what, p] : {std::pair{"measured", in.p_tip_measured_base_m},
                                std::pair{"commanded", in.p_tip_commanded_base_m}}) {
    const double depth = surface_height_base_m_ - p.z();
    if (depth > tool_travel_m_) {
      return SafetyViolation{
          "below_surface", in.t_s,
          fmt::format("{} tip {:.2f} mm below the surface (z = {:.4f} m), allowed {:.2f} mm", what,
                      depth * 1e3, p.z(), tool_travel_m_ * 1e3)};
    }
  }
  return std::nullopt;
}

}  // namespace testbed::tasks
