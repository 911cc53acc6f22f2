#include "hal/sim/sim_devices.h"

#include <algorithm>

#include <fmt/format.h>

namespace testbed::hal::sim {

using testbed::sim::SimError;

SimArm::SimArm(std::string name, std::shared_ptr<testbed::sim::World> world,
               const SimCellSpec& spec)
    : Arm(std::move(name)), world_(std::move(world)), period_s_(spec.control_period_s) {
  const mjModel* m = world_->model();
  const auto n = static_cast<Eigen::Index>(spec.arm_joints.size());
  info_.joint_names = spec.arm_joints;
  info_.q_min_rad.resize(n);
  info_.q_max_rad.resize(n);
  const std::vector<double> speeds = world_->custom_numeric("max_joint_speed_rad_s");
  if (static_cast<Eigen::Index>(speeds.size()) != n) {
    throw SimError(fmt::format("{}: max_joint_speed_rad_s has {} values for {} joints",
                               world_->source(), speeds.size(), n));
  }
  info_.max_joint_speed_rad_s = Eigen::Map<const Eigen::VectorXd>(speeds.data(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& joint = spec.arm_joints[static_cast<size_t>(i)];
    const int j = world_->id(mjOBJ_JOINT, joint);
    qpos_adr_.push_back(m->jnt_qposadr[j]);
    dof_adr_.push_back(m->jnt_dofadr[j]);
    const int a = world_->id(mjOBJ_ACTUATOR, joint);
    // The servo law above needs a PD actuator: gain kp, bias [0, -kp, -kv].
    if (m->actuator_biastype[a] != mjBIAS_AFFINE ||
        m->actuator_biasprm[a * mjNBIAS + 1] != -m->actuator_gainprm[a * mjNGAIN]) {
      throw SimError(
          fmt::format("{}: actuator '{}' is not a PD servo (general, gainprm kp, "
                      "biasprm 0 -kp -kv)",
                      world_->source(), joint));
    }
    actuator_id_.push_back(a);
    info_.q_min_rad[i] = m->jnt_range[2 * j];
    info_.q_max_rad[i] = m->jnt_range[2 * j + 1];
  }
  base_site_ = world_->id(mjOBJ_SITE, spec.base_site);
  tool0_site_ = world_->id(mjOBJ_SITE, spec.tool0_site);
  refresh_state();
  hold_here();
}

void SimArm::refresh_state() {
  const mjData* d = world_->data();
  const auto n = static_cast<Eigen::Index>(qpos_adr_.size());
  state_.t_s = d->time;
  state_.q_rad.resize(n);
  state_.qd_rad_s.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    state_.q_rad[i] = d->qpos[qpos_adr_[static_cast<size_t>(i)]];
    state_.qd_rad_s[i] = d->qvel[dof_adr_[static_cast<size_t>(i)]];
  }
  state_.X_base_tool0 =
      world_->site_pose_W(base_site_).inverse() * world_->site_pose_W(tool0_site_);
}

void SimArm::hold_here() {
  target_start_rad_ = state_.q_rad;
  target_end_rad_ = state_.q_rad;
  target_qd_rad_s_ = Eigen::VectorXd::Zero(state_.q_rad.size());
}

Result SimArm::on_activate() {
  refresh_state();
  hold_here();
  return Result::ok();
}

Result SimArm::on_deactivate() {
  // Like a real controller stopping: hold the current position (the servo stays on).
  refresh_state();
  hold_here();
  return Result::ok();
}

Result SimArm::read(ArmState& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  out = state_;
  return Result::ok();
}

Result SimArm::write(const ArmCommand& command) {
  if (Result r = refuse_unless_active("write"); !r) return r;
  if (Result r = check_command(command, target_end_rad_, period_s_); !r) {
    hold_here();
    return enter_fault(r);
  }
  target_start_rad_ = target_end_rad_;
  target_end_rad_ = command.q_rad;
  target_qd_rad_s_ =
      command.qd_rad_s.size() ? command.qd_rad_s : Eigen::VectorXd::Zero(command.q_rad.size());
  return Result::ok();
}

void SimArm::apply_servo(double fraction) {
  const mjModel* m = world_->model();
  mjData* d = world_->mutable_data();
  for (size_t i = 0; i < actuator_id_.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const int a = actuator_id_[i];
    const int dof = dof_adr_[i];
    // Position target interpolated across the period (as servoj does), velocity feed-forward
    // folded into the PD actuator (force = kp ctrl - kp q - kv qd, clamped to its force range):
    // kp (q* + kv/kp qd* - q) - kv qd = kp e + kv e_dot.
    const double target =
        target_start_rad_[k] + fraction * (target_end_rad_[k] - target_start_rad_[k]);
    const double kp = m->actuator_gainprm[a * mjNGAIN];
    const double kv = -m->actuator_biasprm[a * mjNBIAS + 2];
    d->ctrl[a] = target + (kp > 0 ? kv / kp : 0.0) * target_qd_rad_s_[k];
    // Gravity and Coriolis compensation, as the real controller's dynamic model provides.
    d->qfrc_applied[dof] = d->qfrc_bias[dof];
  }
}

void SimArm::end_of_tick() { refresh_state(); }

SimContactForceSensor::SimContactForceSensor(std::string name,
                                             std::shared_ptr<testbed::sim::World> world,
                                             int body_id)
    : ForceSensor(std::move(name)), world_(std::move(world)), body_id_(body_id) {}

Result SimContactForceSensor::read(ForceReading& out) {
  if (state() == LifecycleState::unconfigured) {
    return Result::error(ErrorKind::refused, name() + ": read before configure");
  }
  out.t_s = world_->time_s();
  out.force_N = Eigen::Vector3d(0.0, 0.0, world_->contact_normal_force_on_body_N(body_id_));
  out.torque_Nm.setZero();
  return Result::ok();
}

SimClock::SimClock(std::shared_ptr<testbed::sim::World> world, double period_s, int substeps)
    : world_(std::move(world)), period_s_(period_s), substeps_(substeps) {}

Result SimClock::wait_for_tick() {
  const int disable_flags = world_->model()->opt.disableflags;
  try {
    for (int i = 0; i < substeps_; ++i) {
      // Sensors only where a listener reads them after this step (the last step's listeners
      // read forward()'s, below): the IRB120's wrist F/T costs a tenth of a step.
      const bool sensors_read =
          i + 1 < substeps_ && std::any_of(sensor_readers_.begin(), sensor_readers_.end(),
                                           [](const auto& r) { return r(); });
      world_->set_disable_flags(sensors_read ? disable_flags : (disable_flags | mjDSBL_SENSOR));
      world_->step1();
      if (arm_) arm_->apply_servo(static_cast<double>(i + 1) / substeps_);
      world_->step2();
      world_->set_disable_flags(disable_flags);
      // The last step's listeners run after the refresh below, so the sample at the end of
      // the period sees the same instant as the arm state. (In between, a sensor that reads
      // accelerations sees them from the start of its step: half a physics step off.)
      if (i + 1 < substeps_) {
        for (auto& l : step_listeners_) l();
      }
    }
    // mj_step2 leaves positions integrated but kinematics from before: refresh them so the
    // state, sites and contacts all belong to the same instant.
    world_->forward();
    for (auto& l : step_listeners_) l();
  } catch (const SimError& e) {
    world_->set_disable_flags(disable_flags);
    return Result::error(ErrorKind::fault, e.what());
  }
  if (arm_) arm_->end_of_tick();
  for (auto& o : observers_) o(*world_);
  return Result::ok();
}

}  // namespace testbed::hal::sim
