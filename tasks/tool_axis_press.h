#pragma once
// The press along the tool axis that force_control (tasks/force_task.cc) and the fingerprint
// programs (tasks/fingerprint_task.cc) share: one component for
//   tare      the loop sensor's mean reading over the second half of tare_s (its filter and
//             delay line start empty) becomes the offset removed from every reading
//   contact   the tared force above the threshold in two readings in a row (one can be noise)
//   the press the reference s (m) along the axis (the tip frame where the press starts, z into
//             the surface) moves by u dt each cycle; the pose tracker turns it into joint
//             commands, and a tracker failure is the run's safety stop
//   retract   back along the axis to a floor; react_to's back-off starts from the measured tool
//   the log   force_log.h's row; finish closes the phase records.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "controllers/pose_tracker.h"
#include "tasks/control_loop.h"
#include "tasks/force_log.h"

namespace testbed::tasks {

// A safety stop at t naming its check, as every task words it.
RunEnd safety_stop_end(const std::string& check, double t_s, const std::string& message);

// The run ended: the last phase ends with it.
void finish_phases(std::vector<PhaseRecord>& phases, double& t_end_s, const RunOutcome& outcome);

// One row of force_log.h's layout.
struct PressLogValues {
  double phase = 0.0;
  double reference_N = kNaN, force_N = 0.0, true_N = kNaN;
  double stiffness_estimate_N_m = kNaN, damping_estimate_N_s_m = kNaN, offset_estimate_N = kNaN;
  double qp_iterations = 0.0;
  double plate_true_N = kNaN, wrist_true_N = kNaN;
  bool joint_space = false;  // the speed scale is 1 on a joint move
};

class ToolAxisPress {
 public:
  struct Tare {
    double offset_N = 0.0;
    double true_offset_N = 0.0;
  };

  // The axis the press moves along; s starts at 0.
  void set_axis(const Eigen::Isometry3d& X_base_axis) {
    X_base_axis_ = X_base_axis;
    s_ref_m = 0.0;
  }
  const Eigen::Isometry3d& axis() const { return X_base_axis_; }
  Eigen::Isometry3d& mutable_axis() { return X_base_axis_; }  // the fingerprint offsets move it
  // The measured tip's position along the axis (m).
  double measured_m(const Eigen::Isometry3d& X_base_tip) const {
    return (X_base_tip.translation() - X_base_axis_.translation())
        .dot(X_base_axis_.linear().col(2));
  }

  void start_tare();
  // This cycle's reading (raw, and the truth's raw or NaN); the tare once tare_s has passed
  // (`fallback_N` when no reading fell in the second half).
  std::optional<Tare> add_tare_reading(double t_phase_s, double tare_s, double raw_N,
                                       double true_raw_N, double fallback_N);

  void start_contact_search() { contact_readings_ = 0; }
  bool touched(double tared_N, double threshold_N) {
    contact_readings_ = tared_N > threshold_N ? contact_readings_ + 1 : 0;
    return contact_readings_ >= 2;
  }

  // The reference moves by u dt (not below floor_m, when given) and the tracker follows it;
  // v_axis, w_axis: the axis's own motion (the fingerprint offsets). A tracker failure ends the
  // run (singularity, no_ik_solution).
  std::optional<RunEnd> track(controllers::PoseTracker& tracker, double dt_s, double t_s,
                              std::optional<double> floor_m = std::nullopt);
  std::optional<RunEnd> track(controllers::PoseTracker& tracker, double dt_s, double t_s,
                              std::optional<double> floor_m, const Eigen::Vector3d& v_axis,
                              const Eigen::Vector3d& w_axis);
  // Backing off (a force over the limit, Ctrl-C on a sensor): from the measured tool when the
  // reference has run ahead of it.
  void back_off_from(double x_measured_m) { s_ref_m = std::min(s_ref_m, x_measured_m); }
  // The tracker held at the reference, still (react_to's command this cycle).
  void hold(controllers::PoseTracker& tracker, double dt_s);
  const controllers::TrackerOutput& tracker_output() const { return tracker_out_; }

  // force_log.h's row: this cycle's values and the command.
  void log_row(const CycleInput& in, const PressLogValues& v, double x_measured_m,
               const Eigen::VectorXd& q_cmd_rad, const Eigen::Vector3d& p_base_tip_m,
               std::vector<double>& row) const;

  double s_ref_m = 0.0;  // the reference along the axis
  double u_m_s = 0.0;    // its speed this cycle

 private:
  Eigen::Isometry3d X_base_axis_ = Eigen::Isometry3d::Identity();
  double tare_sum_N_ = 0.0, true_tare_sum_N_ = 0.0;
  long tare_count_ = 0;
  int contact_readings_ = 0;
  controllers::TrackerOutput tracker_out_;
};

}  // namespace testbed::tasks
