#pragma once
// The standard plots of one run, drawn from its log.csv and ink.csv.
#include <filesystem>
#include <string>
#include <vector>

#include "report/run_data.h"

namespace testbed::report {

struct RunPlot {
  std::string stem;                          // file name without extension, e.g. "tracking_error"
  std::string title;                         // caption for the page
  std::vector<std::filesystem::path> files;  // what was written (.png, .svg)
};

// Writes into `plots_dir` (created if needed), each only when its columns exist:
//   tracking_error  |tip - tip_ref| (3-D and in-plane) and pos_error_mm vs time [mm]
//   rotation_error  rot_error_deg vs time [deg]
//   tip_path        tip_ref vs tip in the paper plane (x-y) plus ink.csv points [mm]
//   tool_force      tool_force_N vs time [N]
// and for force-control runs the charts of force_plots.h (force_tracking, force_command,
// rls_estimates_stiffness, rls_estimates_damping).
std::vector<RunPlot> write_run_plots(const RunData& run, const std::filesystem::path& plots_dir);

}  // namespace testbed::report
