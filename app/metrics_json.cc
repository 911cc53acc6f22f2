#include "app/metrics_json.h"

#include <fmt/format.h>

namespace testbed::app {

nlohmann::json make_metrics_json(const scenario::Scenario& s, const tasks::RunOutcome& outcome,
                                 const tasks::RunMetrics& run, const tasks::InkMetrics& ink,
                                 double wall_time_s) {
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
      {"tracking",
       {{"path_position_error_max_mm", run.path_position_error_max_m * 1e3},
        {"path_rotation_error_max_deg", run.path_rotation_error_max_rad * 180.0 / M_PI},
        {"final_position_error_cm", run.path_final_position_error_m * 1e2},
        {"draw_tip_error_max_mm", run.draw_tracking_error_max_m * 1e3},
        {"draw_tip_error_rms_mm", run.draw_tracking_error_rms_m * 1e3},
        {"draw_samples", run.draw_samples}}},
      {"force",
       {{"tool_force_max_N", run.tool_force_max_N},
        {"tool_force_mean_drawing_N", run.tool_force_mean_drawing_N}}},
      {"ink",
       {{"strokes", ink.strokes},
        {"samples", ink.samples},
        {"single_sample_dropouts", ink.single_sample_dropouts},
        {"length_mm", ink.length_m * 1e3},
        {"extent_x_mm", ink.extent_x_m * 1e3},
        {"extent_y_mm", ink.extent_y_m * 1e3},
        {"center_on_paper_mm", {ink.center_x_m * 1e3, ink.center_y_m * 1e3}},
        {"force_mean_N", ink.force_mean_N},
        {"force_max_N", ink.force_max_N},
        {"z_mean_base_mm", ink.z_mean_base_m * 1e3}}},
  };
  if (outcome.violation) {
    j["outcome"]["safety_check"] = outcome.violation->check;
  }
  if (s.task.type == "draw_square" && ink.samples > 0) {
    // Measured on the tip centre line (the ink samples), so the pen width is not included.
    const double side_mm = s.task.square.side_m * 1e3;
    j["square"] = {{"commanded_side_mm", side_mm},
                   {"side_x_mm", ink.extent_x_m * 1e3},
                   {"side_y_mm", ink.extent_y_m * 1e3},
                   {"side_x_error_mm", ink.extent_x_m * 1e3 - side_mm},
                   {"side_y_error_mm", ink.extent_y_m * 1e3 - side_mm},
                   {"perimeter_mm", ink.length_m * 1e3},
                   {"perimeter_error_mm", ink.length_m * 1e3 - 4 * side_mm}};
  }
  return j;
}

void add_loop_json(nlohmann::json& metrics, const tasks::LoopStats& loop) {
  if (loop.log_queue.dropped_rows > 0) {
    fmt::print(stderr,
               "warning: the log queue was full {} times: {} rows of log.csv were dropped so the "
               "loop would not wait for the disk (metrics.json run.log_queue)\n",
               loop.log_queue.full_events, loop.log_queue.dropped_rows);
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
      fmt::print(stderr,
                 "note: {} states came more than {:.0f} control periods after the one before "
                 "(the longest gap {:.1f} ms; the watchdog stops at {:.1f} ms)\n",
                 loop.stalled_cycles, tasks::LoopStats::kStallPeriods, loop.dt_max_s * 1e3,
                 loop.watchdog_s * 1e3);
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
}

nlohmann::json make_lines_json(const tasks::TwoLinesMetrics& m, const tasks::LinesTarget& target) {
  const auto mm = [](double m_value) { return m_value * 1e3; };
  return {{"strokes", m.strokes},
          {"target_length_mm", mm(target.length_m)},
          {"target_spacing_mm", mm(target.spacing_m)},
          {"line1_length_mm", mm(m.line1.length_m)},
          {"line2_length_mm", mm(m.line2.length_m)},
          {"spacing_mm", mm(m.spacing_m)},
          {"angle_deg", m.angle_deg},
          {"line1_straightness_mm", mm(m.line1.straightness_m)},
          {"line2_straightness_mm", mm(m.line2.straightness_m)},
          {"start_point_error_mm", mm(m.start_error_m)},
          {"end_point_error_mm", mm(m.end_error_m)},
          {"taught_start_on_paper_mm", {mm(target.taught_start.x()), mm(target.taught_start.y())}},
          {"taught_end_on_paper_mm", {mm(target.taught_end.x()), mm(target.taught_end.y())}}};
}

}  // namespace testbed::app
