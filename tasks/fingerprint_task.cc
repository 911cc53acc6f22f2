#include "tasks/fingerprint_task.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include "controllers/joint_trajectory.h"
#include "controllers/time_scaling.h"
#include "tasks/force_log.h"
#include "tasks/tool_axis_press.h"

namespace testbed::tasks {

namespace {

Eigen::Matrix3d tool_rotation(const Eigen::Vector3d& r_rad) {
  return (Eigen::AngleAxisd(r_rad.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(r_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r_rad.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

class FingerprintPlan final : public CyclePlan {
 public:
  FingerprintPlan(kinematics::RobotSpec robot, tool::ToolModel tool,
                  std::unique_ptr<controllers::PoseTracker> tracker,
                  std::unique_ptr<controllers::force::ForceController> controller,
                  FingerprintTaskSettings settings, FingerprintTruth truth, double duration_cap_s,
                  FingerprintRunMetrics& metrics)
      : robot_(std::move(robot)),
        tool_(std::move(tool)),
        tracker_(std::move(tracker)),
        controller_(std::move(controller)),
        settings_(std::move(settings)),
        truth_(std::move(truth)),
        duration_cap_s_(duration_cap_s),
        metrics_(metrics) {}

  std::vector<std::string> log_columns() const override {
    return force_log_columns(robot_.joint_names);
  }

  std::optional<RunEnd> begin(hal::Rig& rig, const hal::ArmState& state, double t_s) override {
    if (!rig.force_sensor(settings_.loop_sensor)) {
      return RunEnd{RunStatus::hardware_fault,
                    fmt::format("the rig has no force sensor '{}'", settings_.loop_sensor),
                    {}};
    }
    fingerprint_ = rig.fingerprint();
    if (!fingerprint_ && settings_.program.captures_expected > 0) {
      return RunEnd{RunStatus::hardware_fault, "the rig has no fingerprint sensor device", {}};
    }
    q_cmd_ = state.q_rad;
    qd_cmd_ = Eigen::VectorXd::Zero(q_cmd_.size());
    metrics_.t_program_start_s = t_s;
    start_phase(0, t_s);
    return std::nullopt;
  }

  CycleStep step(const CycleInput& in) override {
    CycleStep result;
    const scenario::FingerprintTaskConfig& cfg = settings_.config;
    FingerprintRunMetrics& metrics = metrics_;
    const double t = in.t_s, dt = in.dt_s;
    ++metrics.cycles;
    const hal::ForceReading& reading = *in.sensor(settings_.loop_sensor);
    raw_force_N_ = reading.force_N.z();
    X_base_tip_ = in.arm->X_base_tool0 * tool_.X_tool0_tip;
    force_N_ = raw_force_N_ - tare_N_;
    if (compensating_) {
      // The sensor reads +F along z pressed, -m g hanging: the model's convention
      // (sensing/gravity_compensation.h: F = b + m g_s) is its negative.
      const sensing::Wrench c = metrics.calibration->compensation.compensate(
          in.arm->X_base_tool0.linear(), {-reading.force_N, -reading.torque_Nm});
      force_N_ = -c.force_n.z();
    }
    joint_space_ = false;
    reference_N_ = kNaN;
    press_.u_m_s = 0.0;
    const ProgramPhase* ph = current();
    true_N_ = (ph && truth_.contact_force_N) ? truth_.contact_force_N(ph->sensor) : kNaN;
    const bool on_sensor =
        ph && (ph->kind == ProgramPhase::Kind::press || ph->kind == ProgramPhase::Kind::offset ||
               ph->kind == ProgramPhase::Kind::release ||
               (ph->kind == ProgramPhase::Kind::approach && tared_));
    if (on_sensor) metrics.force_max_measured_N = std::max(metrics.force_max_measured_N, force_N_);

    // Each phase may hand over to the next within the cycle.
    for (int guard = 0; guard < 4 && !aborting_; ++guard) {
      ph = current();
      if (!ph) {
        result.end = RunEnd{RunStatus::completed, "completed", {}};
        return result;
      }
      const double t_phase = t - t_phase_start_;
      bool done = false;
      switch (ph->kind) {
        case ProgramPhase::Kind::joint_move:
          if (t_phase < move_->duration_s() - 1e-9) {
            const controllers::JointSetpoint sp = move_->at(t_phase + dt);
            q_cmd_ = sp.q_rad;
            qd_cmd_ = sp.qd_rad_s;
            joint_space_ = true;
          } else {
            tracker_->reset(ph->q_goal_rad);
            press_.set_axis(ph->X_base_tip_goal);
            done = true;
          }
          break;
        case ProgramPhase::Kind::approach:
          // The offset is taken once at each stop over a sensor (after the move there, when the
          // arm is still): a press repeated from the release keeps it, as the sensor's bias and
          // the probe's weight along its axis are the same at the same pose.
          if (!tared_ && (has_tare_ || compensating_)) tared_ = true;
          if (!tared_) {
            if (const auto tare = press_.add_tare_reading(t_phase, cfg.tare_s, raw_force_N_, kNaN,
                                                          raw_force_N_)) {
              tare_N_ = tare->offset_N;
              tared_ = true;
              has_tare_ = true;
              force_N_ = raw_force_N_ - tare_N_;
            }
            break;
          }
          if (press_.touched(force_N_, cfg.contact_threshold_N)) {
            // Re-base the axis at the contact: offsets turn the probe about its tip.
            press_.set_axis(press_.axis() * Eigen::Translation3d(0.0, 0.0, press_.s_ref_m));
            x_prev_m_ = 0.0;
            controller_->reset();
            metrics.presses.back().t_contact_s = t;
            done = true;
          } else if (press_.s_ref_m > cfg.approach_height_m + cfg.approach_max_travel_m) {
            return stop(result, "no_surface", t,
                        fmt::format("{}: no contact on {} after {:.1f} mm along the tool axis",
                                    ph->step, sensor_name(*ph), press_.s_ref_m * 1e3));
          } else {
            press_.u_m_s = ph->speed_m_s;
          }
          break;
        case ProgramPhase::Kind::press: {
          press_reference_N_ = ph->force_N;
          control(in, ph->force_N);
          if (!ph->until_capture) {
            done = t_phase >= ph->hold_s - 1e-9;
            break;
          }
          // Settled: the mean over the last capture_settle_s within the band and no reading in
          // it off by more than three bands (the mean, as the sensor's noise is larger than a
          // tight band; the bound, so a swing through the band does not count).
          const double band_N = cfg.capture_band_percent / 100.0 * ph->force_N;
          settle_window_.push_back(force_N_);
          const size_t window =
              std::max<size_t>(1, static_cast<size_t>(std::lround(cfg.capture_settle_s / dt)));
          while (settle_window_.size() > window) settle_window_.pop_front();
          bool settled = settle_window_.size() == window;
          double mean_N = 0.0;
          for (double f : settle_window_) {
            mean_N += f / static_cast<double>(window);
            settled = settled && std::abs(f - ph->force_N) <= 3.0 * band_N;
          }
          if (settled && std::abs(mean_N - ph->force_N) <= band_N) {
            bool present = false;
            if (hal::Result r = fingerprint_->finger_present(sensor_name(*ph), present); !r) {
              return stop(result, "fingerprint", t, fmt::format("{}: {}", ph->step, r.message));
            }
            if (present) {
              take_capture(*ph, t);
              done = !aborting_;
              break;
            }
          }
          if (t_phase > cfg.press_timeout_s) {
            return stop(result, "press_timeout", t,
                        fmt::format("{}: the force on {} did not settle within {} % of {} N in "
                                    "{} s (last {:.3f} N)",
                                    ph->step, sensor_name(*ph), cfg.capture_band_percent,
                                    ph->force_N, cfg.press_timeout_s, force_N_));
          }
          break;
        }
        case ProgramPhase::Kind::offset: {
          const controllers::Scaling sc =
              controllers::quintic_scaling(t_phase + dt, ph->duration_s);
          const Eigen::Matrix3d R_base_window =
              settings_.program.bench[static_cast<size_t>(ph->sensor)].X_base_window.linear();
          press_.mutable_axis().translation() =
              offset_start_.translation() + R_base_window * ph->p_window_offset_m * sc.s;
          press_.mutable_axis().linear() =
              offset_start_.linear() * tool_rotation(ph->rotation_tool_rad * sc.s);
          v_axis_ = R_base_window * ph->p_window_offset_m * sc.ds_dt;
          w_axis_ = offset_start_.linear() * ph->rotation_tool_rad * sc.ds_dt;
          control(in, press_reference_N_);
          const double error_N = (std::isnan(true_N_) ? force_N_ : true_N_) - press_reference_N_;
          if (ph->sliding) {
            metrics.offsets.sliding_N.push_back(error_N);
            metrics.offsets.sliding_reference_N.push_back(press_reference_N_);
          } else {
            metrics.offsets.rotating_N.push_back(error_N);
            metrics.offsets.rotating_reference_N.push_back(press_reference_N_);
          }
          done = t_phase + dt >= ph->duration_s - 1e-9;
          break;
        }
        case ProgramPhase::Kind::calibrate:
          // Still: the mean reading of the hold's second half is one sample.
          joint_space_ = true;
          qd_cmd_.setZero();
          if (t_phase >= ph->hold_s / 2.0) {
            ft_sum_.force_n += reading.force_N;
            ft_sum_.torque_nm += reading.torque_Nm;
            ++ft_count_;
          }
          if (t_phase >= ph->hold_s - 1e-9) {
            sensing::FtSample sample;
            sample.rotation_world_sensor = in.arm->X_base_tool0.linear();
            sample.force_n = -ft_sum_.force_n / static_cast<double>(std::max(1L, ft_count_));
            sample.torque_nm = -ft_sum_.torque_nm / static_cast<double>(std::max(1L, ft_count_));
            ft_samples_.push_back(sample);
            ft_sum_ = {};
            ft_count_ = 0;
            if (ph->last_calibration_pose) calibrate();
            done = true;
          }
          break;
        case ProgramPhase::Kind::release:
          press_.u_m_s = -ph->speed_m_s;
          if (press_.s_ref_m <= -cfg.approach_height_m + 1e-12) {
            metrics.presses.back().t_released_s = t;
            done = true;
          }
          break;
      }
      if (!done) break;
      start_phase(phase_index_ + 1, t);
      if (!current()) {
        result.end = RunEnd{RunStatus::completed, "completed", {}};
        return result;
      }
      // A joint move or a tare starts on the next cycle from this command.
      if (current()->kind == ProgramPhase::Kind::joint_move) break;
    }
    if (aborting_) {
      press_.u_m_s = -cfg.release_speed_m_s;
      if (press_.s_ref_m <= -cfg.approach_height_m + 1e-12) {
        result.end = std::move(abort_end_);
        return result;
      }
    }

    if (!joint_space_) {
      const bool floored =
          aborting_ || (current() && current()->kind == ProgramPhase::Kind::release);
      const std::optional<double> floor_m =
          floored ? std::optional<double>(-cfg.approach_height_m) : std::nullopt;
      // A tracker failure ends the run at once, wherever the probe is (arm held).
      if (auto end = press_.track(*tracker_, dt, t, floor_m, v_axis_, w_axis_)) {
        result.end = std::move(end);
        return result;
      }
      q_cmd_ = press_.tracker_output().q_cmd_rad;
      qd_cmd_ = press_.tracker_output().qd_cmd_rad_s;
    }
    v_axis_.setZero();
    w_axis_.setZero();
    result.command = {q_cmd_, qd_cmd_};
    ph = current();
    const bool checked = ph && ph->kind != ProgramPhase::Kind::joint_move && tared_ && !aborting_;
    result.checked_force_N = checked ? force_N_ : 0.0;
    if (checked && ph->kind != ProgramPhase::Kind::approach) {
      ContactTrace& tr = metrics.trace;
      tr.t_s.push_back(t);
      tr.reference_N.push_back(std::isnan(reference_N_) ? press_reference_N_ : reference_N_);
      tr.measured_N.push_back(force_N_);
      tr.true_N.push_back(true_N_);
    }
    return result;
  }

  bool react_to(const SafetyViolation& v, const CycleInput& in, CycleStep& step) override {
    if (v.check != "tool_force") return false;
    begin_abort(RunEnd{
        RunStatus::safety_stop,
        fmt::format("safety stop (tool_force) at t={:.3f} s: {}; retracted", v.t_s, v.message), v});
    press_.hold(*tracker_, in.dt_s);
    q_cmd_ = press_.tracker_output().q_cmd_rad;
    qd_cmd_ = press_.tracker_output().qd_cmd_rad_s;
    step.command = {q_cmd_, qd_cmd_};
    return true;
  }

  void record(const CycleInput& in, const CycleStep&, std::vector<double>& row) override {
    if (metrics_.cycles % in.log_every_n_cycles != 0) return;
    const ProgramPhase* ph = current();
    // force_log.h's layout; phase is ProgramPhase::Kind (0 move_to .. 4 release), no RLS or QP.
    PressLogValues v;
    v.phase = ph ? static_cast<double>(ph->kind) : -1.0;
    v.reference_N = reference_N_;
    v.force_N = force_N_;
    v.true_N = true_N_;
    v.joint_space = joint_space_;
    press_.log_row(in, v, press_.measured_m(X_base_tip_), q_cmd_, X_base_tip_.translation(), row);
  }

  std::optional<RunEnd> on_stop_request(const CycleInput& in) override {
    if (aborting_) return std::nullopt;
    const ProgramPhase* ph = current();
    const bool on_sensor = ph && ph->kind != ProgramPhase::Kind::joint_move &&
                           !(ph->kind == ProgramPhase::Kind::approach && !tared_);
    if (on_sensor) {
      begin_abort(RunEnd{
          RunStatus::interrupted, fmt::format("interrupted at t={:.3f} s; retracted", in.t_s), {}});
      return std::nullopt;
    }
    return RunEnd{RunStatus::interrupted, fmt::format("interrupted at t={:.3f} s", in.t_s), {}};
  }

  std::optional<RunEnd> after_cycle(const CycleInput&) override { return std::nullopt; }
  double expected_end_s() const override { return duration_cap_s_; }

  void finish(const RunOutcome& outcome) override {
    finish_phases(metrics_.phases, metrics_.t_end_s, outcome);
  }

 private:
  const ProgramPhase* current() const {
    const auto& phases = settings_.program.phases;
    return phase_index_ < phases.size() ? &phases[phase_index_] : nullptr;
  }

  const std::string& sensor_name(const ProgramPhase& ph) const {
    return settings_.program.bench[static_cast<size_t>(ph.sensor)].name;
  }

  void start_phase(size_t index, double t_s) {
    phase_index_ = index;
    t_phase_start_ = t_s;
    FingerprintRunMetrics& metrics = metrics_;
    if (!metrics.phases.empty()) metrics.phases.back().t_end_s = t_s;
    const ProgramPhase* ph = current();
    if (!ph) return;
    metrics.phases.push_back({fmt::format("{} ({})", to_string(ph->kind), ph->step), t_s, t_s});
    switch (ph->kind) {
      case ProgramPhase::Kind::joint_move:
        has_tare_ = false;
        move_.emplace(q_cmd_, ph->q_goal_rad, robot_.max_joint_speed_rad_s,
                      settings_.config.move_speed_fraction);
        break;
      case ProgramPhase::Kind::approach:
        tared_ = false;
        press_.start_tare();
        press_.start_contact_search();
        metrics.presses.push_back({sensor_name(*ph), ph->step, 0.0, t_s, kNaN, kNaN, kNaN});
        break;
      case ProgramPhase::Kind::press:
        settle_window_.clear();
        if (!metrics.presses.empty()) metrics.presses.back().reference_N = ph->force_N;
        break;
      case ProgramPhase::Kind::offset:
        offset_start_ = press_.axis();
        break;
      case ProgramPhase::Kind::release:
        break;
      case ProgramPhase::Kind::calibrate:
        break;  // its sums start empty and are emptied as each pose's sample is taken
    }
  }

  void calibrate() {
    WristCalibration c;
    c.samples = static_cast<int>(ft_samples_.size());
    try {
      c.compensation = sensing::GravityCompensation::estimate(ft_samples_, {}, 9.81, &c.report);
      compensating_ = settings_.config.gravity_compensation;
    } catch (const std::invalid_argument& e) {
      c.error = e.what();
    }
    metrics_.gravity_compensated = compensating_;
    metrics_.calibration = std::move(c);
    ft_samples_.clear();
  }

  // One force-controller update along the tool axis at `reference_N`.
  void control(const CycleInput& in, double reference_N) {
    reference_N_ = reference_N;
    controllers::force::ForceMeasurement m;
    m.force_N = force_N_;
    m.has_motion = true;
    const double x_m = press_.measured_m(X_base_tip_);
    m.position_m = x_m;
    m.velocity_m_s = (x_m - x_prev_m_) / in.dt_s;
    x_prev_m_ = x_m;
    const controllers::force::ForceCommand cmd = controller_->update(m, {reference_N}, in.dt_s);
    press_.u_m_s = cmd.velocity_m_s;
  }

  void take_capture(const ProgramPhase& ph, double t) {
    FingerprintRunMetrics& metrics = metrics_;
    FingerprintCaptureRecord c;
    c.index = static_cast<int>(metrics.captures.size());
    c.press = static_cast<int>(metrics.presses.size()) - 1;
    c.sensor = sensor_name(ph);
    c.step = ph.step;
    c.t_s = t;
    c.reference_N = ph.force_N;
    c.measured_N = force_N_;
    c.true_N = true_N_;
    c.p_base_tip_m = X_base_tip_.translation();
    c.rpy_base_tip_rad = X_base_tip_.linear().eulerAngles(2, 1, 0).reverse();
    if (hal::Result r = fingerprint_->capture(c.sensor, c.image); !r) {
      SafetyViolation v{"fingerprint", t, fmt::format("{}: {}", ph.step, r.message)};
      begin_abort(RunEnd{RunStatus::safety_stop,
                         fmt::format("safety stop (fingerprint) at t={:.3f} s: {}", t, v.message),
                         v});
      return;
    }
    metrics.captures.push_back(std::move(c));
    if (!metrics.presses.empty()) metrics.presses.back().t_capture_s = t;
    if (settings_.on_capture) settings_.on_capture(metrics.captures.back());
  }

  // Ends the run: on a sensor, after lifting the probe; elsewhere at once (arm held).
  CycleStep& stop(CycleStep& result, const std::string& check, double t, std::string message) {
    RunEnd end = safety_stop_end(check, t, message);
    const ProgramPhase* ph = current();
    if (ph && ph->kind != ProgramPhase::Kind::joint_move && check != "singularity" &&
        check != "no_ik_solution") {
      begin_abort(std::move(end));
      result.command = {q_cmd_, qd_cmd_};
      return result;
    }
    result.end = std::move(end);
    return result;
  }

  void begin_abort(RunEnd end) {
    if (aborting_) return;
    aborting_ = true;
    abort_end_ = std::move(end);
    press_.back_off_from(press_.measured_m(X_base_tip_));
  }

  kinematics::RobotSpec robot_;
  tool::ToolModel tool_;
  std::unique_ptr<controllers::PoseTracker> tracker_;
  std::unique_ptr<controllers::force::ForceController> controller_;
  FingerprintTaskSettings settings_;
  FingerprintTruth truth_;
  double duration_cap_s_;
  FingerprintRunMetrics& metrics_;
  hal::FingerprintSensor* fingerprint_ = nullptr;
  size_t phase_index_ = 0;
  double t_phase_start_ = 0.0;
  std::optional<controllers::JointTrajectory> move_;
  Eigen::VectorXd q_cmd_, qd_cmd_;
  ToolAxisPress press_;  // tare, contact, the reference along the tool axis, the tracker
  Eigen::Isometry3d offset_start_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_axis_ = Eigen::Vector3d::Zero(), w_axis_ = Eigen::Vector3d::Zero();
  double x_prev_m_ = 0.0;
  bool tared_ = false;
  bool compensating_ = false;  // the wrist calibrated and task.fingerprint.gravity_compensation
  std::vector<sensing::FtSample> ft_samples_;
  sensing::Wrench ft_sum_;
  long ft_count_ = 0;
  bool has_tare_ = false;  // a tare taken at this stop over a sensor
  double tare_N_ = 0.0;
  std::deque<double> settle_window_;  // the press's last readings, for its capture
  double press_reference_N_ = 0.0;
  bool aborting_ = false;
  RunEnd abort_end_;
  // This cycle's values.
  double raw_force_N_ = 0.0, force_N_ = 0.0, true_N_ = kNaN, reference_N_ = kNaN;
  Eigen::Isometry3d X_base_tip_ = Eigen::Isometry3d::Identity();
  bool joint_space_ = false;
};

}  // namespace

std::unique_ptr<CyclePlan> make_fingerprint_plan(
    kinematics::RobotSpec robot, tool::ToolModel tool,
    std::unique_ptr<controllers::PoseTracker> tracker,
    std::unique_ptr<controllers::force::ForceController> controller,
    FingerprintTaskSettings settings, FingerprintTruth truth, double duration_cap_s,
    FingerprintRunMetrics& metrics) {
  return std::make_unique<FingerprintPlan>(std::move(robot), std::move(tool), std::move(tracker),
                                           std::move(controller), std::move(settings),
                                           std::move(truth), duration_cap_s, metrics);
}

}  // namespace testbed::tasks
