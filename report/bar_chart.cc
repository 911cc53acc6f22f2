#include "report/bar_chart.h"

#include <fmt/format.h>
#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/chart_frame.h"
#include "report/plot_canvas.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

constexpr int kColumns = 3;

void draw_panel(plstream& pls, const std::string& metric, const std::vector<double>& values) {
  Range yr;
  yr.add(0.0);  // bars grow from zero, so zero is always in view
  for (const double v : values) yr.add(v);
  const bool all_positive = yr.lo >= 0;
  yr = yr.padded(0.15);
  if (all_positive) yr.lo = 0;  // no empty band under the baseline
  const double n = static_cast<double>(values.size());
  pls.wind(0.4, n + 0.6, yr.lo, yr.hi);
  // Up to 7 digits before PLplot switches to a "(x10^-2)" axis multiplier, which would sit on
  // the panel title; error metrics around 0.03 mm then read directly.
  pls.syax(7, 0);
  pls.col0(kGrid);
  pls.box("", 0, 0, "g", 0, 0);
  for (size_t i = 0; i < values.size(); ++i) {
    const double x = static_cast<double>(i) + 1;
    const double v = values[i];
    pls.col0(kForeground);
    if (!std::isfinite(v)) {
      pls.ptex(x, 0, 1, 0, 0.5, "-");
      continue;
    }
    PLFLT bx[4] = {x - 0.35, x - 0.35, x + 0.35, x + 0.35};
    PLFLT by[4] = {0, v, v, 0};
    pls.col0(series_colour(i));
    pls.fill(4, bx, by);
    pls.col0(kForeground);
    pls.line(4, bx, by);
    // The value above (or below) the bar, so readers need not estimate it from the axis; three
    // digits fit the bar width, the table has the rest.
    const double label_y = v >= 0 ? v + (yr.hi - yr.lo) * 0.035 : v - (yr.hi - yr.lo) * 0.06;
    pls.schr(0, 0.65);
    pls.ptex(x, label_y, 1, 0, 0.5, fmt::format("{:.3g}", v).c_str());
    pls.schr(0, 0.8);
  }
  pls.col0(kForeground);
  pls.box("bc", 0, 0, "bcnstv", 0, 0);
  // Section on its own line above the leaf name: long keys do not fit one panel width.
  const size_t dot = metric.find('.');
  pls.schr(0, 0.75);
  if (dot != std::string::npos) {
    pls.mtex("t", 2.6, 0.5, 0.5, plplot_escape(metric.substr(0, dot)).c_str());
  }
  pls.mtex("t", 1.0, 0.5, 0.5,
           plplot_escape(dot == std::string::npos ? metric : metric.substr(dot + 1)).c_str());
  pls.schr(0, 0.8);
}

}  // namespace

std::vector<std::filesystem::path> write_bar_chart(const BarChart& chart,
                                                   const std::filesystem::path& stem) {
  if (chart.metrics.empty() || chart.groups.empty()) {
    throw std::invalid_argument(chart.title + ": bar chart needs metrics and groups");
  }
  if (chart.values.size() != chart.metrics.size()) {
    throw std::invalid_argument(chart.title + ": one value row per metric expected");
  }
  for (const auto& row : chart.values) {
    if (row.size() != chart.groups.size()) {
      throw std::invalid_argument(chart.title + ": one value per group expected");
    }
  }
  const int columns = std::min(kColumns, static_cast<int>(chart.metrics.size()));
  const int rows = (static_cast<int>(chart.metrics.size()) + columns - 1) / columns;
  const int legend_rows = (static_cast<int>(chart.groups.size()) + 2) / 3;
  const int height = chart.height > 0 ? chart.height : 120 + 330 * rows + 30 * legend_rows;
  // Page fractions: title band at the top, legend band at the bottom, panels between.
  const double top = 1.0 - 70.0 / height;
  const double bottom = (40.0 + 30.0 * legend_rows) / height;
  std::vector<std::filesystem::path> written;
  for (const PlotDevice& device : available_plot_devices()) {
    std::filesystem::path file = stem;
    file += device.extension;
    PlotCanvas canvas(device, file, chart.width, height);
    plstream& pls = canvas.pls();
    pls.col0(kForeground);
    pls.vpor(0, 1, 0, 1);
    pls.wind(0, 1, 0, 1);
    pls.schr(0, 1.1);
    pls.ptex(0.5, 1.0 - 30.0 / height, 1, 0, 0.5, plplot_escape(chart.title).c_str());
    pls.schr(0, 0.8);
    const double cell_w = 1.0 / columns;
    const double cell_h = (top - bottom) / rows;
    for (size_t m = 0; m < chart.metrics.size(); ++m) {
      const int c = static_cast<int>(m) % columns;
      const int r = static_cast<int>(m) / columns;
      const double x0 = c * cell_w;
      const double y1 = top - r * cell_h;
      pls.vpor(x0 + cell_w * 0.2, x0 + cell_w * 0.95, y1 - cell_h * 0.9, y1 - cell_h * 0.15);
      draw_panel(pls, chart.metrics[m], chart.values[m]);
    }
    // The legend hangs below a thin viewport just above the page's bottom band.
    pls.vpor(0.05, 0.95, bottom, bottom + 0.001);
    pls.wind(0, 1, 0, 1);
    std::vector<LegendEntry> legend;
    for (size_t g = 0; g < chart.groups.size(); ++g) {
      legend.push_back({chart.groups[g], series_colour(g), LegendEntry::Kind::kBox});
    }
    pls.schr(0, 0.9);
    draw_legend_below(pls, legend, 3, 0.02);
    canvas.finish();
    written.push_back(file);
  }
  return written;
}

}  // namespace testbed::report
