#pragma once
// Several runs side by side: a metrics table, an overlay of their tracking errors and bar
// charts of chosen metrics.
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::report {

struct ComparisonOptions {
  // Columns every table has, whether or not a run reports them (missing shows "-").
  std::vector<std::string> key_metrics = {"outcome.status", "tracking.draw_tip_error_rms_mm",
                                          "tracking.draw_tip_error_max_mm",
                                          "force.tool_force_mean_drawing_N"};
  // Sections whose numeric leaves are all added as columns: the union over the runs, so a
  // metric only some runs have still shows (as "-" for the others).
  std::vector<std::string> sections = {"square", "lines"};
  // Metrics drawn as bars; those no run has are left out.
  std::vector<std::string> bar_metrics = {
      "tracking.draw_tip_error_rms_mm",  "tracking.draw_tip_error_max_mm",
      "force.tool_force_mean_drawing_N", "square.perimeter_error_mm",
      "square.side_x_error_mm",          "square.side_y_error_mm"};
};

// Reads every run folder (throws std::runtime_error naming the path of the first missing
// folder or metrics.json, before writing anything) and writes into `out_dir` (created):
//   comparison.md, comparison.html    one row per run ("<scenario> (<folder>)"), one column
//                                      per metric; the HTML also shows both plots
//   comparison_error.png / .svg       in-plane tip error vs time, all runs overlaid (runs
//                                      without log.csv are left out of it)
//   comparison_bars.png / .svg        one bar panel per bar metric, one bar per run
// Returns the files written.
std::vector<std::filesystem::path> write_comparison(
    const std::vector<std::filesystem::path>& run_dirs, const std::filesystem::path& out_dir,
    const ComparisonOptions& options = {});

}  // namespace testbed::report
