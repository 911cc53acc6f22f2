#include "report/force_plots.h"

#include "report/force_series.h"
#include "report/metrics.h"
#include "report/plot_canvas.h"

namespace testbed::report {
namespace {

struct Estimate {
  const char* stem;
  const char* title;
  const char* column;    // log.csv
  const char* true_key;  // metrics.json
  const char* y_label;
  const char* unit;
};

constexpr Estimate kEstimates[] = {
    {"rls_estimates_stiffness", "RLS contact stiffness estimate", "rls_stiffness_N_m",
     "force_control.true_stiffness_N_m", "stiffness [N/m]", "N/m"},
    {"rls_estimates_damping", "RLS contact damping estimate", "rls_damping_N_s_m",
     "force_control.true_damping_N_s_m", "damping [N s/m]", "N s/m"},
};

// One estimate against its true value; no chart when the estimator never produced a number.
void add_estimate(std::vector<NamedChart>& charts, const RunData& run, const Estimate& e,
                  const std::string& who, const std::vector<double>& t,
                  const std::vector<size_t>& rows) {
  const std::vector<double>* values = run.log->find(e.column);
  if (!values) return;
  Series estimate{std::string(e.column) + " (RLS estimate)", t, pick_rows(*values, rows),
                  Series::Style::kLine, series_colour(0)};
  if (!any_finite(estimate.y)) return;
  LineChart chart{e.title + who, "time [s]", e.y_label, {estimate}};
  if (const auto truth = metric_number(run.flat, e.true_key)) {
    chart.series.push_back(level_line("true value (" + format_number(*truth) + " " + e.unit + ")",
                                      estimate, *truth, kForeground));
  }
  charts.push_back({e.stem, chart});
}

}  // namespace

std::vector<NamedChart> force_run_charts(const RunData& run, const std::string& who) {
  std::vector<NamedChart> charts;
  if (!run.log || !run.log->has("t_s") || !is_force_log(*run.log)) return charts;
  const CsvTable& log = *run.log;
  // From the approach on, so the contact transient before the loop starts shows too.
  const std::vector<size_t> rows = rows_from_phase(log, ForcePhase::kApproach);
  const std::vector<double> t = pick_rows(log.column("t_s"), rows);

  LineChart tracking{"Contact force tracking" + who, "time [s]", "force [N]", {}};
  for (const char* column : {"force_measured_N", "force_true_N"}) {
    if (const std::vector<double>* f = log.find(column)) {
      tracking.series.push_back({column, t, pick_rows(*f, rows)});
    }
  }
  // The reference last and dashed, on top of the responses it is compared with.
  tracking.series.push_back({"force_ref_N (reference)", t,
                             pick_rows(log.column("force_ref_N"), rows), Series::Style::kDashed,
                             kForeground});
  charts.push_back({"force_tracking", tracking});

  if (const std::vector<double>* v = log.find("velocity_cmd_m_s")) {
    std::vector<double> mm_s = pick_rows(*v, rows);
    for (double& x : mm_s) x *= 1000.0;
    charts.push_back({"force_command",
                      {"Controller velocity command along the tool axis" + who,
                       "time [s]",
                       "velocity command [mm/s]",
                       {{"velocity_cmd_m_s x 1000", t, mm_s}}}});
  }

  for (const Estimate& e : kEstimates) add_estimate(charts, run, e, who, t, rows);
  return charts;
}

}  // namespace testbed::report
