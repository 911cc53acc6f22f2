#include "tasks/task_runner.h"

#include <fmt/format.h>

#include <cmath>

#include "tasks/phase_executor.h"

namespace testbed::tasks {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::safety_stop:
      return "safety_stop";
    case RunStatus::hardware_fault:
      return "hardware_fault";
    case RunStatus::interrupted:
      return "interrupted";
  }
  return "?";
}

TaskRunner::TaskRunner(hal::Rig& rig, kinematics::RobotSpec robot, ToolModel tool,
                       std::unique_ptr<controllers::PoseTracker> tracker, SafetyMonitor safety,
                       InkRecorder* ink)
    : rig_(rig),
      robot_(std::move(robot)),
      tool_(std::move(tool)),
      tracker_(std::move(tracker)),
      safety_(std::move(safety)),
      ink_(ink) {}

std::vector<std::string> TaskRunner::log_columns() const {
  std::vector<std::string> c{"t_s", "phase"};
  for (const char* what : {"q_{}_rad", "qd_{}_rad_s", "q_cmd_{}_rad", "qd_cmd_{}_rad_s"}) {
    for (const auto& j : robot_.joint_names) c.push_back(fmt::format(fmt::runtime(what), j));
  }
  for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("tool0_{}_m", a));
  for (const char* a : {"rx", "ry", "rz"}) c.push_back(fmt::format("tool0_{}_rad", a));
  for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("tip_{}_m", a));
  for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("tip_ref_{}_m", a));
  c.insert(c.end(), {"pos_error_mm", "rot_error_deg", "det_J", "tool_force_N", "pen_down"});
  return c;
}

namespace {

void append(std::vector<double>& row, const Eigen::VectorXd& v) {
  row.insert(row.end(), v.data(), v.data() + v.size());
}
void append(std::vector<double>& row, const Eigen::Vector3d& v) {
  row.insert(row.end(), {v.x(), v.y(), v.z()});
}
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

RunOutcome TaskRunner::run(const MotionPlan& plan, const RunOptions& options) {
  metrics_ = {};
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
    if (metrics_.draw_samples > 0) {
      metrics_.draw_tracking_error_rms_m = std::sqrt(metrics_.draw_tracking_error_rms_m /
                                                     static_cast<double>(metrics_.draw_samples));
      metrics_.tool_force_mean_drawing_N /= static_cast<double>(metrics_.draw_samples);
    }
    if (log) log->flush();
    if (ink_) ink_->flush();
    return outcome;
  };

  if (hal::Result r = rig_.start(); !r) return finish(RunStatus::hardware_fault, r.message);
  hal::ArmState state;
  if (hal::Result r = rig_.arm().read(state); !r)
    return finish(RunStatus::hardware_fault, r.message);

  const double period = rig_.clock().period_s();
  Eigen::VectorXd q_cmd = state.q_rad;
  Eigen::VectorXd qd_cmd = Eigen::VectorXd::Zero(q_cmd.size());
  double expected_end = rig_.clock().time_s() + plan.expected_duration_s;
  PhaseExecutor executor(robot_, tool_, *tracker_, 0.3);

