#include "tasks/control_loop.h"

#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "analysis/statistics.h"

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
    case RunStatus::io_error:
      return "io_error";
  }
  return "?";
}

const hal::ForceReading* CycleInput::sensor(std::string_view name) const {
  if (!sensors) return nullptr;
  for (const auto& [n, r] : *sensors) {
    if (n == name) return &r;
  }
  return nullptr;
}

ControlLoop::ControlLoop(hal::Rig& rig, kinematics::RobotSpec robot, Eigen::Isometry3d X_tool0_tip,
                         SafetyMonitor safety)
    : rig_(rig), robot_(std::move(robot)), X_tool0_tip_(X_tool0_tip), safety_(std::move(safety)) {}

namespace {

using analysis::percentile;

RunEnd fault(std::string message) { return {RunStatus::hardware_fault, std::move(message), {}}; }

RunEnd io_error(const std::string& failure) {
  return {RunStatus::io_error,
          "output: " + failure +
              " (the motion was stopped; the files keep "
              "what was written before)",
          {}};
}

// On a real-time rig the control thread asks for SCHED_FIFO (best effort: it needs root or
// CAP_SYS_NICE; refused, the loop runs as it is and metrics.json says so). Threads started after
// it (the backends' receive threads, started by Rig::start) inherit it; the log writer, started
// before, does not, so the disk never preempts the loop. The old policy is restored at the end.
class RealTimePriority {
 public:
  explicit RealTimePriority(bool want) {
    if (!want) return;
    if (pthread_getschedparam(pthread_self(), &old_policy_, &old_param_) != 0) return;
    sched_param p{};
    p.sched_priority = 50;  // below the kernel's own real-time threads (99), above normal work
    granted_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }
  ~RealTimePriority() {
    if (granted_) pthread_setschedparam(pthread_self(), old_policy_, &old_param_);
  }
  RealTimePriority(const RealTimePriority&) = delete;
  RealTimePriority& operator=(const RealTimePriority&) = delete;
  bool granted() const { return granted_; }

 private:
  int old_policy_ = SCHED_OTHER;
  sched_param old_param_{};
  bool granted_ = false;
};

}  // namespace

std::optional<RunEnd> ControlLoop::check_devices_alive(double limit_s) {
  for (hal::Device* d : rig_.devices()) {
    const double age_s = d->seconds_since_update();
    if (age_s > limit_s) {
      return fault(
          fmt::format("watchdog: {} went quiet: nothing received for {:.1f} ms (limit "
                      "{:.1f} ms)",
                      rig_.describe(*d), age_s * 1e3, limit_s * 1e3));
    }
  }
  return std::nullopt;
}

