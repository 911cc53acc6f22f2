#include "tasks/tool_axis_press.h"

#include <fmt/format.h>

#include <cmath>

#include "tasks/force_log.h"

namespace testbed::tasks {

RunEnd safety_stop_end(const std::string& check, double t_s, const std::string& message) {
  SafetyViolation v{check, t_s, message};
  return {RunStatus::safety_stop,
          fmt::format("safety stop ({}) at t={:.3f} s: {}", check, t_s, message), std::move(v)};
}

void finish_phases(std::vector<PhaseRecord>& phases, double& t_end_s, const RunOutcome& outcome) {
  if (!phases.empty()) phases.back().t_end_s = outcome.t_end_s;
  t_end_s = outcome.t_end_s;
}

void ToolAxisPress::start_tare() {
  tare_sum_N_ = 0.0;
  true_tare_sum_N_ = 0.0;
  tare_count_ = 0;
}

std::optional<ToolAxisPress::Tare> ToolAxisPress::add_tare_reading(double t_phase_s, double tare_s,
                                                                   double raw_N, double true_raw_N,
                                                                   double fallback_N) {
  // The second half only: the sensor's filter and delay line start empty.
  if (t_phase_s >= tare_s / 2.0) {
    tare_sum_N_ += raw_N;
    true_tare_sum_N_ += std::isnan(true_raw_N) ? 0.0 : true_raw_N;
    ++tare_count_;
  }
  if (t_phase_s < tare_s - 1e-9) return std::nullopt;
  const double n = static_cast<double>(tare_count_);
  return Tare{tare_count_ ? tare_sum_N_ / n : fallback_N, tare_count_ ? true_tare_sum_N_ / n : 0.0};
}

std::optional<RunEnd> ToolAxisPress::track(controllers::PoseTracker& tracker, double dt_s,
                                           double t_s, std::optional<double> floor_m) {
  s_ref_m += u_m_s * dt_s;
  if (floor_m) s_ref_m = std::max(s_ref_m, *floor_m);
  controllers::ToolReference ref;
  ref.X_base_tool = X_base_axis_ * Eigen::Translation3d(0.0, 0.0, s_ref_m);
  ref.V_base_tool.head<3>() = X_base_axis_.linear().col(2) * u_m_s;
  tracker_out_ = tracker.update(ref, dt_s);
  if (tracker_out_.status == controllers::TrackerStatus::ok) return std::nullopt;
  return safety_stop_end(tracker_out_.status == controllers::TrackerStatus::singular
                             ? "singularity"
                             : "no_ik_solution",
                         t_s, tracker_out_.message);
}

std::optional<RunEnd> ToolAxisPress::track(controllers::PoseTracker& tracker, double dt_s,
                                           double t_s, std::optional<double> floor_m,
                                           const Eigen::Vector3d& v_axis,
                                           const Eigen::Vector3d& w_axis) {
  s_ref_m += u_m_s * dt_s;
  if (floor_m) s_ref_m = std::max(s_ref_m, *floor_m);
  const Eigen::Vector3d axis = X_base_axis_.linear().col(2);
  controllers::ToolReference ref;
  ref.X_base_tool = X_base_axis_ * Eigen::Translation3d(0.0, 0.0, s_ref_m);
  ref.V_base_tool.head<3>() = axis * u_m_s + v_axis;
  ref.V_base_tool.tail<3>() = w_axis;
  tracker_out_ = tracker.update(ref, dt_s);
  if (tracker_out_.status == controllers::TrackerStatus::ok) return std::nullopt;
  return safety_stop_end(tracker_out_.status == controllers::TrackerStatus::singular
                             ? "singularity"
                             : "no_ik_solution",
                         t_s, tracker_out_.message);
}

void ToolAxisPress::hold(controllers::PoseTracker& tracker, double dt_s) {
  controllers::ToolReference ref;
  ref.X_base_tool = X_base_axis_ * Eigen::Translation3d(0.0, 0.0, s_ref_m);
  tracker_out_ = tracker.update(ref, dt_s);
}

void ToolAxisPress::log_row(const CycleInput& in, const PressLogValues& v, double x_measured_m,
                            const Eigen::VectorXd& q_cmd_rad, const Eigen::Vector3d& p_base_tip_m,
                            std::vector<double>& row) const {
  row = {in.t_s,
         v.phase,
         v.reference_N,
         v.force_N,
         v.true_N,
         u_m_s,
         s_ref_m,
         x_measured_m,
         v.stiffness_estimate_N_m,
         v.damping_estimate_N_s_m,
         v.offset_estimate_N,
         v.qp_iterations,
         v.joint_space ? 1.0 : tracker_out_.speed_scale};
  append_force_log_tail(in, v.plate_true_N, v.wrist_true_N, q_cmd_rad, p_base_tip_m, row);
}

}  // namespace testbed::tasks
