#include "tasks/safety_monitor.h"

#include <fmt/format.h>

namespace testbed::tasks {

SafetyMonitor::SafetyMonitor(const scenario::SafetyConfig& config,
                             const kinematics::RobotSpec& robot, double surface_height_base_m,
                             double tool_travel_m)
    : config_(config),
      robot_(robot),
      surface_height_base_m_(surface_height_base_m),
      tool_travel_m_(tool_travel_m) {}

std::optional<SafetyViolation> SafetyMonitor::check(const SafetyInputs& in) const {
  const double m = config_.joint_limit_margin_rad;
  for (Eigen::Index i = 0; i < in.q_command_rad.size(); ++i) {
    const auto& name = robot_.joint_names[static_cast<size_t>(i)];
    for (const double q : {in.q_measured_rad[i], in.q_command_rad[i]}) {
      if (q < robot_.q_min_rad[i] + m || q > robot_.q_max_rad[i] - m) {
        return SafetyViolation{
            "joint_limit", in.t_s,
            fmt::format("{} at {:.4f} rad, allowed [{:.4f}, {:.4f}] (limits less {} rad margin)",
                        name, q, robot_.q_min_rad[i] + m, robot_.q_max_rad[i] - m, m)};
      }
    }
    const double limit = config_.speed_limit_fraction * robot_.max_joint_speed_rad_s[i];
    if (std::abs(in.qd_command_rad_s[i]) > limit) {
      return SafetyViolation{"speed_limit", in.t_s,
                             fmt::format("{} commanded {:.3f} rad/s, limit {:.3f} rad/s", name,
                                         in.qd_command_rad_s[i], limit)};
    }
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
