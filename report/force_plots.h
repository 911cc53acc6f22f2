#pragma once
// The per-run charts of a force-control run (see force_series.h for the log columns), built
// but not drawn, so run_plots.cc writes them like every other run plot.
#include <string>
#include <vector>

#include "report/line_chart.h"
#include "report/run_data.h"

namespace testbed::report {

struct NamedChart {
  std::string stem;  // file name without extension
  LineChart chart;
};

// Empty unless the run's log has force_ref_N; otherwise, from the approach phase on:
//   force_tracking           force_ref_N, force_true_N, force_measured_N vs time [N]
//   force_command            velocity_cmd_m_s vs time [mm/s]
// and, when the RLS columns have a finite value (impedance_rls runs):
//   rls_estimates_stiffness  rls_stiffness_N_m vs time, metrics true_stiffness_N_m dashed
//   rls_estimates_damping    rls_damping_N_s_m vs time, metrics true_damping_N_s_m dashed
// `who` is appended to each title (" - <run name>").
std::vector<NamedChart> force_run_charts(const RunData& run, const std::string& who);

}  // namespace testbed::report
