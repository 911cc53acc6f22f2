#include "virtual/ur/motion_interpreter.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace testbed::virtual_peer::ur {

namespace urs = protocols::urscript;

namespace {

// qd ramps towards `target` by at most a * dt per cycle.
Eigen::VectorXd ramp(const Eigen::VectorXd& qd, const Eigen::VectorXd& target, double a,
                     double dt) {
  Eigen::VectorXd out = qd;
  for (Eigen::Index i = 0; i < qd.size(); ++i) {
    const double step = std::clamp(target[i] - qd[i], -a * dt, a * dt);
    out[i] = qd[i] + step;
  }
  return out;
}

}  // namespace

MotionInterpreter::MotionInterpreter(urs::ControlProgramOptions options,
                                     Eigen::VectorXd q_start_rad, double cycle_s)
    : options_(options),
      cycle_s_(cycle_s),
      q_set_(std::move(q_start_rad)),
      qd_set_(Eigen::VectorXd::Zero(q_set_.size())) {}

InterpreterOutput MotionInterpreter::step(const ProgramRegisters& r, double speed_scaling,
                                          const Eigen::VectorXd& q_measured_rad) {
  InterpreterOutput out;
  const double dt = cycle_s_;
  const double scaled_dt = dt * std::clamp(speed_scaling, 0.0, 1.0);
  if (finished_) {
    qd_set_ =
        ramp(qd_set_, Eigen::VectorXd::Zero(qd_set_.size()), options_.stop_acceleration_rad_s2, dt);
    q_set_ += qd_set_ * dt;
    out.q_set_rad = q_set_;
    out.qd_set_rad_s = qd_set_;
    out.status = urs::Status::watchdog;
    return out;
  }
  // The watchdog, as the script counts it: controller time since the counter last changed.
  if (first_cycle_ || r.watchdog_counter != last_counter_) {
    quiet_s_ = 0.0;
    last_counter_ = r.watchdog_counter;
    first_cycle_ = false;
  } else {
    quiet_s_ += dt;
  }
  if (quiet_s_ > options_.watchdog_s) {
    finished_ = true;
    have_segment_ = false;
    teaching_ = false;
    return step(r, speed_scaling, q_measured_rad);
  }

  const Eigen::Map<const Eigen::VectorXd> q_arg(r.args.data(), 6);
  switch (static_cast<urs::Command>(r.command)) {
    case urs::Command::servoj: {
      const double t = r.args[6], lookahead = r.args[7], gain = r.args[8];
      if (!(lookahead >= 0.03 && lookahead <= 0.2) || !(gain >= 100.0 && gain <= 2000.0) ||
          !(t > 0.0 && t < 10.0) || !q_arg.allFinite()) {
        out.error = fmt::format(
            "servoj: arguments out of range (t {} s, lookahead {} s in 0.03-0.2, gain {} in "
            "100-2000)",
            t, lookahead, gain);
        break;
      }
      std::array<double, 6> target;
      std::copy(r.args.begin(), r.args.begin() + 6, target.begin());
      if (!have_segment_ || target != last_servo_target_) {
        segment_start_ = q_set_;
        segment_end_ = q_arg;
        segment_time_s_ = t;
        segment_elapsed_s_ = 0.0;
        have_segment_ = true;
        last_servo_target_ = target;
      }
      segment_elapsed_s_ = std::min(segment_elapsed_s_ + scaled_dt, segment_time_s_);
      const double s = segment_elapsed_s_ / segment_time_s_;
      const Eigen::VectorXd q_next = segment_start_ + s * (segment_end_ - segment_start_);
      qd_set_ = (q_next - q_set_) / dt;
      q_set_ = q_next;
      break;
    }
    case urs::Command::speedj: {
      have_segment_ = false;
      const double a = r.args[6];
      if (!(a > 0.0) || !q_arg.allFinite()) {
        out.error = fmt::format("speedj: acceleration {} must be > 0", a);
        break;
      }
      qd_set_ = ramp(qd_set_, q_arg * std::clamp(speed_scaling, 0.0, 1.0), a, dt);
      q_set_ += qd_set_ * dt;
      break;
    }
    case urs::Command::stopj: {
      have_segment_ = false;
      const double a = r.args[6] > 0.0 ? r.args[6] : options_.stop_acceleration_rad_s2;
      qd_set_ = ramp(qd_set_, Eigen::VectorXd::Zero(qd_set_.size()), a, dt);
      q_set_ += qd_set_ * dt;
      break;
    }
    case urs::Command::teach_on:
      teaching_ = true;
      [[fallthrough]];
    case urs::Command::teach_off:
      if (static_cast<urs::Command>(r.command) == urs::Command::teach_off) teaching_ = false;
      [[fallthrough]];
    default:
      have_segment_ = false;
      if (teaching_) {
        q_set_ = q_measured_rad;
        qd_set_.setZero();
      } else {
        // sync(): the set point holds (a moving set point keeps its speed only under speedj).
        qd_set_.setZero();
      }
      break;
  }
  out.q_set_rad = q_set_;
  out.qd_set_rad_s = qd_set_;
  out.teach_mode = teaching_;
  out.status = teaching_ ? urs::Status::teaching : urs::Status::ready;
  return out;
}

}  // namespace testbed::virtual_peer::ur
