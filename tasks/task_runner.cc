#include "tasks/task_runner.h"

#include <fmt/format.h>

#include <cmath>

#include "controllers/joint_trajectory.h"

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
                       controllers::DifferentialIkParams ik_params, SafetyMonitor safety,
                       InkRecorder* ink)
    : rig_(rig),
      robot_(std::move(robot)),
      tool_(tool),
      ik_params_(std::move(ik_params)),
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
  c.insert(c.end(), {"tool_force_N", "pen_down"});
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

  for (size_t phase_index = 0; phase_index < plan.phases.size(); ++phase_index) {
    const Phase& phase = plan.phases[phase_index];
    const double t0 = rig_.clock().time_s();
    metrics_.phases.push_back({phase.name, t0, t0});
    std::optional<controllers::JointTrajectory> joint_move;
    std::optional<controllers::CartesianPath> path;
    std::optional<controllers::DifferentialIk> ik;
    double phase_duration = phase.hold_s;
    if (phase.kind == Phase::Kind::joint_move) {
      joint_move.emplace(q_cmd, phase.q_goal_rad, robot_.max_joint_speed_rad_s, 0.3);
      phase_duration = joint_move->duration_s();
      expected_end += phase_duration;
    } else if (phase.kind == Phase::Kind::tool_path) {
      // The path starts where the commanded tool is now, exactly.
      std::vector<controllers::PathWaypoint> wp = phase.waypoints;
      wp.front().X_base_tool = robot_.chain.tool_pose(q_cmd, tool_.X_tool0_tip);
      path.emplace(wp);
      ik.emplace(robot_.chain, tool_.X_tool0_tip, ik_params_);
      ik->reset(q_cmd);
      phase_duration = path->duration_s();
    }

    for (double t_phase = 0.0; t_phase < phase_duration - 1e-9;) {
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

      // Command for the end of the next period.
      bool pen_down = false;
      Eigen::Vector3d p_tip_ref;
      if (joint_move) {
        const auto sp = joint_move->at(t_phase + period);
        q_cmd = sp.q_rad;
        qd_cmd = sp.qd_rad_s;
      } else if (path) {
        // The IK's state is the command for now (t): it takes the reference for now and
        // integrates it to the command for t + period.
        const int seg = path->segment_at(t_phase);
        pen_down = seg >= 0 && path->waypoints()[static_cast<size_t>(seg) + 1].pen_down;
        const auto out = ik->update(path->at(t_phase), period);
        q_cmd = out.q_cmd_rad;
        qd_cmd = out.qd_cmd_rad_s;
      } else {
        qd_cmd.setZero();
      }
      const Eigen::Vector3d p_tip_cmd =
          robot_.chain.tool_pose(q_cmd, tool_.X_tool0_tip).translation();
      const Eigen::Vector3d p_tip_rest = (state.X_base_tool0 * tool_.X_tool0_tip).translation();
      // The reference for "now" (not the look-ahead): what the measured tip should match.
      p_tip_ref = path ? path->at(t_phase).X_base_tool.translation()
                       : robot_.chain
                             .tool_pose(joint_move ? joint_move->at(t_phase).q_rad : q_cmd,
                                        tool_.X_tool0_tip)
                             .translation();

      const SafetyInputs safety_in{t,          state.q_rad, q_cmd,       qd_cmd,
                                   p_tip_rest, p_tip_cmd,   tool_force_N};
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

      // Record.
      ++metrics_.cycles;
      metrics_.tool_force_max_N = std::max(metrics_.tool_force_max_N, tool_force_N);
      if (pen_down && path) {
        const double e = (p_tip_rest - p_tip_ref).head<2>().norm();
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
        append(row, p_tip_ref);
        row.push_back(tool_force_N);
        row.push_back(pen_down ? 1.0 : 0.0);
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
    metrics_.phases.back().t_end_s = rig_.clock().time_s();
  }
  return finish(RunStatus::completed, "completed");
}

}  // namespace testbed::tasks
