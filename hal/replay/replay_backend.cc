#include "hal/replay/replay_backend.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "hal/replay/replay_columns.h"
#include "hal/replay/replay_devices.h"

namespace testbed::hal::replay {

namespace {

// The longest pause a real-time replay sleeps through (a loop's missed cycles are far shorter).
constexpr double kMaxRealTimeGapS = 1.0;

std::filesystem::path resolve(const std::string& log, const std::filesystem::path& scenario_dir) {
  const std::filesystem::path given(log);
  return given.is_absolute() ? given : scenario_dir / given;
}

ForceSensorInfo sensor_info(std::string_view device) {
  // One axis: the tasks log each sensor's force along its frame's z only.
  return {device == "plate" ? "plate" : "tool0", 1, 0.0};
}

std::string sensor_column(std::string_view device, const ReplayBackendConfig& config) {
  return config.column.empty() ? default_force_column(device) : config.column;
}

std::optional<ReplayProblem> check_arm(const ReplayBackendConfig& c, const ReplayContext& cell) {
  const std::string key = "devices.arm.replay.log";
  if (c.log.empty()) {
    return ReplayProblem{key,
                         "the replay backend plays a recorded run's log.csv: give its path "
                         "(absolute, or relative to the scenario file)"};
  }
  if (!c.column.empty()) {
    return ReplayProblem{"devices.arm.replay.column",
                         "a replayed sensor's key: the arm reads the q_<joint>_rad, "
                         "qd_<joint>_rad_s and tool0_* columns"};
  }
  try {
    const ReplayLog log = ReplayLog::read(resolve(c.log, cell.scenario_dir));
    bind_arm_columns(log, cell.arm_info.joint_names, static_cast<bool>(cell.flange_pose));
    // In real time the clock sleeps through each gap, and nothing (not Ctrl-C) ends a sleep:
    // a recording that paused (a run stopped and started again into one file?) is refused.
    for (std::size_t row = 1; c.real_time && row < log.rows(); ++row) {
      const double gap_s = log.t_s(row) - log.t_s(row - 1);
      if (gap_s > kMaxRealTimeGapS) {
        return ReplayProblem{
            "devices.arm.replay.real_time",
            log.where(row, fmt::format("a {:.4g} s gap after the row before: played in real time "
                                       "the run would wait that long; replay it with real_time: "
                                       "false, or cut the recording there",
                                       gap_s))};
      }
    }
    if (log.rows() > 1) {
      const double spacing_s =
          (log.t_s(log.rows() - 1) - log.t_s(0)) / static_cast<double>(log.rows() - 1);
      if (std::abs(spacing_s / cell.control_period_s - 1.0) > 0.25) {
        return ReplayProblem{
            "control.rate_hz",
            fmt::format("{:.6g} Hz, and the recording {} has a row every {:.4g} ms on average: "
                        "replay it at the rate it was recorded at, one row per cycle (recorded "
                        "with outputs.log_every_n_cycles 1)",
                        1.0 / cell.control_period_s, log.source(), spacing_s * 1e3)};
      }
    }
  } catch (const ReplayLogError& e) {
    return ReplayProblem{key, e.what()};
  }
  return std::nullopt;
}

}  // namespace

std::optional<ReplayProblem> check_replay_device(std::string_view device,
                                                 const ReplayBackendConfig& config,
                                                 const ReplayBackendConfig* arm,
                                                 const ReplayContext& cell) {
  if (device == "arm") return check_arm(config, cell);
  const std::string section = fmt::format("devices.{}.replay", device);
  if (!arm) {
    return ReplayProblem{fmt::format("devices.{}.backend", device),
                         fmt::format("a replayed {} reads the arm's recording: it needs "
                                     "devices.arm.backend: replay",
                                     device)};
  }
  if (!config.log.empty()) {
    return ReplayProblem{section + ".log",
                         "a replayed sensor reads the arm's recording (devices.arm.replay.log): "
                         "leave it out"};
  }
  if (config.real_time) {
    return ReplayProblem{section + ".real_time",
                         "the arm's key (the arm's recording paces the loop): set "
                         "devices.arm.replay.real_time"};
  }
  const std::string column = sensor_column(device, config);
  if (column.empty()) {
    return ReplayProblem{section + ".column",
                         fmt::format("the tasks log no {} column: name the one to read", device)};
  }
  if (arm->log.empty()) return std::nullopt;  // the arm's check says so
  // The header only (the arm's check reads the whole file): a column missing is bad input here,
  // a NaN in it the sensor's configure error.
  try {
    const ReplayLog header = ReplayLog::read_header(resolve(arm->log, cell.scenario_dir));
    if (!header.column(column)) bind_force_column(header, column);
  } catch (const ReplayLogError& e) {
    return ReplayProblem{
        section + ".column",
        fmt::format("{} (the {}'s recorded force; name another column, or give the {} another "
                    "backend such as mock)",
                    e.what(), device, device)};
  }
  return std::nullopt;
}

bool recording_has_column_of(std::string_view device, const ReplayBackendConfig& arm,
                             const ReplayContext& cell) {
  const std::string column = default_force_column(device);
  if (column.empty() || arm.log.empty()) return false;
  try {
    return ReplayLog::read_header(resolve(arm.log, cell.scenario_dir)).column(column).has_value();
  } catch (const ReplayLogError&) {
    return false;
  }
}

ReplayArmParts make_replay_arm(const ReplayBackendConfig& config, const ReplayContext& cell) {
  auto recording = std::make_shared<ReplayRecording>(resolve(config.log, cell.scenario_dir));
  ReplayArmParts parts;
  parts.clock = std::make_shared<ReplayClock>(recording, cell.control_period_s, config.real_time);
  parts.arm = std::make_shared<ReplayArm>("arm", cell.arm_info, recording, cell.flange_pose);
  return parts;
}

std::shared_ptr<ForceSensor> make_replay_force_sensor(const std::string& device,
                                                      const ReplayBackendConfig& config,
                                                      const std::shared_ptr<Clock>& rig_clock) {
  const auto clock = std::dynamic_pointer_cast<ReplayClock>(rig_clock);
  if (!clock) {
    throw std::logic_error("a replayed sensor needs the replayed arm's clock (checked before)");
  }
  return std::make_shared<ReplayForceSensor>(device, sensor_info(device), clock->recording(),
                                             sensor_column(device, config));
}

}  // namespace testbed::hal::replay
