#pragma once
// The `replay` backend's devices: a recorded log.csv played back. The clock steps through the
// recording's rows, one per tick, and its time is the recording's (t_s), so a task replayed
// with the recorded one sees the same times, states and forces. As fast as the loop runs, or
// (real_time) paced on the wall clock by the recording's own timestamps, as the robot's
// controller paced the recorded run: a loop that falls behind gets the newest row and the rows
// it missed are counted, as a networked controller's overtaken packets are. The arm reports the
// recorded joints and flange pose and ignores every command (it is a recording); sensors report
// their recorded force. After the last row the clock reports ErrorKind::end_of_recording and
// the loop ends the run as completed.
#include <Eigen/Geometry>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hal/arm.h"
#include "hal/clock.h"
#include "hal/force_sensor.h"
#include "hal/replay/replay_columns.h"
#include "hal/replay/replay_log.h"

namespace testbed::hal::replay {

// The recording the devices of one rig share: read once, by the first device to configure; the
// row of the latest tick, advanced by the clock (row 0 before the first tick: the arm stood
// where the recording starts).
class ReplayRecording {
 public:
  explicit ReplayRecording(std::filesystem::path file) : file_(std::move(file)) {}
  // Reads and checks the file (once); an error names the file and line.
  Result load();
  bool loaded() const { return log_.has_value(); }
  const ReplayLog& log() const { return *log_; }
  const std::filesystem::path& file() const { return file_; }
  std::size_t row() const { return row_; }
  bool started() const { return started_; }
  void set_row(std::size_t row) {
    row_ = row;
    started_ = true;
  }

 private:
  std::filesystem::path file_;
  std::optional<ReplayLog> log_;
  std::size_t row_ = 0;
  bool started_ = false;
};

class ReplayClock : public Clock {
 public:
  ReplayClock(std::shared_ptr<ReplayRecording> recording, double period_s, bool real_time);
  Result wait_for_tick() override;
  // The recording's time of the current row; before the first, one period before it (as the
  // sim's first tick is one period in).
  double time_s() const override;
  double period_s() const override { return period_s_; }
  double dt_s() const override { return dt_s_; }
  long missed_ticks() const override { return missed_; }
  bool real_time() const override { return real_time_; }
  const std::shared_ptr<ReplayRecording>& recording() const { return recording_; }

 private:
  using SteadyClock = std::chrono::steady_clock;
  // real_time: the row due now (waits for the next one's time; skips the rows a late loop
  // missed).
  std::size_t next_row_on_wall_clock(std::size_t next);

  std::shared_ptr<ReplayRecording> recording_;
  double period_s_;
  bool real_time_;
  double dt_s_;
  long missed_ = 0;
  SteadyClock::time_point wall_start_;  // when row 0 was played (real_time)
};

class ReplayArm : public Arm {
 public:
  // `flange_pose`: the cell's kinematics, for a recording without the flange pose columns.
  ReplayArm(std::string name, ArmInfo info, std::shared_ptr<ReplayRecording> recording,
            std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose);
  const ArmInfo& info() const override { return info_; }
  Result read(ArmState& out) override;
  // Accepted and ignored (while active): the recorded arm already moved.
  Result write(const ArmCommand& command) override;
  long commands_ignored() const { return commands_ignored_; }

 private:
  Result on_configure() override;

  ArmInfo info_;
  std::shared_ptr<ReplayRecording> recording_;
  std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose_;
  ArmColumns columns_;
  long commands_ignored_ = 0;
};

class ReplayForceSensor : public ForceSensor {
 public:
  // Reads `column` (N, the force along the sensor frame's z) of the recording.
  ReplayForceSensor(std::string name, ForceSensorInfo info,
                    std::shared_ptr<ReplayRecording> recording, std::string column);
  const ForceSensorInfo& info() const override { return info_; }
  Result read(ForceReading& out) override;

 private:
  Result on_configure() override;

  ForceSensorInfo info_;
  std::shared_ptr<ReplayRecording> recording_;
  std::string column_name_;
  std::size_t column_ = 0;
};

}  // namespace testbed::hal::replay
