#include "report/run_plots.h"

#include <stdexcept>

#include "report/force_plots.h"
#include "report/line_chart.h"
#include "report/plot_canvas.h"
#include "report/run_series.h"

namespace testbed::report {
namespace {

void add_plot(std::vector<RunPlot>& plots, const std::filesystem::path& dir,
              const std::string& stem, const LineChart& chart) {
  if (chart.series.empty()) return;
  try {
    plots.push_back({stem, chart.title, write_line_chart(chart, dir / stem)});
  } catch (const std::invalid_argument&) {
    // Columns present but all NaN (e.g. a run that aborted on its first cycle): no plot.
  }
}

}  // namespace

std::vector<RunPlot> write_run_plots(const RunData& run, const std::filesystem::path& plots_dir) {
  std::vector<RunPlot> plots;
  std::filesystem::create_directories(plots_dir);
  const std::string who = " - " + run.name();
  if (run.log && run.log->has("t_s")) {
    const CsvTable& log = *run.log;
    const std::vector<double>& t = log.column("t_s");

    LineChart error{"Tip tracking error" + who, "time [s]", "error [mm] (log scale)", {}};
    error.log_y = true;
    if (auto e = tip_error_mm(log)) error.series.push_back({"|tip - tip_ref| (3-D)", t, *e});
    if (auto e = tip_plane_error_mm(log)) {
      error.series.push_back({"|tip - tip_ref| in paper plane (x-y)", t, *e});
    }
    if (auto e = scaled_column(log, "pos_error_mm", 1.0)) {
      error.series.push_back({"pos_error_mm (controller)", t, *e});
    }
    add_plot(plots, plots_dir, "tracking_error", error);

    LineChart rotation{"Tool rotation error" + who, "time [s]", "rotation error [deg]", {}};
    if (auto e = scaled_column(log, "rot_error_deg", 1.0)) {
      rotation.series.push_back({"rot_error_deg", t, *e});
    }
    add_plot(plots, plots_dir, "rotation_error", rotation);

    LineChart force{"Tool force" + who, "time [s]", "force [N]", {}};
    if (auto f = scaled_column(log, "tool_force_N", 1.0)) {
      force.series.push_back({"tool_force_N", t, *f});
    }
    add_plot(plots, plots_dir, "tool_force", force);
  }

  LineChart path{"Tip path in the paper plane (robot base frame)" + who, "x [mm]", "y [mm]", {}};
  path.equal_aspect = true;
  path.height = 800;
  // Ink underneath, then the actual path, then the desired one dashed on top: at 0.03 mm
  // error the lines coincide, and the dashes keep both visible.
  if (run.ink) {
    const auto x = scaled_column(*run.ink, "x", 1000.0);
    const auto y = scaled_column(*run.ink, "y", 1000.0);
    if (x && y)
      path.series.push_back({"ink (ink.csv)", *x, *y, Series::Style::kPoints, series_colour(2)});
  }
  if (run.log) {
    const auto tip_x = scaled_column(*run.log, "tip_x_m", 1000.0);
    const auto tip_y = scaled_column(*run.log, "tip_y_m", 1000.0);
    const auto ref_x = scaled_column(*run.log, "tip_ref_x_m", 1000.0);
    const auto ref_y = scaled_column(*run.log, "tip_ref_y_m", 1000.0);
    if (tip_x && tip_y)
      path.series.push_back(
          {"actual (tip)", *tip_x, *tip_y, Series::Style::kLine, series_colour(0)});
    if (ref_x && ref_y) {
      path.series.push_back(
          {"desired (tip_ref)", *ref_x, *ref_y, Series::Style::kDashed, kForeground});
    }
  }
  add_plot(plots, plots_dir, "tip_path", path);

  for (const NamedChart& c : force_run_charts(run, who))
    add_plot(plots, plots_dir, c.stem, c.chart);
  return plots;
}

}  // namespace testbed::report
