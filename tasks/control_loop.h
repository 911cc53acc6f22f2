#pragma once
// The one control loop (the role ros2_control's controller manager plays): every task runs as a
// CyclePlan on any rig, sim or hardware, and this loop owns what they share. Each cycle:
//   wait for the backend's next state (bounded: the clock's watchdog) -> read every device ->
//   check every device is still talking (watchdog) -> the plan computes the command from the
//   state and the measured dt -> safety checks -> write -> the plan's log row to the writer
//   thread -> progress, Ctrl-C, duration cap -> the plan may end the run.
// Any end (finished, safety stop, fault, watchdog, Ctrl-C) goes through one finish: the rig's
// safe stop, then every log flushed. Timing is measured, not assumed: dt per cycle, missed and
// late cycles, compute time, the writer queue's use, all in LoopStats (metrics.json `run`).
#include <Eigen/Geometry>
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hal/rig.h"
#include "kinematics/robots.h"
#include "outputs/async_csv_writer.h"
#include "tasks/safety_monitor.h"

namespace testbed::tasks {

// io_error: a file of the run could not be written (disk full, permission, a removed folder):
// the motion stops as for any other end, and what was written is kept.
enum class RunStatus { completed, safety_stop, hardware_fault, interrupted, io_error };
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

struct RunOptions {
  double duration_cap_s = 120.0;
  int log_every_n_cycles = 1;
  std::filesystem::path log_csv;  // empty: no log
  const std::atomic<bool>* stop_requested = nullptr;
  std::function<void(double t_s, double expected_end_s)> progress;
  // Asked every cycle besides the loop's own log: the first failed write of the run's other
  // outputs (the ink log), naming the file and the error; empty while all is well.
  std::function<std::string()> output_failure;
  // A device silent for this long stops the run (exit 4), naming it.
  double watchdog_s = 0.1;
  std::size_t log_queue_rows = 16384;
};

// What the loop measured about itself.
struct LoopStats {
  long cycles = 0;
  long missed_cycles = 0;  // periods without a state (the clock's count)
  long late_cycles = 0;    // cycles whose dt exceeded 1.25 periods
  // Cycles whose state came more than kStallPeriods periods after the last: a stall the
  // watchdog let pass (below its limit), counted and reported.
  static constexpr double kStallPeriods = 3.0;
  long stalled_cycles = 0;
  double watchdog_s = 0.0;
  double period_s = 0.0;  // nominal
  double dt_mean_s = 0.0, dt_p99_s = 0.0, dt_max_s = 0.0;
  double compute_p99_s = 0.0, compute_max_s = 0.0;  // read -> write, wall clock
  bool real_time = false;
  bool realtime_priority = false;  // the control thread ran SCHED_FIFO (real-time rigs only)
  outputs::WriterStats log_queue;
};

// One cycle's view of the rig.
struct CycleInput {
  long cycle = 0;     // 1 for the first cycle
  double t_s = 0.0;   // the clock's time of this state
  double dt_s = 0.0;  // since the previous state, measured (sim: the period exactly)
  int log_every_n_cycles = 1;
  const hal::ArmState* arm = nullptr;
  const hal::ForceReading* tool_force = nullptr;  // null when the rig has no tool force sensor
  const std::vector<std::pair<std::string, hal::ForceReading>>* sensors = nullptr;

  double tool_force_N() const { return tool_force ? tool_force->force_N.z() : 0.0; }
  const hal::ForceReading* sensor(std::string_view name) const;
};

// A plan's way of ending the run.
struct RunEnd {
  RunStatus status = RunStatus::completed;
  std::string message;
  std::optional<SafetyViolation> violation;
};

// What a plan decides in one cycle: the command (and the force the safety check sees), or an
// end of the run before anything is written.
struct CycleStep {
  std::optional<RunEnd> end;
  hal::ArmCommand command;
  double checked_force_N = 0.0;
  // Filled by the loop for record(): det J at the measured joints, as the safety check saw it.
  double jacobian_determinant = 0.0;
};

class CyclePlan {
 public:
  virtual ~CyclePlan() = default;
  virtual std::vector<std::string> log_columns() const = 0;
  // The rig is active; `state` is the arm's state before the first cycle. An end here stops
  // the run before it moves.
  virtual std::optional<RunEnd> begin(hal::Rig& rig, const hal::ArmState& state, double t_s) = 0;
  virtual CycleStep step(const CycleInput& in) = 0;
  // The loop's safety check failed. A plan with a reaction of its own (the force task backs
  // off) replaces step.command and returns true; false (the default) stops the run.
  virtual bool react_to(const SafetyViolation& v, const CycleInput& in, CycleStep& step) {
    (void)v, (void)in, (void)step;
    return false;
  }
  // After the command is written: the plan's records; fills `log_row` (left empty: no row).
  virtual void record(const CycleInput& in, const CycleStep& step,
                      std::vector<double>& log_row) = 0;
  // Ctrl-C (asked every cycle while the request stands): end now, or nullopt to finish on the
  // plan's own terms (the force task lifts the probe first).
  virtual std::optional<RunEnd> on_stop_request(const CycleInput& in) = 0;
  // After the cycle: an end when the plan is done (no further tick is spent).
  virtual std::optional<RunEnd> after_cycle(const CycleInput& in) = 0;
  // Expected end time of the run, for the progress bar.
  virtual double expected_end_s() const = 0;
  // The run ended (outcome.t_end_s set): close the plan's records.
  virtual void finish(const RunOutcome& outcome) = 0;
};

class ControlLoop {
 public:
  // `X_tool0_tip`: the tool the safety checks see (tip at rest, from the flange).
  ControlLoop(hal::Rig& rig, kinematics::RobotSpec robot, Eigen::Isometry3d X_tool0_tip,
              SafetyMonitor safety);
  RunOutcome run(CyclePlan& plan, const RunOptions& options);
  const LoopStats& stats() const { return stats_; }

 private:
  std::optional<RunEnd> check_devices_alive(double limit_s);

  hal::Rig& rig_;
  kinematics::RobotSpec robot_;
  Eigen::Isometry3d X_tool0_tip_;
  SafetyMonitor safety_;
  LoopStats stats_;
};

// The one way to run a plan (the drawing and posing tasks' motion plan, the force task, the
// fingerprint programs): the loop on the rig with the tool the safety checks see; its timing
// into `stats`.
RunOutcome run_plan(hal::Rig& rig, const kinematics::RobotSpec& robot,
                    const Eigen::Isometry3d& X_tool0_tip, const SafetyMonitor& safety,
                    CyclePlan& plan, const RunOptions& options, LoopStats& stats);

}  // namespace testbed::tasks
