#include "runner/run_metrics.h"

#include <fmt/format.h>

namespace testbed::runner {

nlohmann::json make_metrics_json(const scenario::Scenario& s, const tasks::RunOutcome& outcome,
                                 const tasks::RunMetrics& run, double wall_time_s) {
  using nlohmann::json;
  json phases = json::array();
  for (const auto& p : run.phases) {
    phases.push_back({{"name", p.name}, {"t_start_s", p.t_start_s}, {"t_end_s", p.t_end_s}});
  }
  json j{
      {"scenario", s.name},
      {"cell", s.cell},
      {"seed", s.seed},
      {"backend", s.devices.arm.backend},
      {"backends",
       {{"arm", s.devices.arm.backend},
        {"tool_force", s.devices.tool_force.backend},
        {"plate", s.devices.plate.backend},
        {"wrist", s.devices.wrist.backend}}},
      {"outcome",
       {{"status", tasks::to_string(outcome.status)},
        {"message", outcome.message},
        {"t_end_s", outcome.t_end_s}}},
      {"run",
       {{"cycles", run.cycles},
        {"sim_time_s", run.t_end_s},
        {"control_rate_hz", s.control.rate_hz},
        {"wall_time_s", wall_time_s},
        {"realtime_factor", wall_time_s > 0 ? run.t_end_s / wall_time_s : 0.0},
        {"phases", phases}}},
  };
  if (outcome.violation) {
    j["outcome"]["safety_check"] = outcome.violation->check;
  }
  return j;
}

std::vector<std::string> add_loop_json(nlohmann::json& metrics, const tasks::LoopStats& loop) {
  std::vector<std::string> notes;
  if (loop.log_queue.dropped_rows > 0) {
    notes.push_back(fmt::format(
        "warning: the log queue was full {} times: {} rows of log.csv were dropped so the "
        "loop would not wait for the disk (metrics.json run.log_queue)\n",
        loop.log_queue.full_events, loop.log_queue.dropped_rows));
  }
  nlohmann::json& run = metrics["run"];
  run["real_time"] = loop.real_time;
  run["realtime_priority"] = loop.realtime_priority;
  run["missed_cycles"] = loop.missed_cycles;
  run["late_cycles"] = loop.late_cycles;
  if (loop.real_time) {
    // Sim runs never stall; their metrics stay as they were.
    run["stalled_cycles"] = loop.stalled_cycles;
    run["watchdog_s"] = loop.watchdog_s;
    if (loop.stalled_cycles > 0) {
      notes.push_back(
          fmt::format("note: {} states came more than {:.0f} control periods after the one before "
                      "(the longest gap {:.1f} ms; the watchdog stops at {:.1f} ms)\n",
                      loop.stalled_cycles, tasks::LoopStats::kStallPeriods, loop.dt_max_s * 1e3,
                      loop.watchdog_s * 1e3));
    }
  }
  run["cycle_period_s"] = {{"nominal", loop.period_s},
                           {"mean", loop.dt_mean_s},
                           {"p99", loop.dt_p99_s},
                           {"max", loop.dt_max_s}};
  run["cycle_compute_s"] = {{"p99", loop.compute_p99_s}, {"max", loop.compute_max_s}};
  run["log_queue"] = {{"capacity_rows", loop.log_queue.capacity_rows},
                      {"high_water_rows", loop.log_queue.high_water_rows},
                      {"full_events", loop.log_queue.full_events},
                      {"dropped_rows", loop.log_queue.dropped_rows},
                      {"rows_written", loop.log_queue.rows_written}};
  return notes;
}

}  // namespace testbed::runner
