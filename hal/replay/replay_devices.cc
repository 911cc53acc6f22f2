#include "hal/replay/replay_devices.h"

#include <fmt/format.h>

#include <cmath>
#include <thread>

namespace testbed::hal::replay {

namespace {

// A recorded interval this close to the period is the period: a simulated run's times are
// sums of its period with rounding (0.016000000000000007), and its loop saw the period exactly.
constexpr double kSamePeriodS = 1e-9;

Result not_loaded(const std::string& who) {
  return Result::error(ErrorKind::refused, who + ": the recording is not read yet (configure)");
}

Eigen::Isometry3d pose_from(const ReplayLog& log, std::size_t row,
                            const std::array<std::size_t, 6>& c) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(log.at(row, c[0]), log.at(row, c[1]), log.at(row, c[2]));
  const Eigen::Vector3d rotation(log.at(row, c[3]), log.at(row, c[4]), log.at(row, c[5]));
  const double angle_rad = rotation.norm();
  if (angle_rad > 0.0) X.linear() = Eigen::AngleAxisd(angle_rad, rotation / angle_rad).matrix();
  return X;
}

}  // namespace

Result ReplayRecording::load() {
  if (log_) return Result::ok();
  try {
    log_ = ReplayLog::read(file_);
  } catch (const ReplayLogError& e) {
    return Result::error(ErrorKind::fault, e.what());
  }
  return Result::ok();
}

ReplayClock::ReplayClock(std::shared_ptr<ReplayRecording> recording, double period_s,
                         bool real_time)
    : recording_(std::move(recording)),
      period_s_(period_s),
      real_time_(real_time),
      dt_s_(period_s) {}

double ReplayClock::time_s() const {
  if (!recording_->loaded()) return 0.0;
  const ReplayLog& log = recording_->log();
  return recording_->started() ? log.t_s(recording_->row()) : log.t_s(0) - period_s_;
}

std::size_t ReplayClock::next_row_on_wall_clock(std::size_t next) {
  const ReplayLog& log = recording_->log();
  const auto due = [&](std::size_t row) {
    return wall_start_ + std::chrono::duration_cast<SteadyClock::duration>(
                             std::chrono::duration<double>(log.t_s(row) - log.t_s(0)));
  };
  if (next == 0) {
    wall_start_ = SteadyClock::now();
    return 0;
  }
  std::this_thread::sleep_until(due(next));
  const auto now = SteadyClock::now();
  // Rows overtaken by a later one while the loop was late: counted as missed by the gap they
  // leave in the ticks' times.
  while (next + 1 < log.rows() && due(next + 1) <= now) ++next;
  return next;
}

Result ReplayClock::wait_for_tick() {
  if (!recording_->loaded()) return not_loaded("replay clock");
  const ReplayLog& log = recording_->log();
  const bool started = recording_->started();
  std::size_t next = started ? recording_->row() + 1 : 0;
  if (next >= log.rows()) {
    return Result::error(ErrorKind::end_of_recording,
                         fmt::format("end of the recording: {} ends at t = {:.3f} s ({} rows)",
                                     log.source(), log.t_s(log.rows() - 1), log.rows()));
  }
  if (real_time_) next = next_row_on_wall_clock(next);
  if (started) {
    const double dt = log.t_s(next) - log.t_s(recording_->row());
    dt_s_ = std::abs(dt - period_s_) <= kSamePeriodS ? period_s_ : dt;
    // Periods without a tick: the recorded run's missed cycles, and in real time the rows a
    // late loop skipped, counted as a clock of real hardware counts them.
    const long gap = static_cast<long>(std::floor(dt_s_ / period_s_ + 0.25)) - 1;
    if (gap > 0) missed_ += gap;
  }
  recording_->set_row(next);
  return Result::ok();
}

ReplayArm::ReplayArm(std::string name, ArmInfo info, std::shared_ptr<ReplayRecording> recording,
                     std::function<Eigen::Isometry3d(const Eigen::VectorXd&)> flange_pose)
    : Arm(std::move(name)),
      info_(std::move(info)),
      recording_(std::move(recording)),
      flange_pose_(std::move(flange_pose)) {}

Result ReplayArm::on_configure() {
  if (Result r = recording_->load(); !r) return r;
  try {
    columns_ =
        bind_arm_columns(recording_->log(), info_.joint_names, static_cast<bool>(flange_pose_));
  } catch (const ReplayLogError& e) {
    return Result::error(ErrorKind::fault, e.what());
  }
  return Result::ok();
}

Result ReplayArm::read(ArmState& out) {
  if (!recording_->loaded() || columns_.q_rad.empty()) return not_loaded(name());
  const ReplayLog& log = recording_->log();
  const std::size_t row = recording_->row();
  const auto n = static_cast<Eigen::Index>(columns_.q_rad.size());
  out.t_s = log.t_s(row);
  out.q_rad.resize(n);
  out.qd_rad_s.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.q_rad[i] = log.at(row, columns_.q_rad[k]);
    if (!columns_.qd_rad_s.empty()) {
      out.qd_rad_s[i] = log.at(row, columns_.qd_rad_s[k]);
    } else if (row > 0) {
      // A log without velocities (the force tasks'): the backward difference of the positions.
      out.qd_rad_s[i] =
          (out.q_rad[i] - log.at(row - 1, columns_.q_rad[k])) / (log.t_s(row) - log.t_s(row - 1));
    } else {
      out.qd_rad_s[i] = 0.0;
    }
  }
  out.X_base_tool0 =
      columns_.X_base_tool0 ? pose_from(log, row, *columns_.X_base_tool0) : flange_pose_(out.q_rad);
  return Result::ok();
}

Result ReplayArm::write(const ArmCommand& command) {
  (void)command;
  if (Result r = refuse_unless_active("write"); !r) return r;
  ++commands_ignored_;
  return Result::ok();
}

ReplayForceSensor::ReplayForceSensor(std::string name, ForceSensorInfo info,
                                     std::shared_ptr<ReplayRecording> recording, std::string column)
    : ForceSensor(std::move(name)),
      info_(std::move(info)),
      recording_(std::move(recording)),
      column_name_(std::move(column)) {}

Result ReplayForceSensor::on_configure() {
  if (Result r = recording_->load(); !r) return r;
  try {
    column_ = bind_force_column(recording_->log(), column_name_);
  } catch (const ReplayLogError& e) {
    return Result::error(ErrorKind::fault, e.what());
  }
  return Result::ok();
}

Result ReplayForceSensor::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured || !recording_->loaded()) return not_loaded(name());
  const ReplayLog& log = recording_->log();
  const std::size_t row = recording_->row();
  out.t_s = log.t_s(row);
  out.force_N = Eigen::Vector3d(0.0, 0.0, log.at(row, column_));
  out.torque_Nm.setZero();
  return Result::ok();
}

}  // namespace testbed::hal::replay
