#include "tasks/force_task.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "controllers/joint_trajectory.h"
#include "outputs/csv_writer.h"
#include "tasks/force_log.h"
#include "tasks/tool_axis_press.h"

namespace testbed::tasks {

namespace {

double call_or_nan(const std::function<double()>& f) { return f ? f() : kNaN; }

// The last few measured axis positions, newest first (at(0)); before enough cycles, the oldest.
class MotionHistory {
 public:
  explicit MotionHistory(size_t size) : values_(size, 0.0) {}
  void push(double x) {
    if (count_ == 0) std::fill(values_.begin(), values_.end(), x);
    head_ = (head_ + 1) % values_.size();
    values_[head_] = x;
    ++count_;
  }
  double at(int age) const {
    const size_t a = std::min(static_cast<size_t>(age), values_.size() - 1);
    return values_[(head_ + values_.size() - a) % values_.size()];
  }

 private:
  std::vector<double> values_;
  size_t head_ = 0;
  size_t count_ = 0;
};

}  // namespace

void record_control_update(ForceRunMetrics& metrics, double t_s, double reference_N,
                           double measured_N, double true_N, double velocity_m_s,
                           const controllers::force::ForceControllerDiagnostics& diag,
                           double solve_us) {
  metrics.solve_time_sum_us += solve_us;
  metrics.solve_time_max_us = std::max(metrics.solve_time_max_us, solve_us);
  ++metrics.solve_count;
  if (!diag.qp_converged) ++metrics.qp_not_converged;
  ForceTrace& tr = metrics.trace;
  tr.t_s.push_back(t_s);
  tr.reference_N.push_back(reference_N);
  tr.measured_N.push_back(measured_N);
  tr.true_N.push_back(true_N);
  tr.velocity_m_s.push_back(velocity_m_s);
  tr.stiffness_estimate_N_m.push_back(diag.stiffness_estimate_N_m);
  tr.damping_estimate_N_s_m.push_back(diag.damping_estimate_N_s_m);
}

const char* to_string(ForcePhase p) {
  switch (p) {
    case ForcePhase::move_home:
      return "move_home";
    case ForcePhase::tare:
      return "tare";
    case ForcePhase::approach:
      return "approach";
    case ForcePhase::force_control:
      return "force_control";
    case ForcePhase::retract:
      return "retract";
  }
  return "?";
}

namespace {

// The force task's phases, one cycle at a time.
class ForcePlan final : public CyclePlan {
 public:
  ForcePlan(kinematics::RobotSpec robot, tool::ToolModel tool,
            std::unique_ptr<controllers::PoseTracker> tracker,
            std::unique_ptr<controllers::force::ForceController> controller,
            ForceReferenceProfile reference, ForceTaskSettings settings, ForceGroundTruth truth,
            double duration_cap_s, ForceRunMetrics& metrics)
      : robot_(std::move(robot)),
        tool_(std::move(tool)),
        tracker_(std::move(tracker)),
        controller_(std::move(controller)),
        reference_(std::move(reference)),
        settings_(std::move(settings)),
        truth_(std::move(truth)),
        duration_cap_s_(duration_cap_s),
        metrics_(metrics) {}

  std::vector<std::string> log_columns() const override {
    return force_log_columns(robot_.joint_names);
  }

  std::optional<RunEnd> begin(hal::Rig& rig, const hal::ArmState& state, double t_s) override {
    const ForceTaskSettings& settings = settings_;
    const hal::ForceSensor* loop_sensor = rig.force_sensor(settings.loop_sensor);
    if (!loop_sensor) {
      return RunEnd{RunStatus::hardware_fault,
                    fmt::format("the rig has no force sensor '{}'", settings.loop_sensor),
                    {}};
    }
    q_cmd_ = state.q_rad;
    qd_cmd_ = Eigen::VectorXd::Zero(q_cmd_.size());
    enter(ForcePhase::move_home, t_s);
    home_move_.emplace(state.q_rad, settings.home_q_rad, robot_.max_joint_speed_rad_s,
                       settings.home_speed_fraction);
    // The tool axis: the tip frame at the home pose; s (m) is the reference position along its
    // z axis (positive = towards the surface).
    press_.set_axis(robot_.chain.tool_pose(settings.home_q_rad, tool_.X_tool0_tip));
    latency_cycles_ =
        static_cast<int>(std::lround(loop_sensor->info().latency_s / rig.clock().period_s()));
    motion_history_.emplace(static_cast<size_t>(latency_cycles_) + 2);
    return std::nullopt;
  }

