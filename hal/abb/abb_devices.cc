#include "hal/abb/abb_devices.h"

#include <fmt/format.h>

namespace testbed::hal::abb {

AbbArm::AbbArm(std::string name, ArmInfo info, std::shared_ptr<AbbConnection> connection)
    : Arm(std::move(name)), info_(std::move(info)), connection_(std::move(connection)) {}

Result AbbArm::on_configure() { return connection_->open(); }

Result AbbArm::on_activate() {
  AbbState s;
  connection_->latest(s);
  previous_target_rad_ = s.q;
  connection_->set_loop_answers(true);
  return Result::ok();
}

Result AbbArm::on_deactivate() {
  // The receive thread answers with the last target again (the hold Rig::stop sent).
  connection_->set_loop_answers(false);
  return Result::ok();
}

Result AbbArm::on_cleanup() {
  connection_->close();
  return Result::ok();
}

Result AbbArm::read(ArmState& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  AbbState s;
  connection_->latest(s);
  out.t_s = s.t_s;
  out.q_rad = s.q;
  out.qd_rad_s = s.qd;
  out.X_base_tool0 = s.X_base_tool0;
  if (state() == LifecycleState::active) {
    if (Result r = connection_->fault_as(name()); !r) return enter_fault(r);
  }
  return Result::ok();
}

Result AbbArm::write(const ArmCommand& command) {
  if (Result r = refuse_unless_active("write"); !r) return r;
  if (Result r = connection_->fault_as(name()); !r) return enter_fault(r);
  const double period = connection_->options().control_period_s;
  if (Result r = check_command(command, previous_target_rad_, period); !r) return enter_fault(r);
  previous_target_rad_ = command.q_rad;
  const Eigen::VectorXd qd =
      command.qd_rad_s.size() ? command.qd_rad_s : Eigen::VectorXd::Zero(command.q_rad.size());
  if (!connection_->send_target(command.q_rad, qd)) {
    return enter_fault(link_error(name(), "abb", "the EgmSensor target could not be sent"));
  }
  return Result::ok();
}

double AbbArm::seconds_since_update() const { return connection_->seconds_since_update(); }

AbbForceSensor::AbbForceSensor(std::string name, std::shared_ptr<AbbConnection> connection)
    : ForceSensor(std::move(name)), connection_(std::move(connection)) {}

Result AbbForceSensor::on_configure() {
  if (Result r = connection_->open(); !r) return r;
  AbbState s;
  connection_->latest(s);
  if (!s.force_active || !s.has_force) {
    return Result::error(
        ErrorKind::connection,
        fmt::format("{} (abb): the robot sends no measured force (EGM measuredForce {}): it "
                    "needs the Force Control option active on the IRC5; or give "
                    "devices.{}.backend a sensor of its own (serial, mock)",
                    name(), s.has_force ? "with fcActive false" : "absent", name()));
  }
  return Result::ok();
}

Result AbbForceSensor::on_cleanup() {
  connection_->close();
  return Result::ok();
}

Result AbbForceSensor::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  AbbState s;
  connection_->latest(s);
  out.t_s = s.t_s;
  out.force_N = s.force.head<3>();
  out.torque_Nm = s.force.tail<3>();
  if (state() == LifecycleState::active && !(s.force_active && s.has_force)) {
    return enter_fault(Result::error(
        ErrorKind::fault,
        fmt::format("{} (abb): the robot stopped sending its measured force (fcActive false)",
                    name())));
  }
  return Result::ok();
}

double AbbForceSensor::seconds_since_update() const { return connection_->seconds_since_update(); }

}  // namespace testbed::hal::abb
