#pragma once
// Seed 2's task on a rig: press the probe on the surface with a commanded force.
//   move_home   joint move to the start pose above the sensor (skipped when already there)
//   tare        hold still; the loop sensor's mean reading (second half of tare_s, after its
//               filter and delay have filled) becomes the offset removed from every reading
//   approach    move along the tool axis at approach_speed until the tared force passes
//               contact_threshold in two readings in a row ("searching for the surface"; one
//               reading can be noise); no contact within
//               approach_max_travel is a safety stop
//   force_control  the force controller turns (reference, tared force) into a velocity along
//               the tool axis; the tool reference integrates it, the pose tracker turns it into
//               joint commands within the joint speed limits
//   retract     back along the tool axis to retract_m above the surface (the contact point)
// A CyclePlan on the one control loop (tasks/control_loop.h): the loop waits for the state,
// reads every device, runs the safety checks and writes; this file is the phases' logic.
// Safety, every cycle, as on hardware: the tared force above safety.max_tool_force_N stops the
// controller and retracts (to retract_m above the surface, from wherever the pressed tool is),
// then the run ends as a safety stop (exit code 3); other checks
// (joint window, speed, tracking, singularity) hold the arm at once. Ctrl-C while approaching or
// pressing also retracts first, then ends as interrupted. Backend-agnostic: the rig
// is all it sees; ground truth (the simulator's true force) is an optional probe for logs.
#include <Eigen/Geometry>
#include <atomic>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controllers/force/force_controller.h"
#include "controllers/pose_tracker.h"
#include "hal/rig.h"
#include "kinematics/robots.h"
#include "scenario/scenario.h"
#include "tasks/force_reference.h"
#include "tasks/safety_monitor.h"
#include "tasks/task_runner.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

enum class ForcePhase { move_home = 0, tare = 1, approach = 2, force_control = 3, retract = 4 };
const char* to_string(ForcePhase p);

// Sim-only probes of the true forces (N, compressive > 0); unset on hardware (logged as NaN).
struct ForceGroundTruth {
  std::function<double()> loop_force_N;  // the force the loop sensor measures, without its chain
  std::function<double()> plate_force_N;
  std::function<double()> wrist_force_N;
};

struct ForceTrace {         // one sample per control cycle of the force_control phase
  std::vector<double> t_s;  // since force control began
  std::vector<double> reference_N, measured_N, true_N, velocity_m_s;
  std::vector<double> stiffness_estimate_N_m, damping_estimate_N_s_m;
};

struct ForceRunMetrics {
  long cycles = 0;
  double t_end_s = 0.0;
  std::vector<PhaseRecord> phases;
  double tare_offset_N = 0.0;       // the loop sensor's mean reading at rest, removed
  double true_tare_offset_N = 0.0;  // the same of the true force (the tool's weight on a wrist)
  double t_contact_s = std::numeric_limits<double>::quiet_NaN();  // absolute sim time
  double t_control_start_s = std::numeric_limits<double>::quiet_NaN();
  double approach_travel_m = 0.0;
  double force_max_measured_N = 0.0;  // tared, whole run
  double force_max_true_N = std::numeric_limits<double>::quiet_NaN();
  long speed_limited_cycles = 0;  // the tracker scaled a step to the joint speed limits
  double solve_time_sum_us = 0.0, solve_time_max_us = 0.0;  // controller update, wall clock
  long solve_count = 0;
  long qp_not_converged = 0;
  ForceTrace trace;
};

// One controller update of the force_control phase, on any plant: the solve-time statistics, the
// QP's convergence and the trace sample (t_s since force control began).
void record_control_update(ForceRunMetrics& metrics, double t_s, double reference_N,
                           double measured_N, double true_N, double velocity_m_s,
                           const controllers::force::ForceControllerDiagnostics& diag,
                           double solve_us);

struct ForceTaskSettings {
  scenario::ForceTaskConfig config;
  Eigen::VectorXd home_q_rad;
  double home_speed_fraction = 0.3;
  std::string loop_sensor = "plate";  // rig force sensor name
};

// The force task as a plan on the one control loop (run_plan); its record fills `metrics`,
// which outlives the plan. expected_end_s: the duration cap (the run ends on its own terms).
std::unique_ptr<CyclePlan> make_force_plan(
    kinematics::RobotSpec robot, tool::ToolModel tool,
    std::unique_ptr<controllers::PoseTracker> tracker,
    std::unique_ptr<controllers::force::ForceController> controller,
    ForceReferenceProfile reference, ForceTaskSettings settings, ForceGroundTruth truth,
    double duration_cap_s, ForceRunMetrics& metrics);

}  // namespace testbed::tasks
