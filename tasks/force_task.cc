#include "tasks/force_task.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "controllers/joint_trajectory.h"
#include "outputs/csv_writer.h"
#include "tasks/force_log.h"

namespace testbed::tasks {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

ForceTask::ForceTask(hal::Rig& rig, kinematics::RobotSpec robot, ToolModel tool,
                     std::unique_ptr<controllers::PoseTracker> tracker, SafetyMonitor safety,
                     std::unique_ptr<controllers::force::ForceController> controller,
                     ForceReferenceProfile reference, ForceTaskSettings settings,
                     ForceGroundTruth truth)
    : rig_(rig),
      robot_(std::move(robot)),
      tool_(std::move(tool)),
      tracker_(std::move(tracker)),
      safety_(std::move(safety)),
      controller_(std::move(controller)),
      reference_(std::move(reference)),
      settings_(std::move(settings)),
      truth_(std::move(truth)) {}

std::vector<std::string> ForceTask::log_columns() const {
  return force_log_columns(robot_.joint_names);
}

RunOutcome ForceTask::run(const RunOptions& options) {
  metrics_ = {};
  const scenario::ForceTaskConfig& cfg = settings_.config;
  std::unique_ptr<outputs::CsvWriter> log;
  if (!options.log_csv.empty()) {
    log = std::make_unique<outputs::CsvWriter>(options.log_csv, log_columns());
  }
  RunOutcome outcome;
  const auto finish = [&](RunStatus status, std::string message) {
    outcome.status = status;
    outcome.message = std::move(message);
    outcome.t_end_s = rig_.clock().time_s();
    // The safe stop: hold where the arm is, then deactivate every device.
    if (hal::Result r = rig_.stop(); !r && status == RunStatus::completed) {
      outcome.status = RunStatus::hardware_fault;
      outcome.message = r.message;
    }
    if (!metrics_.phases.empty()) metrics_.phases.back().t_end_s = outcome.t_end_s;
    metrics_.t_end_s = outcome.t_end_s;
    if (log) log->flush();
    return outcome;
  };

  if (hal::Result r = rig_.start(); !r) return finish(RunStatus::hardware_fault, r.message);
  hal::ForceSensor* loop_sensor = rig_.force_sensor(settings_.loop_sensor);
  if (!loop_sensor) {
    return finish(RunStatus::hardware_fault,
                  fmt::format("the rig has no force sensor '{}'", settings_.loop_sensor));
  }
  hal::ForceSensor* plate = rig_.force_sensor("plate");
  hal::ForceSensor* wrist = rig_.force_sensor("wrist");
  hal::ArmState state;
  if (hal::Result r = rig_.arm().read(state); !r) {
    return finish(RunStatus::hardware_fault, r.message);
  }

  const double dt = rig_.clock().period_s();
  Eigen::VectorXd q_cmd = state.q_rad;
  Eigen::VectorXd qd_cmd = Eigen::VectorXd::Zero(q_cmd.size());

  // Phase bookkeeping.
  ForcePhase phase = ForcePhase::move_home;
  double t_phase_start = rig_.clock().time_s();
  const auto enter = [&](ForcePhase p) {
    phase = p;
    t_phase_start = rig_.clock().time_s();
    if (!metrics_.phases.empty()) metrics_.phases.back().t_end_s = t_phase_start;
    metrics_.phases.push_back({to_string(p), t_phase_start, t_phase_start});
  };
  enter(ForcePhase::move_home);
  const controllers::JointTrajectory home_move(state.q_rad, settings_.home_q_rad,
                                               robot_.max_joint_speed_rad_s,
                                               settings_.home_speed_fraction);

  // The tool axis: the tip frame at the home pose; s (m) is the reference position along its
  // z axis (positive = towards the surface).
  const Eigen::Isometry3d X_base_axis =
      robot_.chain.tool_pose(settings_.home_q_rad, tool_.X_tool0_tip);
  const Eigen::Vector3d axis_base = X_base_axis.linear().col(2);
  double s_ref_m = 0.0;
  double u_m_s = 0.0;
  double x_contact_m = 0.0;  // measured axis position at contact
  const int latency_cycles = static_cast<int>(std::lround(loop_sensor->info().latency_s / dt));
  MotionHistory motion_history(static_cast<size_t>(latency_cycles) + 2);
  double retract_from_m = 0.0;
  double tare_sum_N = 0.0;
  double true_tare_sum_N = 0.0;
  long tare_count = 0;
  int contact_readings = 0;
  std::optional<SafetyViolation> force_violation;
  std::optional<double> interrupted_at_s;  // Ctrl-C: retract, then end as interrupted
  controllers::force::ForceControllerDiagnostics diag;
  double reference_N = kNaN;
  int qp_iterations = 0;

  for (;;) {
    if (hal::Result r = rig_.clock().wait_for_tick(); !r) {
      return finish(RunStatus::hardware_fault, r.message);
    }
    const double t = rig_.clock().time_s();
    if (hal::Result r = rig_.arm().read(state); !r) {
      return finish(RunStatus::hardware_fault, r.message);
    }
    hal::ForceReading loop_reading, plate_reading, wrist_reading;
    if (hal::Result r = loop_sensor->read(loop_reading); !r) {
      return finish(RunStatus::hardware_fault, r.message);
    }
    if (plate) plate->read(plate_reading);
    if (wrist) wrist->read(wrist_reading);
    const double force_N = loop_reading.force_N.z() - metrics_.tare_offset_N;
    // The truth is tared like the reading (the wrist sensor carries the probe's weight): the
    // true contact force, whatever the sensor's frame holds at rest.
    const double true_raw_N = call_or_nan(truth_.loop_force_N);
    const double true_N = true_raw_N - metrics_.true_tare_offset_N;
    const Eigen::Isometry3d X_base_tip = state.X_base_tool0 * tool_.X_tool0_tip;
    const double x_meas_m = (X_base_tip.translation() - X_base_axis.translation()).dot(axis_base);
    const double t_phase = t - t_phase_start;
    motion_history.push(x_meas_m);
    ++metrics_.cycles;
    if (phase >= ForcePhase::tare) {
      metrics_.force_max_measured_N = std::max(metrics_.force_max_measured_N, force_N);
      if (truth_.loop_force_N) {
        metrics_.force_max_true_N = std::isnan(metrics_.force_max_true_N)
                                        ? true_N
                                        : std::max(metrics_.force_max_true_N, true_N);
      }
    }

    // Phase transitions and the reference along the axis for this cycle.
    bool joint_space = false;
    reference_N = kNaN;
    qp_iterations = 0;
    // Each phase may hand over to the next within the cycle, so no cycle is spent idle.
    if (phase == ForcePhase::move_home) {
      if (t_phase < home_move.duration_s() - 1e-9) {
        const controllers::JointSetpoint sp = home_move.at(t_phase + dt);
        q_cmd = sp.q_rad;
        qd_cmd = sp.qd_rad_s;
        joint_space = true;
      } else {
        tracker_->reset(settings_.home_q_rad);
        enter(ForcePhase::tare);
      }
    }
    if (phase == ForcePhase::tare) {
      u_m_s = 0.0;
      // The second half only: the sensor's filter and delay line start empty.
      if (t - t_phase_start >= cfg.tare_s / 2.0) {
        tare_sum_N += loop_reading.force_N.z();
        true_tare_sum_N += std::isnan(true_raw_N) ? 0.0 : true_raw_N;
        ++tare_count;
      }
      if (t - t_phase_start >= cfg.tare_s - 1e-9) {
        metrics_.tare_offset_N = tare_count ? tare_sum_N / static_cast<double>(tare_count) : 0.0;
        metrics_.true_tare_offset_N =
            tare_count ? true_tare_sum_N / static_cast<double>(tare_count) : 0.0;
        enter(ForcePhase::approach);
      }
    }
    if (phase == ForcePhase::approach) {
      const double tared_N = loop_reading.force_N.z() - metrics_.tare_offset_N;
      // Two readings in a row above the threshold: one can be noise.
      contact_readings = tared_N > cfg.contact_threshold_N ? contact_readings + 1 : 0;
      if (contact_readings >= 2) {
        metrics_.t_contact_s = t;
        metrics_.approach_travel_m = s_ref_m;
        x_contact_m = x_meas_m;
        // The reference stays where it is (ahead of the measured tool by the servo's lag):
        // pulling it back to the measured position would make the tracker retract under the
        // new controller's feet. The controller starts from rest.
        controller_->reset();
        enter(ForcePhase::force_control);
        metrics_.t_control_start_s = t;
      } else if (s_ref_m > cfg.approach_max_travel_m) {
        outcome.violation = SafetyViolation{
            "no_surface", t,
            fmt::format("no contact after {:.1f} mm along the tool axis (threshold {} N)",
                        s_ref_m * 1e3, cfg.contact_threshold_N)};
        return finish(RunStatus::safety_stop, fmt::format("safety stop (no_surface) at t={:.3f} "
                                                          "s: {}",
                                                          t, outcome.violation->message));
      } else {
        u_m_s = cfg.approach_speed_m_s;
      }
    }
    if (phase == ForcePhase::force_control) {
      const double t_control = t - metrics_.t_control_start_s;
      if (t_control >= cfg.control_s - 1e-9) {
        // Back to retract_m above the surface, wherever the pressed tool is now.
        retract_from_m = std::min(s_ref_m, x_contact_m);
        enter(ForcePhase::retract);
      } else {
        reference_N = reference_.at(t_control);
        controllers::force::ForceMeasurement m;
        m.force_N = force_N;
        m.has_motion = true;
        // The motion that goes with the force reading is as old as the reading (the sensor's
        // latency): the RLS regressor of the impedance controller pairs them.
        const double x_m = motion_history.at(latency_cycles);
        const double x_before_m = motion_history.at(latency_cycles + 1);
        m.position_m = x_m - x_contact_m;
        m.velocity_m_s = (x_m - x_before_m) / dt;
        const auto t0 = std::chrono::steady_clock::now();
        const controllers::force::ForceCommand cmd = controller_->update(m, {reference_N}, dt);
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count();
        diag = controller_->diagnostics();
        qp_iterations = diag.qp_iterations;
        u_m_s = cmd.velocity_m_s;
        record_control_update(metrics_, t_control, reference_N, force_N, true_N, u_m_s, diag, us);
      }
    }
    if (phase == ForcePhase::retract) {
      u_m_s = -cfg.retract_speed_m_s;
      if (retract_from_m - s_ref_m >= cfg.retract_m - 1e-12) {
        if (force_violation) {
          outcome.violation = force_violation;
          return finish(
              RunStatus::safety_stop,
              fmt::format("safety stop (tool_force) at t={:.3f} s: {}; retracted "
                          "to {:.1f} mm above the surface",
                          force_violation->t_s, force_violation->message, cfg.retract_m * 1e3));
        }
        if (interrupted_at_s) {
          return finish(RunStatus::interrupted,
                        fmt::format("interrupted at t={:.3f} s; retracted to {:.1f} mm above the "
                                    "surface",
                                    *interrupted_at_s, cfg.retract_m * 1e3));
        }
        return finish(RunStatus::completed, "completed");
      }
    }

    // Joint command: the tool reference moves by u dt along the axis (the value commanded
    // now is where the tool should be one period later).
    controllers::TrackerOutput out;
    if (!joint_space) {
      s_ref_m += u_m_s * dt;
      if (phase == ForcePhase::retract) s_ref_m = std::max(s_ref_m, retract_from_m - cfg.retract_m);
      controllers::ToolReference ref;
      ref.X_base_tool = X_base_axis * Eigen::Translation3d(0.0, 0.0, s_ref_m);
      ref.V_base_tool.head<3>() = axis_base * u_m_s;
      out = tracker_->update(ref, dt);
      if (out.status != controllers::TrackerStatus::ok) {
        outcome.violation = SafetyViolation{
            out.status == controllers::TrackerStatus::singular ? "singularity" : "no_ik_solution",
            t, out.message};
        return finish(RunStatus::safety_stop,
                      fmt::format("safety stop ({}) at t={:.3f} s: {}", outcome.violation->check, t,
                                  out.message));
      }
      if (out.speed_scale < 1.0) ++metrics_.speed_limited_cycles;
      q_cmd = out.q_cmd_rad;
      qd_cmd = out.qd_cmd_rad_s;
    }

    // Safety, as on hardware: on the measured (tared) force and the commanded joints.
    const Eigen::Vector3d p_tip_cmd =
        robot_.chain.tool_pose(q_cmd, tool_.X_tool0_tip).translation();
    const auto J = robot_.chain.tool_jacobian(state.q_rad, tool_.X_tool0_tip);
    const double det_J = J.cols() == 6 ? Eigen::Matrix<double, 6, 6>(J).determinant() : 1.0;
    // While retracting after a force stop the force is already known to be high: the force
    // check would only stop the retract.
    const double checked_force_N =
        (phase == ForcePhase::retract || phase == ForcePhase::move_home) ? 0.0 : force_N;
    const SafetyInputs safety_in{
        t, state.q_rad, q_cmd, qd_cmd, X_base_tip.translation(), p_tip_cmd, checked_force_N, det_J};
    if (auto v = safety_.check(safety_in)) {
      if (v->check != "tool_force") {
        outcome.violation = v;
        return finish(RunStatus::safety_stop, fmt::format("safety stop ({}) at t={:.3f} s: {}",
                                                          v->check, v->t_s, v->message));
      }
      // Force over the limit: stop pressing, retract from where the tool is now.
      force_violation = v;
      // From the measured tool when the reference has run ahead of it (a loop pushing into the
      // surface): backing off starts at once.
      s_ref_m = std::min(s_ref_m, x_meas_m);
      retract_from_m = std::isnan(metrics_.t_contact_s) ? s_ref_m : std::min(s_ref_m, x_contact_m);
      enter(ForcePhase::retract);
      u_m_s = -cfg.retract_speed_m_s;
      controllers::ToolReference ref;
      ref.X_base_tool = X_base_axis * Eigen::Translation3d(0.0, 0.0, s_ref_m);
      out = tracker_->update(ref, dt);
      q_cmd = out.q_cmd_rad;
      qd_cmd = out.qd_cmd_rad_s;
    }
    if (hal::Result r = rig_.arm().write({q_cmd, qd_cmd}); !r) {
      const bool refused_command = r.kind == hal::ErrorKind::bad_command;
      return finish(refused_command ? RunStatus::safety_stop : RunStatus::hardware_fault,
                    r.message);
    }

    if (log && metrics_.cycles % options.log_every_n_cycles == 0) {
      const bool controlling = phase == ForcePhase::force_control;
      std::vector<double> row{t,
                              static_cast<double>(phase),
                              reference_N,
                              phase >= ForcePhase::approach ? force_N : loop_reading.force_N.z(),
                              true_N,
                              u_m_s,
                              s_ref_m,
                              x_meas_m,
                              controlling ? diag.stiffness_estimate_N_m : kNaN,
                              controlling ? diag.damping_estimate_N_s_m : kNaN,
                              controlling ? diag.offset_estimate_N : kNaN,
                              static_cast<double>(qp_iterations),
                              joint_space ? 1.0 : out.speed_scale,
                              plate ? plate_reading.force_N.z() : kNaN,
                              wrist ? wrist_reading.force_N.z() : kNaN,
                              call_or_nan(truth_.plate_force_N),
                              call_or_nan(truth_.wrist_force_N)};
      row.insert(row.end(), state.q_rad.data(), state.q_rad.data() + state.q_rad.size());
      row.insert(row.end(), q_cmd.data(), q_cmd.data() + q_cmd.size());
      row.insert(row.end(), {X_base_tip.translation().x(), X_base_tip.translation().y(),
                             X_base_tip.translation().z()});
      log->row(row);
    }
    if (options.progress) options.progress(t, options.duration_cap_s);
    if (options.stop_requested && options.stop_requested->load() && !interrupted_at_s) {
      // Pressing on a fragile sensor, the safe stop lifts the tool first (as after a force
      // stop); before the approach there is nothing to lift.
      if (phase == ForcePhase::approach || phase == ForcePhase::force_control) {
        interrupted_at_s = t;
        s_ref_m = std::min(s_ref_m, x_meas_m);
        retract_from_m =
            std::isnan(metrics_.t_contact_s) ? s_ref_m : std::min(s_ref_m, x_contact_m);
        enter(ForcePhase::retract);
      } else if (phase != ForcePhase::retract) {
        return finish(RunStatus::interrupted, fmt::format("interrupted at t={:.3f} s", t));
      } else {
        interrupted_at_s = t;
      }
    }
    if (t >= options.duration_cap_s) {
      return finish(RunStatus::safety_stop,
                    fmt::format("duration_s ({} s) reached before the task finished",
                                options.duration_cap_s));
    }
  }
}

}  // namespace testbed::tasks
