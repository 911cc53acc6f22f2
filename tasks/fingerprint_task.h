#pragma once
// Seed 2's fingerprint test programs (thesis 4.2) on a rig: the compiled program's phases
// (tasks/fingerprint_program.h) one after the other, as one CyclePlan on the one control loop.
//   move_to    joint move (quintic, a fraction of the joint speed limits) to the phase's goal
//   approach   hold still for tare_s (the loop sensor's mean reading in the second half becomes
//              its offset), then along the tool axis until the tared force passes the contact
//              threshold in two readings in a row; the tool axis is re-based at the contact
//   press      the force controller turns (reference, tared force) into a velocity along the
//              tool axis; for hold_s, or until the force has stayed within capture_band_percent
//              of the reference for capture_settle_s, the sensor sees a finger and one image is
//              captured (the press's capture)
//   offset     the same force control along the tool axis while the axis itself slides over the
//              window and turns about the tool's axes at the tip (quintic in time)
//   release    back along the tool axis to approach_height_m above the contact
// Safety as the force task: the tared force over safety.max_tool_force_N, or Ctrl-C while on a
// sensor, retracts first, then ends the run (exit 3 / 130); the loop's other checks hold the
// arm at once. A press that does not settle within press_timeout_s, an approach that finds no
// surface, a capture the sensor refuses: safety stops naming the step. Captures made before a
// stop are kept (the app writes each as it is taken: settings.on_capture).
#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/force/force_controller.h"
#include "controllers/pose_tracker.h"
#include "hal/rig.h"
#include "kinematics/robots.h"
#include "scenario/scenario.h"
#include "sensing/gravity_compensation.h"
#include "tasks/control_loop.h"
#include "tasks/fingerprint_program.h"
#include "tasks/safety_monitor.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

struct FingerprintCaptureRecord {
  int index = 0;
  int press = 0;  // which press took it (0-based)
  std::string sensor;
  std::string step;
  double t_s = 0.0;
  double reference_N = 0.0;
  double measured_N = 0.0;                                   // the tared loop sensor's reading
  double true_N = std::numeric_limits<double>::quiet_NaN();  // sim: the true contact force
  Eigen::Vector3d p_base_tip_m = Eigen::Vector3d::Zero();    // measured tip, base frame
  Eigen::Vector3d rpy_base_tip_rad = Eigen::Vector3d::Zero();
  hal::FingerprintImage image;
};

// One press-capture-release cycle: from the start of its approach to the end of its release.
struct PressRecord {
  std::string sensor;
  std::string step;
  double reference_N = 0.0;
  double t_approach_s = 0.0;
  double t_contact_s = std::numeric_limits<double>::quiet_NaN();
  double t_capture_s = std::numeric_limits<double>::quiet_NaN();
  double t_released_s = std::numeric_limits<double>::quiet_NaN();
};

// The force error (true where there is a truth, else measured, minus the reference, N) during
// the offsets, split by what the probe did.
struct OffsetErrors {
  std::vector<double> sliding_N, rotating_N;
  std::vector<double> sliding_reference_N, rotating_reference_N;
};

// Force around the captures, for the report: every cycle on a sensor.
struct ContactTrace {
  std::vector<double> t_s, reference_N, measured_N, true_N;
};

// The wrist's gravity compensation as calibrated in the cell.
struct WristCalibration {
  sensing::GravityCompensation compensation;
  sensing::GravityCompensation::FitReport report;
  int samples = 0;
  std::string error;  // the fit failed: why
};

struct FingerprintRunMetrics {
  long cycles = 0;
  double t_end_s = 0.0;
  double t_program_start_s = 0.0;  // the first phase began
  std::vector<PhaseRecord> phases;
  std::vector<FingerprintCaptureRecord> captures;
  std::vector<PressRecord> presses;
  OffsetErrors offsets;
  ContactTrace trace;
  double force_max_measured_N = 0.0;
  std::optional<WristCalibration> calibration;
  bool gravity_compensated = false;  // the loop used it
};

// Sim-only truth: the true normal force of the probe on a bench sensor (by index).
struct FingerprintTruth {
  std::function<double(int sensor)> contact_force_N;
};

struct FingerprintTaskSettings {
  scenario::FingerprintTaskConfig config;
  CompiledProgram program;
  std::string loop_sensor = "wrist";
  // Called on the control thread as each capture is taken (the app writes it to the run folder
  // at once, so a watcher such as the console sees it while the program goes on).
  std::function<void(const FingerprintCaptureRecord&)> on_capture;
};

// The programs as a plan on the one control loop (run_plan); its record fills `metrics`, which
// outlives the plan. expected_end_s: the duration cap.
std::unique_ptr<CyclePlan> make_fingerprint_plan(
    kinematics::RobotSpec robot, tool::ToolModel tool,
    std::unique_ptr<controllers::PoseTracker> tracker,
    std::unique_ptr<controllers::force::ForceController> controller,
    FingerprintTaskSettings settings, FingerprintTruth truth, double duration_cap_s,
    FingerprintRunMetrics& metrics);

}  // namespace testbed::tasks