  for (size_t phase_index = 0; phase_index < plan.phases.size(); ++phase_index) {
    const Phase& phase = plan.phases[phase_index];
    const double t0 = rig_.clock().time_s();
    metrics_.phases.push_back({phase.name, t0, t0});
    executor.start(phase, q_cmd);
    if (phase.kind == Phase::Kind::joint_move) expected_end += executor.duration_s();
    Eigen::Vector3d p_tip_last_m = Eigen::Vector3d::Zero();

    for (double t_phase = 0.0; t_phase < executor.duration_s() - 1e-9;) {
      if (hal::Result r = rig_.clock().wait_for_tick(); !r) {
        return finish(RunStatus::hardware_fault, r.message);
      }
      const double t = rig_.clock().time_s();
      t_phase = t - t0;
      if (hal::Result r = rig_.arm().read(state); !r) {
        return finish(RunStatus::hardware_fault, r.message);
      }
      hal::ForceReading force;
      if (rig_.has_tool_force()) {
        if (hal::Result r = rig_.tool_force().read(force); !r) {
          return finish(RunStatus::hardware_fault, r.message);
        }
      }
      const double tool_force_N = force.force_N.z();

      const PhaseStep step = executor.step(t_phase, period);
      if (step.status != controllers::TrackerStatus::ok) {
        outcome.violation = SafetyViolation{
            step.status == controllers::TrackerStatus::singular ? "singularity" : "no_ik_solution",
            t, step.message};
        return finish(RunStatus::safety_stop,
                      fmt::format("safety stop ({}) at t={:.3f} s: {} controller: {}",
                                  outcome.violation->check, t, tracker_->name(), step.message));
      }
      q_cmd = step.q_cmd_rad;
      qd_cmd = step.qd_cmd_rad_s;
      const Eigen::Isometry3d X_base_tip_rest = state.X_base_tool0 * tool_.X_tool0_tip;
      const Eigen::Vector3d p_tip_cmd =
          robot_.chain.tool_pose(q_cmd, tool_.X_tool0_tip).translation();
      const auto J = robot_.chain.tool_jacobian(state.q_rad, tool_.X_tool0_tip);
      const double det_J = J.cols() == 6 ? Eigen::Matrix<double, 6, 6>(J).determinant() : 1.0;

      const SafetyInputs safety_in{
          t,         state.q_rad,  q_cmd, qd_cmd, X_base_tip_rest.translation(),
          p_tip_cmd, tool_force_N, det_J};
      if (auto v = safety_.check(safety_in)) {
        outcome.violation = v;
        return finish(RunStatus::safety_stop, fmt::format("safety stop ({}) at t={:.3f} s: {}",
                                                          v->check, v->t_s, v->message));
      }
      if (hal::Result r = rig_.arm().write({q_cmd, qd_cmd}); !r) {
        const bool refused_command = r.kind == hal::ErrorKind::bad_command;
        return finish(refused_command ? RunStatus::safety_stop : RunStatus::hardware_fault,
                      r.message);
      }

      // Record. Errors are of the measured tip (at rest) against the reference for now.
      const double pos_error_m =
          (X_base_tip_rest.translation() - step.X_base_tip_ref.translation()).norm();
      const double rot_error_rad =
          Eigen::AngleAxisd(step.X_base_tip_ref.linear().transpose() * X_base_tip_rest.linear())
              .angle();
      ++metrics_.cycles;
      metrics_.tool_force_max_N = std::max(metrics_.tool_force_max_N, tool_force_N);
      if (phase.kind == Phase::Kind::tool_path) {
        metrics_.path_position_error_max_m =
            std::max(metrics_.path_position_error_max_m, pos_error_m);
        metrics_.path_rotation_error_max_rad =
            std::max(metrics_.path_rotation_error_max_rad, rot_error_rad);
        p_tip_last_m = X_base_tip_rest.translation();
      }
      if (step.pen_down) {
        const double e =
            (X_base_tip_rest.translation() - step.X_base_tip_ref.translation()).head<2>().norm();
        metrics_.draw_tracking_error_max_m = std::max(metrics_.draw_tracking_error_max_m, e);
        metrics_.draw_tracking_error_rms_m += e * e;
        metrics_.tool_force_mean_drawing_N += tool_force_N;
        ++metrics_.draw_samples;
      }
      const Eigen::Vector3d p_tip = tool_.tip_position_base(state.X_base_tool0, tool_force_N);
      if (ink_) ink_->add(t, p_tip, tool_force_N);
      if (log && metrics_.cycles % options.log_every_n_cycles == 0) {
        std::vector<double> row{t, static_cast<double>(phase_index)};
        append(row, state.q_rad);
        append(row, state.qd_rad_s);
        append(row, q_cmd);
        append(row, qd_cmd);
        append(row, Eigen::Vector3d(state.X_base_tool0.translation()));
        append(row, rotation_vector(state.X_base_tool0.linear()));
        append(row, p_tip);
        append(row, Eigen::Vector3d(step.X_base_tip_ref.translation()));
        row.insert(row.end(), {pos_error_m * 1e3, rot_error_rad * 180.0 / M_PI, det_J, tool_force_N,
                               step.pen_down ? 1.0 : 0.0});
        log->row(row);
      }
      if (options.progress) options.progress(t, expected_end);
      if (options.stop_requested && options.stop_requested->load()) {
        return finish(RunStatus::interrupted, fmt::format("interrupted at t={:.3f} s", t));
      }
      if (t >= options.duration_cap_s) {
        return finish(RunStatus::safety_stop,
                      fmt::format("duration_s ({} s) reached before the task finished",
                                  options.duration_cap_s));
      }
    }
    if (phase.kind == Phase::Kind::tool_path) {
      // Seed 1 reports each controller's final positional error (in cm): the tip at the end of
      // the path against the path's last waypoint.
      metrics_.path_final_position_error_m =
          (p_tip_last_m - phase.waypoints.back().X_base_tool.translation()).norm();
    }
    metrics_.phases.back().t_end_s = rig_.clock().time_s();
  }
  return finish(RunStatus::completed, "completed");
}

}  // namespace testbed::tasks