RunOutcome ControlLoop::run(CyclePlan& plan, const RunOptions& options) {
  using WallClock = std::chrono::steady_clock;
  stats_ = {};
  stats_.period_s = rig_.clock().period_s();
  stats_.real_time = rig_.clock().real_time();
  stats_.watchdog_s = options.watchdog_s;
  std::unique_ptr<outputs::AsyncCsvWriter> log;
  if (!options.log_csv.empty()) {
    log = std::make_unique<outputs::AsyncCsvWriter>(
        options.log_csv, plan.log_columns(), options.log_queue_rows,
        stats_.real_time ? outputs::QueueFullPolicy::drop : outputs::QueueFullPolicy::block);
  }
  std::vector<double> dts, compute_s;
  const long missed_at_start = rig_.clock().missed_ticks();
  const RealTimePriority priority(stats_.real_time);
  stats_.realtime_priority = priority.granted();

  RunOutcome outcome;
  const auto finish = [&](RunEnd end) {
    outcome.status = end.status;
    outcome.message = std::move(end.message);
    outcome.violation = std::move(end.violation);
    outcome.t_end_s = rig_.clock().time_s();
    // The safe stop: hold where the arm is, then deactivate every device.
    if (hal::Result r = rig_.stop(); !r && outcome.status == RunStatus::completed) {
      outcome.status = RunStatus::hardware_fault;
      outcome.message = r.message;
    }
    plan.finish(outcome);
    stats_.missed_cycles = rig_.clock().missed_ticks() - missed_at_start;
    if (!dts.empty()) {
      double sum = 0.0;
      for (double d : dts) sum += d;
      stats_.dt_mean_s = sum / static_cast<double>(dts.size());
      stats_.dt_max_s = *std::max_element(dts.begin(), dts.end());
      stats_.dt_p99_s = percentile(dts, 0.99);
    }
    if (!compute_s.empty()) {
      stats_.compute_max_s = *std::max_element(compute_s.begin(), compute_s.end());
      stats_.compute_p99_s = percentile(compute_s, 0.99);
    }
    if (log) {
      try {
        log->flush();
      } catch (const std::exception& e) {
        if (outcome.status == RunStatus::completed) {
          RunEnd end = io_error(e.what());
          outcome.status = end.status;
          outcome.message = std::move(end.message);
        }
      }
      stats_.log_queue = log->stats();
    }
    return outcome;
  };

  if (hal::Result r = rig_.start(); !r) return finish(fault(r.message));
  hal::ArmState state;
  if (hal::Result r = rig_.arm().read(state); !r) return finish(fault(r.message));
  if (auto end = plan.begin(rig_, state, rig_.clock().time_s())) return finish(std::move(*end));

  hal::ForceReading tool_force;
  std::vector<std::pair<std::string, hal::ForceReading>> sensors;
  for (const auto& [name, sensor] : rig_.force_sensors())
    sensors.emplace_back(name, hal::ForceReading{});
  const double watchdog_s = options.watchdog_s;
  std::vector<double> row;

  for (;;) {
    if (hal::Result r = rig_.clock().wait_for_tick(); !r) {
      // A replayed recording's end is the run's end, not a fault.
      if (r.kind == hal::ErrorKind::end_of_recording) {
        return finish({RunStatus::completed, r.message, {}});
      }
      return finish(fault(r.message));
    }
    const auto compute_start = WallClock::now();
    CycleInput in;
    in.cycle = ++stats_.cycles;
    in.t_s = rig_.clock().time_s();
    in.dt_s = rig_.clock().dt_s();
    in.log_every_n_cycles = options.log_every_n_cycles;
    dts.push_back(in.dt_s);
    if (in.dt_s > 1.25 * stats_.period_s) ++stats_.late_cycles;
    if (in.dt_s > LoopStats::kStallPeriods * stats_.period_s) ++stats_.stalled_cycles;

    if (hal::Result r = rig_.arm().read(state); !r) return finish(fault(r.message));
    in.arm = &state;
    if (rig_.has_tool_force()) {
      if (hal::Result r = rig_.tool_force().read(tool_force); !r) return finish(fault(r.message));
      in.tool_force = &tool_force;
    }
    for (size_t i = 0; i < sensors.size(); ++i) {
      if (hal::Result r = rig_.force_sensors()[i].second->read(sensors[i].second); !r) {
        return finish(fault(r.message));
      }
    }
    in.sensors = &sensors;
    if (auto dead = check_devices_alive(watchdog_s)) return finish(std::move(*dead));

    CycleStep step = plan.step(in);
    if (step.end) return finish(std::move(*step.end));

    // Safety, as on hardware: the measured and commanded tip, the force the plan names, the
    // arm's conditioning at the measured joints.
    const Eigen::Isometry3d X_base_tip_rest = state.X_base_tool0 * X_tool0_tip_;
    const Eigen::Vector3d p_tip_cmd =
        robot_.chain.tool_pose(step.command.q_rad, X_tool0_tip_).translation();
    const auto J = robot_.chain.tool_jacobian(state.q_rad, X_tool0_tip_);
    const double det_J = J.cols() == 6 ? Eigen::Matrix<double, 6, 6>(J).determinant() : 1.0;
    step.jacobian_determinant = det_J;
    const SafetyInputs safety_in{in.t_s,
                                 state.q_rad,
                                 step.command.q_rad,
                                 step.command.qd_rad_s,
                                 X_base_tip_rest.translation(),
                                 p_tip_cmd,
                                 step.checked_force_N,
                                 det_J};
    if (auto v = safety_.check(safety_in)) {
      if (!plan.react_to(*v, in, step)) {
        std::string message =
            fmt::format("safety stop ({}) at t={:.3f} s: {}", v->check, v->t_s, v->message);
        return finish({RunStatus::safety_stop, std::move(message), std::move(v)});
      }
    }
    if (hal::Result r = rig_.arm().write(step.command); !r) {
      const bool refused_command = r.kind == hal::ErrorKind::bad_command;
      return finish(
          {refused_command ? RunStatus::safety_stop : RunStatus::hardware_fault, r.message, {}});
    }

    row.clear();
    plan.record(in, step, row);
    if (log && !row.empty()) log->row(row);
    if (log && log->failed()) return finish(io_error(log->failure()));
    if (options.output_failure) {
      if (std::string failure = options.output_failure(); !failure.empty()) {
        return finish(io_error(failure));
      }
    }
    compute_s.push_back(std::chrono::duration<double>(WallClock::now() - compute_start).count());
    if (options.progress) options.progress(in.t_s, plan.expected_end_s());
    if (options.stop_requested && options.stop_requested->load()) {
      if (auto end = plan.on_stop_request(in)) return finish(std::move(*end));
    }
    if (in.t_s >= options.duration_cap_s) {
      return finish({RunStatus::safety_stop,
                     fmt::format("duration_s ({} s) reached before the task finished",
                                 options.duration_cap_s),
                     {}});
    }
    if (auto end = plan.after_cycle(in)) return finish(std::move(*end));
  }
}

RunOutcome run_plan(hal::Rig& rig, const kinematics::RobotSpec& robot,
                    const Eigen::Isometry3d& X_tool0_tip, const SafetyMonitor& safety,
                    CyclePlan& plan, const RunOptions& options, LoopStats& stats) {
  ControlLoop loop(rig, robot, X_tool0_tip, safety);
  RunOutcome outcome = loop.run(plan, options);
  stats = loop.stats();
  return outcome;
}

}  // namespace testbed::tasks
