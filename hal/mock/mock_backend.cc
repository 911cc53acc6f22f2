#include "hal/mock/mock_backend.h"

namespace testbed::hal::mock {

Result MockClock::wait_for_tick() {
  time_s_ += period_s_;
  for (auto& f : listeners_) f(time_s_);
  return Result::ok();
}

MockArm::MockArm(std::string name, ArmInfo info, Eigen::VectorXd q_initial_rad,
                 std::shared_ptr<MockClock> clock)
    : Arm(std::move(name)), info_(std::move(info)), clock_(std::move(clock)) {
  state_.q_rad = std::move(q_initial_rad);
  state_.qd_rad_s = Eigen::VectorXd::Zero(state_.q_rad.size());
  clock_->on_tick([this](double t) {
    state_.t_s = t;
    if (!has_pending_) {
      state_.qd_rad_s.setZero();
      return;
    }
    // A perfect servo: the state is the command one period later.
    state_.qd_rad_s = (pending_.q_rad - state_.q_rad) / clock_->period_s();
    state_.q_rad = pending_.q_rad;
    if (fk_) state_.X_base_tool0 = fk_(state_.q_rad);
    has_pending_ = false;
  });
}

Result MockArm::on_activate() {
  previous_target_rad_ = state_.q_rad;
  has_pending_ = false;
  return Result::ok();
}

Result MockArm::on_deactivate() {
  has_pending_ = false;
  return Result::ok();
}

Result MockArm::read(ArmState& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  out = state_;
  return Result::ok();
}

Result MockArm::write(const ArmCommand& command) {
  if (Result r = refuse_unless_active("write"); !r) return r;
  if (freedrive_) return Result::ok();  // the hand moves the arm, not the commands
  if (Result r = check_command(command, previous_target_rad_, clock_->period_s()); !r) {
    return enter_fault(r);
  }
  pending_ = command;
  previous_target_rad_ = command.q_rad;
  has_pending_ = true;
  ++commands_received_;
  return Result::ok();
}

Result MockArm::set_freedrive(bool on) {
  if (Result r = refuse_unless_active("freedrive"); !r) return r;
  freedrive_ = on;
  has_pending_ = false;
  if (!on) previous_target_rad_ = state_.q_rad;  // commands go on from where the hand left it
  return Result::ok();
}

void MockArm::move_by_hand(const Eigen::VectorXd& q_rad) {
  if (!freedrive_) return;
  state_.q_rad = q_rad;
  if (fk_) state_.X_base_tool0 = fk_(state_.q_rad);
}

Result MockForceSensor::read(ForceReading& reading) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  reading.t_s = clock_->time_s();
  reading.force_N = force_N_;
  reading.torque_Nm.setZero();
  return Result::ok();
}

MockRig make_mock_rig(ArmInfo info, Eigen::VectorXd q_initial_rad, double period_s) {
  MockRig m;
  m.clock = std::make_shared<MockClock>(period_s);
  m.arm = std::make_shared<MockArm>("arm", std::move(info), std::move(q_initial_rad), m.clock);
  m.tool_force =
      std::make_shared<MockForceSensor>("tool_force", ForceSensorInfo{"tool0", 1}, m.clock);
  m.rig = std::make_unique<Rig>(m.clock, m.arm, m.tool_force);
  return m;
}

}  // namespace testbed::hal::mock
