#include "hal/replay/replay_columns.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace testbed::hal::replay {

namespace {

// The recording's columns for a message (the first ones: a log may have hundreds).
std::string some_columns(const ReplayLog& log) {
  constexpr std::size_t kShown = 8;
  const auto& c = log.columns();
  if (c.size() <= kShown) return fmt::format("{}", fmt::join(c, ", "));
  return fmt::format("{}, ... ({} columns)", fmt::join(c.begin(), c.begin() + kShown, ", "),
                     c.size());
}

// All of `names` (their indices), none (empty), or an error naming the first missing one.
std::vector<std::size_t> all_or_none(const ReplayLog& log, const std::vector<std::string>& names,
                                     std::string_view what) {
  std::vector<std::size_t> found;
  std::string missing;
  for (const std::string& n : names) {
    if (auto i = log.column(n)) {
      found.push_back(*i);
    } else if (missing.empty()) {
      missing = n;
    }
  }
  if (found.empty()) return found;
  if (!missing.empty()) {
    throw ReplayLogError(
        fmt::format("{}: has some of the {} columns but not {}", log.source(), what, missing));
  }
  for (std::size_t i : found) log.require_finite(i);
  return found;
}

}  // namespace

ArmColumns bind_arm_columns(const ReplayLog& log, const std::vector<std::string>& joint_names,
                            bool can_compute_flange_pose) {
  ArmColumns c;
  for (const std::string& j : joint_names) {
    const std::string name = fmt::format("q_{}_rad", j);
    const auto i = log.column(name);
    if (!i) {
      throw ReplayLogError(fmt::format(
          "{}: no column {} (the arm's joint positions, q_<joint>_rad): not a log of this "
          "cell's arm? Its columns: {}",
          log.source(), name, some_columns(log)));
    }
    log.require_finite(*i);
    c.q_rad.push_back(*i);
  }
  std::vector<std::string> qd_names;
  for (const std::string& j : joint_names) qd_names.push_back(fmt::format("qd_{}_rad_s", j));
  c.qd_rad_s = all_or_none(log, qd_names, "joint velocity");
  const std::vector<std::string> pose_names{"tool0_x_m",    "tool0_y_m",    "tool0_z_m",
                                            "tool0_rx_rad", "tool0_ry_rad", "tool0_rz_rad"};
  const std::vector<std::size_t> pose = all_or_none(log, pose_names, "flange pose");
  if (!pose.empty()) {
    c.X_base_tool0 =
        std::array<std::size_t, 6>{pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]};
  } else if (!can_compute_flange_pose) {
    throw ReplayLogError(fmt::format(
        "{}: no flange pose (tool0_x_m ...) and no kinematics to compute it", log.source()));
  }
  return c;
}

std::string default_force_column(std::string_view device) {
  if (device == "tool_force") return "tool_force_N";
  if (device == "plate") return "plate_force_N";
  if (device == "wrist") return "wrist_force_z_N";
  return {};
}

std::size_t bind_force_column(const ReplayLog& log, const std::string& column) {
  const auto i = log.column(column);
  if (!i) {
    throw ReplayLogError(
        fmt::format("{}: no column {}. Its columns: {}", log.source(), column, some_columns(log)));
  }
  log.require_finite(*i);
  return *i;
}

}  // namespace testbed::hal::replay
