#pragma once
// An x-y chart of one or more series (lines or point markers) with title, axis labels and a
// legend below the axes, written as PNG and SVG by PLplot.
#include <filesystem>
#include <string>
#include <vector>

namespace testbed::report {

struct Series {
  enum class Style { kLine, kDashed, kPoints };
  std::string label;
  std::vector<double> x;
  std::vector<double> y;  // NaN breaks a line (and skips a point)
  Style style = Style::kLine;
  int colour = -1;  // palette index (plot_canvas.h); -1: the i-th series colour
};

inline constexpr double kLogDecades = 5;

struct LineChart {
  std::string title;
  std::string x_label;  // with units, e.g. "time [s]"
  std::string y_label;
  std::vector<Series> series;  // drawn in order: later series on top
  bool equal_aspect = false;   // one unit on x as long as one on y (paths in a plane)
  // Logarithmic y axis, for errors spanning decades (a 2 mm transient next to a 0.03 mm
  // steady state). Non-positive values are gaps; the axis spans at most kLogDecades below the
  // largest value so 1e-12 mm rest errors do not flatten everything else.
  bool log_y = false;
  int width = 1000;
  int height = 620;
};

// Writes `<stem>.png` and `<stem>.svg` (whichever the installed drivers allow) and returns
// the files written. Throws std::invalid_argument if no series has a finite point, since an
// empty chart says nothing and PLplot aborts the process on a degenerate window.
std::vector<std::filesystem::path> write_line_chart(const LineChart& chart,
                                                    const std::filesystem::path& stem);

}  // namespace testbed::report
