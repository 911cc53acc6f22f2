#include "hal/ur/ur_devices.h"

#include <fmt/format.h>

namespace testbed::hal::ur {

namespace urs = protocols::urscript;

UrArm::UrArm(std::string name, ArmInfo info, std::shared_ptr<UrConnection> connection)
    : Arm(std::move(name)), info_(std::move(info)), connection_(std::move(connection)) {}

Result UrArm::on_configure() { return connection_->open(); }

Result UrArm::on_activate() {
  UrState s;
  connection_->latest(s);
  previous_target_rad_ = s.q;
  return Result::ok();
}

Result UrArm::on_deactivate() {
  // A controlled stop, then the program holds (command idle) until cleanup ends it.
  UrState s;
  connection_->latest(s);
  connection_->send_command(urs::Command::stopj, s.q, 4.0);
  return Result::ok();
}

Result UrArm::on_cleanup() {
  connection_->close();
  return Result::ok();
}

Result UrArm::read(ArmState& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  UrState s;
  connection_->latest(s);
  out.t_s = s.timestamp_s;
  out.q_rad = s.q;
  out.qd_rad_s = s.qd;
  out.X_base_tool0 = s.X_base_tool0;
  if (state() == LifecycleState::active) {
    if (Result r = connection_->fault_as(name()); !r) return enter_fault(r);
  }
  return Result::ok();
}

Result UrArm::write(const ArmCommand& command) {
  if (Result r = refuse_unless_active("write"); !r) return r;
  if (Result r = connection_->fault_as(name()); !r) return enter_fault(r);
  if (freedrive_) {
    connection_->send_command(urs::Command::teach_on, command.q_rad);
    return Result::ok();
  }
  const double period = connection_->options().control_period_s;
  if (Result r = check_command(command, previous_target_rad_, period); !r) return enter_fault(r);
  previous_target_rad_ = command.q_rad;
  if (!connection_->send_command(urs::Command::servoj, command.q_rad)) {
    return enter_fault(link_error(name(), "ur", "the servo target could not be sent"));
  }
  return Result::ok();
}

Result UrArm::set_freedrive(bool on) {
  if (Result r = refuse_unless_active("freedrive"); !r) return r;
  UrState s;
  connection_->latest(s);
  freedrive_ = on;
  connection_->send_command(on ? urs::Command::teach_on : urs::Command::teach_off, s.q);
  if (!on) previous_target_rad_ = s.q;
  return Result::ok();
}

double UrArm::seconds_since_update() const { return connection_->seconds_since_update(); }

UrToolForce::UrToolForce(std::string name, std::shared_ptr<UrConnection> connection)
    : ForceSensor(std::move(name)), connection_(std::move(connection)) {}

Result UrToolForce::on_configure() { return connection_->open(); }

Result UrToolForce::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  UrState s;
  connection_->latest(s);
  out.t_s = s.timestamp_s;
  // The external force on the TCP (base frame) is what the work pushes back with: the tool
  // presses with the opposite, here in the flange frame.
  const Eigen::Matrix3d R_base_tool0 = s.X_base_tool0.rotation();
  out.force_N = -(R_base_tool0.transpose() * s.tcp_force.head<3>());
  out.torque_Nm = -(R_base_tool0.transpose() * s.tcp_force.tail<3>());
  return Result::ok();
}

double UrToolForce::seconds_since_update() const { return connection_->seconds_since_update(); }

}  // namespace testbed::hal::ur
