#include "report/line_chart.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/chart_frame.h"
#include "report/plot_canvas.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

// Draws the finite runs of a series as separate polylines, so NaN gaps stay gaps.
void draw_line(plstream& pls, const Series& s) {
  std::vector<PLFLT> x, y;
  auto flush = [&] {
    if (x.size() >= 2) pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
    x.clear();
    y.clear();
  };
  const size_t n = std::min(s.x.size(), s.y.size());
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
      x.push_back(s.x[i]);
      y.push_back(s.y[i]);
    } else {
      flush();
    }
  }
  flush();
}

// Points are small filled octagons, 2 px in radius (the size the legend's bullet glyph draws):
// a bullet glyph per point went through the font layout each time, 0.4 M instructions a point,
// which made a drawing's ink (thousands of samples) the most expensive part of its report. The
// crude mem driver gets PLplot's own dot marker.
void draw_points(plstream& pls, const Series& s, bool crude, int page_width_px,
                 int page_height_px) {
  std::vector<PLFLT> x, y;
  const size_t n = std::min(s.x.size(), s.y.size());
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
      x.push_back(s.x[i]);
      y.push_back(s.y[i]);
    }
  }
  if (x.empty()) return;
  if (crude) {
    pls.poin(static_cast<PLINT>(x.size()), x.data(), y.data(), 1);
    return;
  }
  // World units per pixel, from the viewport (page fractions) and the window (world units).
  PLFLT vx0, vx1, vy0, vy1, wx0, wx1, wy0, wy1;
  pls.gvpd(vx0, vx1, vy0, vy1);
  pls.gvpw(wx0, wx1, wy0, wy1);
  constexpr double kRadiusPx = 2.0;
  const double rx = kRadiusPx * (wx1 - wx0) / ((vx1 - vx0) * page_width_px);
  const double ry = kRadiusPx * (wy1 - wy0) / ((vy1 - vy0) * page_height_px);
  constexpr int kSides = 8;
  PLFLT px[kSides], py[kSides];
  for (size_t i = 0; i < x.size(); ++i) {
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * M_PI * (k + 0.5) / kSides;
      px[k] = x[i] + rx * std::cos(a);
      py[k] = y[i] + ry * std::sin(a);
    }
    pls.fill(kSides, px, py);
  }
}

void draw(PlotCanvas& canvas, const LineChart& chart, Range xr, Range yr) {
  plstream& pls = canvas.pls();
  pls.schr(0, 0.9);
  // Room below the axes for the x label and the legend rows, in pixels: character sizes are
  // absolute, so page fractions would crowd short pages.
  const int legend_rows = static_cast<int>((chart.series.size() + 2) / 3);
  const double bottom = (95.0 + 30.0 * legend_rows) / chart.height;
  const double top = 1.0 - 60.0 / chart.height;
  pls.vpor(0.1, 0.96, bottom, top);
  if (chart.equal_aspect) {
    // Widen whichever range is short so the window has the viewport's shape in page units.
    PLFLT xmin, xmax, ymin, ymax;
    pls.gvpd(xmin, xmax, ymin, ymax);
    const double page_aspect = chart.height / static_cast<double>(chart.width);
    const double view_aspect = (ymax - ymin) / (xmax - xmin) * page_aspect;
    const double data_aspect = (yr.hi - yr.lo) / (xr.hi - xr.lo);
    if (data_aspect < view_aspect) {
      const double grow = ((xr.hi - xr.lo) * view_aspect - (yr.hi - yr.lo)) / 2;
      yr.lo -= grow;
      yr.hi += grow;
    } else {
      const double grow = ((yr.hi - yr.lo) / view_aspect - (xr.hi - xr.lo)) / 2;
      xr.lo -= grow;
      xr.hi += grow;
    }
  }
  pls.wind(xr.lo, xr.hi, yr.lo, yr.hi);
  pls.col0(kGrid);
  pls.width(1.0);
  pls.box("g", 0, 0, chart.log_y ? "gl" : "g", 0, 0);
  pls.col0(kForeground);
  pls.box("bcnst", 0, 0, chart.log_y ? "bcnstvl" : "bcnstv", 0, 0);
  pls.lab(plplot_escape(chart.x_label).c_str(), plplot_escape(chart.y_label).c_str(),
          plplot_escape(chart.title).c_str());
  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < chart.series.size(); ++i) {
    const Series& s = chart.series[i];
    const int colour = s.colour >= 0 ? s.colour : series_colour(i);
    pls.col0(colour);
    if (s.style != Series::Style::kPoints) {
      pls.width(2.0);
      pls.lsty(s.style == Series::Style::kDashed ? 2 : 1);
      draw_line(pls, s);
      pls.lsty(1);
    } else {
      pls.schr(0, 0.5);
      draw_points(pls, s, canvas.crude(), chart.width, chart.height);
      pls.schr(0, 0.9);
    }
    legend.push_back(
        {s.label, colour,
         s.style == Series::Style::kPoints ? LegendEntry::Kind::kSymbol : LegendEntry::Kind::kLine,
         s.style == Series::Style::kDashed ? 2 : 1});
  }
  pls.width(1.0);
  // The legend's offset is in viewport heights; 62 px clears the x label.
  draw_legend_below(pls, legend, 3, 62.0 / chart.height / (top - bottom));
}

}  // namespace

std::vector<std::filesystem::path> write_line_chart(const LineChart& chart,
                                                    const std::filesystem::path& stem) {
  // PLplot draws log axes over log10 data; transform a copy so callers keep plain values.
  LineChart transformed;
  if (chart.log_y) {
    transformed = chart;
    for (Series& s : transformed.series) {
      for (double& v : s.y) v = v > 0 ? std::log10(v) : std::nan("");
    }
  }
  const LineChart& data = chart.log_y ? transformed : chart;
  Range xr, yr;
  for (const Series& s : data.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
    }
  }
  if (xr.empty || yr.empty) {
    throw std::invalid_argument(chart.title + ": no finite data to plot");
  }
  xr = chart.equal_aspect ? xr.padded(0.05) : xr.padded(0.0);
  if (chart.log_y) yr.lo = std::max(yr.lo, yr.hi - kLogDecades);
  yr = yr.padded(0.05);
  std::vector<std::filesystem::path> written;
  for (const PlotDevice& device : available_plot_devices()) {
    std::filesystem::path file = stem;
    file += device.extension;
    PlotCanvas canvas(device, file, chart.width, chart.height);
    draw(canvas, data, xr, yr);
    canvas.finish();
    written.push_back(file);
  }
  return written;
}

}  // namespace testbed::report
