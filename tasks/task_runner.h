#pragma once
// The drawing and posing tasks (a motion plan of joint moves, tool paths and holds) as a
// CyclePlan on the one control loop (tasks/control_loop.h). Per cycle: the phase executor's
// command for the current phase, the pen-down contact check, the tracking records, ink, log.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/pose_tracker.h"
#include "hal/rig.h"
#include "kinematics/robots.h"
#include "tasks/control_loop.h"
#include "tasks/motion_plan.h"
#include "tasks/safety_monitor.h"
#include "tool/ink_recorder.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

struct RunMetrics {
  long cycles = 0;
  double t_end_s = 0.0;
  std::vector<PhaseRecord> phases;
  // Tip (at rest) measured vs the path reference, while the pen draws (pen-down segments).
  double draw_tracking_error_max_m = 0.0;
  double draw_tracking_error_rms_m = 0.0;
  long draw_samples = 0;
  // Tip (at rest) against the reference pose over every tool path (seed 1's error plots).
  double path_position_error_max_m = 0.0;
  double path_rotation_error_max_rad = 0.0;
  double path_final_position_error_m = 0.0;  // at the end of the last tool path
  double tool_force_max_N = 0.0;
  double tool_force_mean_drawing_N = 0.0;
  // Pen-down contact checks: one per pen-down, the measured tip height (at rest) when the pen
  // first touched, against the paper's height.
  int pen_downs_checked = 0;
  double contact_height_error_max_m = 0.0;
};

// The drawing's contact check: at every pen-down the pen must have touched the paper, and near
// where the paper should be. Off (nullopt) for plans that draw nothing and for tests on rigs
// without a surface.
struct ContactCheck {
  double paper_height_base_m = 0.0;   // the paper's top, where the scenario says it is
  double contact_threshold_N = 0.05;  // tool force that counts as touching (the ink's)
  // The pen must first touch with its tip (at rest) within this of the paper height.
  double height_tolerance_m = 0.003;
};

// The motion plan as a plan on the one control loop (run_plan); `plan` and `ink` (may be null)
// outlive it, and its record fills `metrics`.
std::unique_ptr<CyclePlan> make_motion_plan_run(kinematics::RobotSpec robot, tool::ToolModel tool,
                                                std::unique_ptr<controllers::PoseTracker> tracker,
                                                const MotionPlan& plan, tool::InkRecorder* ink,
                                                std::optional<ContactCheck> contact_check,
                                                RunMetrics& metrics);

}  // namespace testbed::tasks