  CycleStep step(const CycleInput& in) override {
    CycleStep result;
    const scenario::ForceTaskConfig& cfg = settings_.config;
    ForceRunMetrics& metrics = metrics_;
    const double t = in.t_s;
    const double dt = in.dt_s;
    const hal::ArmState& state = *in.arm;
    loop_reading_ = *in.sensor(settings_.loop_sensor);
    const double force_N = loop_reading_.force_N.z() - metrics.tare_offset_N;
    force_N_ = force_N;
    // The truth is tared like the reading (the wrist sensor carries the probe's weight): the
    // true contact force, whatever the sensor's frame holds at rest.
    const double true_raw_N = call_or_nan(truth_.loop_force_N);
    true_N_ = true_raw_N - metrics.true_tare_offset_N;
    X_base_tip_ = state.X_base_tool0 * tool_.X_tool0_tip;
    x_meas_m_ = press_.measured_m(X_base_tip_);
    const double t_phase = t - t_phase_start_;
    motion_history_->push(x_meas_m_);
    ++metrics.cycles;
    if (phase_ >= ForcePhase::tare) {
      metrics.force_max_measured_N = std::max(metrics.force_max_measured_N, force_N);
      if (truth_.loop_force_N) {
        metrics.force_max_true_N = std::isnan(metrics.force_max_true_N)
                                       ? true_N_
                                       : std::max(metrics.force_max_true_N, true_N_);
      }
    }

    // Phase transitions and the reference along the axis for this cycle.
    joint_space_ = false;
    reference_N_ = kNaN;
    qp_iterations_ = 0;
    // Each phase may hand over to the next within the cycle, so no cycle is spent idle.
    if (phase_ == ForcePhase::move_home) {
      if (t_phase < home_move_->duration_s() - 1e-9) {
        const controllers::JointSetpoint sp = home_move_->at(t_phase + dt);
        q_cmd_ = sp.q_rad;
        qd_cmd_ = sp.qd_rad_s;
        joint_space_ = true;
      } else {
        tracker_->reset(settings_.home_q_rad);
        enter(ForcePhase::tare, t);
      }
    }
    if (phase_ == ForcePhase::tare) {
      press_.u_m_s = 0.0;
      if (const auto tare = press_.add_tare_reading(t - t_phase_start_, cfg.tare_s,
                                                    loop_reading_.force_N.z(), true_raw_N, 0.0)) {
        metrics.tare_offset_N = tare->offset_N;
        metrics.true_tare_offset_N = tare->true_offset_N;
        enter(ForcePhase::approach, t);
      }
    }
    if (phase_ == ForcePhase::approach) {
      const double tared_N = loop_reading_.force_N.z() - metrics.tare_offset_N;
      if (press_.touched(tared_N, cfg.contact_threshold_N)) {
        metrics.t_contact_s = t;
        metrics.approach_travel_m = press_.s_ref_m;
        x_contact_m_ = x_meas_m_;
        // The reference stays where it is (ahead of the measured tool by the servo's lag):
        // pulling it back to the measured position would make the tracker retract under the
        // new controller's feet. The controller starts from rest.
        controller_->reset();
        enter(ForcePhase::force_control, t);
        metrics.t_control_start_s = t;
      } else if (press_.s_ref_m > cfg.approach_max_travel_m) {
        result.end = safety_stop_end("no_surface", t,
                                     fmt::format("no contact after {:.1f} mm along the tool axis "
                                                 "(threshold {} N)",
                                                 press_.s_ref_m * 1e3, cfg.contact_threshold_N));
        return result;
      } else {
        press_.u_m_s = cfg.approach_speed_m_s;
      }
    }
    if (phase_ == ForcePhase::force_control) {
      const double t_control = t - metrics.t_control_start_s;
      if (t_control >= cfg.control_s - 1e-9) {
        // Back to retract_m above the surface, wherever the pressed tool is now.
        retract_from_m_ = std::min(press_.s_ref_m, x_contact_m_);
        enter(ForcePhase::retract, t);
      } else {
        reference_N_ = reference_.at(t_control);
        controllers::force::ForceMeasurement m;
        m.force_N = force_N;
        m.has_motion = true;
        // The motion that goes with the force reading is as old as the reading (the sensor's
        // latency): the RLS regressor of the impedance controller pairs them.
        const double x_m = motion_history_->at(latency_cycles_);
        const double x_before_m = motion_history_->at(latency_cycles_ + 1);
        m.position_m = x_m - x_contact_m_;
        m.velocity_m_s = (x_m - x_before_m) / dt;
        const auto t0 = std::chrono::steady_clock::now();
        const controllers::force::ForceCommand cmd = controller_->update(m, {reference_N_}, dt);
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count();
        diag_ = controller_->diagnostics();
        qp_iterations_ = diag_.qp_iterations;
        press_.u_m_s = cmd.velocity_m_s;
        record_control_update(metrics, t_control, reference_N_, force_N, true_N_, press_.u_m_s,
                              diag_, us);
      }
    }
    if (phase_ == ForcePhase::retract) {
      press_.u_m_s = -cfg.retract_speed_m_s;
      if (retract_from_m_ - press_.s_ref_m >= cfg.retract_m - 1e-12) {
        result.end = retracted(cfg);
        return result;
      }
    }

    // Joint command: the tool reference moves by u dt along the axis (the value commanded
    // now is where the tool should be one period later).
    if (!joint_space_) {
      const std::optional<double> floor_m =
          phase_ == ForcePhase::retract ? std::optional<double>(retract_from_m_ - cfg.retract_m)
                                        : std::nullopt;
      if (auto end = press_.track(*tracker_, dt, t, floor_m)) {
        result.end = std::move(end);
        return result;
      }
      const controllers::TrackerOutput& out = press_.tracker_output();
      if (out.speed_scale < 1.0) ++metrics.speed_limited_cycles;
      q_cmd_ = out.q_cmd_rad;
      qd_cmd_ = out.qd_cmd_rad_s;
    }
    result.command = {q_cmd_, qd_cmd_};
    // While retracting after a force stop the force is already known to be high: the force
    // check would only stop the retract.
    result.checked_force_N =
        (phase_ == ForcePhase::retract || phase_ == ForcePhase::move_home) ? 0.0 : force_N;
    return result;
  }

