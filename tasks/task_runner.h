#pragma once
// Runs a motion plan on a rig, one control cycle at a time:
//   tick (blocks: the HAL owns time) -> read arm and force -> compute the command for the
//   current phase -> safety checks -> write -> log.
// Backend-agnostic: the same loop drives the sim, the mock and (later) real robots. Any stop
// (finished, safety, fault, Ctrl-C) ends with the rig's safe stop and flushed logs.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/pose_tracker.h"
#include "hal/rig.h"
#include "kinematics/robots.h"
#include "outputs/csv_writer.h"
#include "tasks/ink_recorder.h"
#include "tasks/motion_plan.h"
#include "tasks/safety_monitor.h"
#include "tasks/tool_model.h"

namespace testbed::tasks {

enum class RunStatus { completed, safety_stop, hardware_fault, interrupted };
const char* to_string(RunStatus s);

struct RunOutcome {
  RunStatus status = RunStatus::completed;
  std::string message;
  double t_end_s = 0.0;
  std::optional<SafetyViolation> violation;
};

struct PhaseRecord {
  std::string name;
  double t_start_s = 0.0;
  double t_end_s = 0.0;
};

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
};

struct RunOptions {
  double duration_cap_s = 120.0;
  int log_every_n_cycles = 1;
  std::filesystem::path log_csv;  // empty: no log
  const std::atomic<bool>* stop_requested = nullptr;
  std::function<void(double t_s, double expected_end_s)> progress;
};

class TaskRunner {
 public:
  TaskRunner(hal::Rig& rig, kinematics::RobotSpec robot, ToolModel tool,
             std::unique_ptr<controllers::PoseTracker> tracker, SafetyMonitor safety,
             InkRecorder* ink);

  RunOutcome run(const MotionPlan& plan, const RunOptions& options);
  const RunMetrics& metrics() const { return metrics_; }

 private:
  struct Cycle;
  std::vector<std::string> log_columns() const;

  hal::Rig& rig_;
  kinematics::RobotSpec robot_;
  ToolModel tool_;
  std::unique_ptr<controllers::PoseTracker> tracker_;
  SafetyMonitor safety_;
  InkRecorder* ink_;
  RunMetrics metrics_;
};

}  // namespace testbed::tasks
