#pragma once
// Quantities drawn from a force-control run (IRB120 probe pressed on a plate): row selections
// by phase, time since the force loop started, and reference levels from metrics.json.
//
// Log columns used (log.csv):
//   t_s               absolute sim time [s]
//   phase             0 move_home, 1 tare, 2 approach, 3 force_control, 4 retract
//   force_ref_N       force reference [N]; NaN outside force_control (marks a force log)
//   force_true_N      simulator contact force at the loop sensor [N]
//   force_measured_N  the loop sensor's tared, noisy reading [N]
//   velocity_cmd_m_s  controller output along the tool axis [m/s]
//   rls_stiffness_N_m, rls_damping_N_s_m  RLS estimates; NaN unless impedance_rls
#include <optional>
#include <string>
#include <vector>

#include "report/csv_table.h"
#include "report/line_chart.h"
#include "report/run_data.h"

namespace testbed::report {

enum class ForcePhase { kMoveHome = 0, kTare = 1, kApproach = 2, kForceControl = 3, kRetract = 4 };

// A force-control log is one with a force reference column.
bool is_force_log(const CsvTable& log);

// Indices of the rows whose phase is at least `first` (every row if there is no phase column).
std::vector<size_t> rows_from_phase(const CsvTable& log, ForcePhase first);
// Indices of the rows in exactly `phase` (every row if there is no phase column).
std::vector<size_t> rows_in_phase(const CsvTable& log, ForcePhase phase);
// values[rows[0]], values[rows[1]], ...
std::vector<double> pick_rows(const std::vector<double>& values, const std::vector<size_t>& rows);

bool any_finite(const std::vector<double>& values);

// When the force loop started [s, sim time]: metrics force_control.t_control_start_s, else
// the first logged row in force_control, else nullopt.
std::optional<double> control_start_s(const RunData& run);

// A dashed horizontal line at `value` across the x span where `over` has finite points: a
// true value to judge an estimate against. `over` must have a finite point.
Series level_line(const std::string& label, const Series& over, double value, int colour);

}  // namespace testbed::report