  bool react_to(const SafetyViolation& v, const CycleInput& in, CycleStep& step) override {
    if (v.check != "tool_force") return false;
    const scenario::ForceTaskConfig& cfg = settings_.config;
    // Force over the limit: stop pressing, retract from where the tool is now.
    force_violation_ = v;
    // From the measured tool when the reference has run ahead of it (a loop pushing into the
    // surface): backing off starts at once.
    press_.back_off_from(x_meas_m_);
    retract_from_m_ =
        std::isnan(metrics_.t_contact_s) ? press_.s_ref_m : std::min(press_.s_ref_m, x_contact_m_);
    enter(ForcePhase::retract, in.t_s);
    press_.u_m_s = -cfg.retract_speed_m_s;
    press_.hold(*tracker_, in.dt_s);
    q_cmd_ = press_.tracker_output().q_cmd_rad;
    qd_cmd_ = press_.tracker_output().qd_cmd_rad_s;
    step.command = {q_cmd_, qd_cmd_};
    return true;
  }

  void record(const CycleInput& in, const CycleStep&, std::vector<double>& row) override {
    if (metrics_.cycles % in.log_every_n_cycles != 0) return;
    const bool controlling = phase_ == ForcePhase::force_control;
    PressLogValues v;
    v.phase = static_cast<double>(phase_);
    v.reference_N = reference_N_;
    v.force_N = phase_ >= ForcePhase::approach ? force_N_ : loop_reading_.force_N.z();
    v.true_N = true_N_;
    if (controlling) {
      v.stiffness_estimate_N_m = diag_.stiffness_estimate_N_m;
      v.damping_estimate_N_s_m = diag_.damping_estimate_N_s_m;
      v.offset_estimate_N = diag_.offset_estimate_N;
    }
    v.qp_iterations = static_cast<double>(qp_iterations_);
    v.plate_true_N = call_or_nan(truth_.plate_force_N);
    v.wrist_true_N = call_or_nan(truth_.wrist_force_N);
    v.joint_space = joint_space_;
    press_.log_row(in, v, x_meas_m_, q_cmd_, X_base_tip_.translation(), row);
  }

