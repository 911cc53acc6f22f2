#pragma once
// Which columns of a recording each replayed device reads, found by the names the tasks log
// (tasks/task_runner.cc, tasks/force_log.cc), and checked before the run: every column it reads
// present and a number in every row. Errors (ReplayLogError) name the file and what is missing.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/replay/replay_log.h"

namespace testbed::hal::replay {

struct ArmColumns {
  std::vector<std::size_t> q_rad;     // q_<joint>_rad, one per joint (required)
  std::vector<std::size_t> qd_rad_s;  // qd_<joint>_rad_s; empty: from the positions' differences
  // tool0_{x,y,z}_m, tool0_{rx,ry,rz}_rad (the flange pose the controller reported, its rotation
  // as a rotation vector); nullopt: from the joints through the cell's kinematics.
  std::optional<std::array<std::size_t, 6>> X_base_tool0;
};

// `can_compute_flange_pose`: without tool0 columns the pose comes from the kinematics.
ArmColumns bind_arm_columns(const ReplayLog& log, const std::vector<std::string>& joint_names,
                            bool can_compute_flange_pose);

// The column a sensor device reads by default (its force along z, as the tasks log it); empty
// for a device the tasks log none of.
std::string default_force_column(std::string_view device);
std::size_t bind_force_column(const ReplayLog& log, const std::string& column);

}  // namespace testbed::hal::replay
