#include "hal/arm.h"

#include <fmt/format.h>

namespace testbed::hal {

Result Arm::check_command(const ArmCommand& command, const Eigen::VectorXd& q_previous_target_rad,
                          double period_s) const {
  const ArmInfo& in = info();
  const auto n = static_cast<Eigen::Index>(in.dof());
  if (command.q_rad.size() != n || (command.qd_rad_s.size() != 0 && command.qd_rad_s.size() != n)) {
    return Result::error(
        ErrorKind::bad_command,
        fmt::format("{}: command has {} joints, the arm {}", name(), command.q_rad.size(), n));
  }
  if (!command.q_rad.allFinite() || !command.qd_rad_s.allFinite()) {
    return Result::error(ErrorKind::bad_command, fmt::format("{}: non-finite command", name()));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& joint = in.joint_names[static_cast<size_t>(i)];
    if (command.q_rad[i] < in.q_min_rad[i] || command.q_rad[i] > in.q_max_rad[i]) {
      return Result::error(ErrorKind::bad_command,
                           fmt::format("{}: {} target {:.4f} rad outside [{:.4f}, {:.4f}]", name(),
                                       joint, command.q_rad[i], in.q_min_rad[i], in.q_max_rad[i]));
    }
    const double implied_speed = std::abs(command.q_rad[i] - q_previous_target_rad[i]) / period_s;
    const double ff_speed = command.qd_rad_s.size() ? std::abs(command.qd_rad_s[i]) : 0.0;
    // 10 % headroom on the position step for rounding of the period; feed-forward is exact.
    if (ff_speed > in.max_joint_speed_rad_s[i] ||
        implied_speed > 1.1 * in.max_joint_speed_rad_s[i] + 1e-9) {
      return Result::error(
          ErrorKind::bad_command,
          fmt::format("{}: {} speed {:.3f} rad/s over the limit {:.3f} rad/s", name(), joint,
                      std::max(implied_speed, ff_speed), in.max_joint_speed_rad_s[i]));
    }
  }
  return Result::ok();
}

}  // namespace testbed::hal