  std::optional<RunEnd> on_stop_request(const CycleInput& in) override {
    if (interrupted_at_s_) return std::nullopt;
    // Pressing on a fragile sensor, the safe stop lifts the tool first (as after a force
    // stop); before the approach there is nothing to lift.
    if (phase_ == ForcePhase::approach || phase_ == ForcePhase::force_control) {
      interrupted_at_s_ = in.t_s;
      press_.back_off_from(x_meas_m_);
      retract_from_m_ = std::isnan(metrics_.t_contact_s) ? press_.s_ref_m
                                                         : std::min(press_.s_ref_m, x_contact_m_);
      enter(ForcePhase::retract, in.t_s);
      return std::nullopt;
    }
    if (phase_ != ForcePhase::retract) {
      return RunEnd{RunStatus::interrupted, fmt::format("interrupted at t={:.3f} s", in.t_s), {}};
    }
    interrupted_at_s_ = in.t_s;
    return std::nullopt;
  }

  std::optional<RunEnd> after_cycle(const CycleInput&) override { return std::nullopt; }
  double expected_end_s() const override { return duration_cap_s_; }

  void finish(const RunOutcome& outcome) override {
    finish_phases(metrics_.phases, metrics_.t_end_s, outcome);
  }

 private:
  void enter(ForcePhase p, double t_s) {
    phase_ = p;
    t_phase_start_ = t_s;
    if (!metrics_.phases.empty()) metrics_.phases.back().t_end_s = t_s;
    metrics_.phases.push_back({to_string(p), t_s, t_s});
  }

  // The retract reached retract_m above the surface: how the run ends depends on why it
  // retracted.
  RunEnd retracted(const scenario::ForceTaskConfig& cfg) const {
    if (force_violation_) {
      return {RunStatus::safety_stop,
              fmt::format("safety stop (tool_force) at t={:.3f} s: {}; retracted "
                          "to {:.1f} mm above the surface",
                          force_violation_->t_s, force_violation_->message, cfg.retract_m * 1e3),
              force_violation_};
    }
    if (interrupted_at_s_) {
      return {RunStatus::interrupted,
              fmt::format("interrupted at t={:.3f} s; retracted to {:.1f} mm above the surface",
                          *interrupted_at_s_, cfg.retract_m * 1e3),
              {}};
    }
    return {RunStatus::completed, "completed", {}};
  }

  kinematics::RobotSpec robot_;
  tool::ToolModel tool_;
  std::unique_ptr<controllers::PoseTracker> tracker_;
  std::unique_ptr<controllers::force::ForceController> controller_;
  ForceReferenceProfile reference_;
  ForceTaskSettings settings_;
  ForceGroundTruth truth_;
  double duration_cap_s_;
  ForceRunMetrics& metrics_;
  std::optional<controllers::JointTrajectory> home_move_;
  std::optional<MotionHistory> motion_history_;
  ToolAxisPress press_;  // tare, contact, the reference along the tool axis, the tracker
  int latency_cycles_ = 0;
  ForcePhase phase_ = ForcePhase::move_home;
  double t_phase_start_ = 0.0;
  Eigen::VectorXd q_cmd_, qd_cmd_;
  double x_contact_m_ = 0.0;  // measured axis position at contact
  double retract_from_m_ = 0.0;
  std::optional<SafetyViolation> force_violation_;
  std::optional<double> interrupted_at_s_;  // Ctrl-C: retract, then end as interrupted
  // This cycle's values, shared by step, react_to and record.
  hal::ForceReading loop_reading_;
  double force_N_ = 0.0, true_N_ = kNaN, x_meas_m_ = 0.0;
  Eigen::Isometry3d X_base_tip_ = Eigen::Isometry3d::Identity();
  bool joint_space_ = false;
  double reference_N_ = kNaN;
  int qp_iterations_ = 0;
  controllers::force::ForceControllerDiagnostics diag_;
};

}  // namespace

std::unique_ptr<CyclePlan> make_force_plan(
    kinematics::RobotSpec robot, tool::ToolModel tool,
    std::unique_ptr<controllers::PoseTracker> tracker,
    std::unique_ptr<controllers::force::ForceController> controller,
    ForceReferenceProfile reference, ForceTaskSettings settings, ForceGroundTruth truth,
    double duration_cap_s, ForceRunMetrics& metrics) {
  return std::make_unique<ForcePlan>(
      std::move(robot), std::move(tool), std::move(tracker), std::move(controller),
      std::move(reference), std::move(settings), std::move(truth), duration_cap_s, metrics);
}

}  // namespace testbed::tasks
