#pragma once
// The force-control study: the controllers' step responses side by side (tables, an overlay
// of the responses, RLS stiffness convergence), next to the thesis' published numbers and the
// contact identification results, as one folder a person opens in a browser.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/force_table.h"

namespace testbed::report {

struct ForceStudyEntry {
  std::string label;              // row name, e.g. "PID"
  std::filesystem::path run_dir;  // a force-control run folder (metrics.json, log.csv)
};

// Runs that belong together beyond the controller comparison, e.g. a stiffness sweep.
struct ForceStudyTable {
  std::string title;  // e.g. "Impedance RLS across plate stiffness"
  std::vector<ForceStudyEntry> entries;
};

struct ForceStudyInput {
  std::string title = "Force control study";
  std::vector<ForceStudyEntry> controllers;  // the controller step runs
  std::vector<ForceStudyTable> extra_tables;
  std::vector<ForceBaselineRow> baseline;  // shown in the controller table beside our rows
  // A folder of identification results, shown if present: every *.png embedded, summary.md
  // quoted, every *.md and *.json linked.
  std::optional<std::filesystem::path> identification_dir;
};

// Table 3.1 of the thesis (step-response metrics per controller), as published.
std::vector<ForceBaselineRow> thesis_table_3_1();

// Reads every run folder (throws std::runtime_error naming the first missing folder or
// metrics.json, before writing anything; std::invalid_argument if no run is given) and
// writes into `out_dir` (created):
//   force_table.md, force_table.csv  one row per run and table (force_table.h columns); the
//                                     CSV has every table, told apart by its first column
//   step_overlay.png / .svg          force_true_N vs time since force_control.t_control_start_s
//                                     for each controller run, the first run's reference dashed
//   rls_convergence.png / .svg       rls_stiffness_N_m vs the same time for every run that has
//                                     an estimate, true stiffness dashed
//   report.html                       the tables, plots and identification results, with links
//                                     to each run's report.html by relative path
// A plot with no data (no logs, no RLS run) is left out. Returns the files written.
std::vector<std::filesystem::path> write_force_study(const ForceStudyInput& input,
                                                     const std::filesystem::path& out_dir);

}  // namespace testbed::report
