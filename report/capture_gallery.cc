#include "report/capture_gallery.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <vector>

#include "outputs/csv_line.h"
#include "report/csv_table.h"
#include "report/text_escape.h"

namespace testbed::report {

namespace fs = std::filesystem;

namespace {

// Force (N) against time around t_capture_s: measured, true (where known), the reference.
std::string force_trace_svg(const CsvTable& log, double t_capture_s) {
  constexpr double kW = 220.0, kH = 90.0, kBefore = 1.0, kAfter = 0.3;
  const std::vector<double>& t = log.column("t_s");
  const std::vector<double>* series[3] = {log.find("force_ref_N"), log.find("force_true_N"),
                                          log.find("force_measured_N")};
  double f_max = 1.0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_capture_s - kBefore || t[i] > t_capture_s + kAfter) continue;
    for (const auto* s : series) {
      if (s && std::isfinite((*s)[i])) f_max = std::max(f_max, (*s)[i]);
    }
  }
  f_max *= 1.15;
  const auto x_of = [&](double ti) {
    return (ti - (t_capture_s - kBefore)) / (kBefore + kAfter) * kW;
  };
  const auto y_of = [&](double f) { return kH - std::clamp(f, 0.0, f_max) / f_max * kH; };
  const char* styles[3] = {"stroke:#888;stroke-dasharray:4 3", "stroke:#000",
                           "stroke:#1f77b4;stroke-opacity:0.7"};
  std::string svg = fmt::format(
      "<svg width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" role=\"img\" "
      "aria-label=\"force around the capture\"><rect width=\"{0}\" height=\"{1}\" fill=\"#fff\" "
      "stroke=\"#ccc\"/>",
      kW, kH);
  for (int k = 0; k < 3; ++k) {
    if (!series[k]) continue;
    std::string points;
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i] < t_capture_s - kBefore || t[i] > t_capture_s + kAfter) continue;
      const double f = (*series[k])[i];
      if (!std::isfinite(f)) continue;
      points += fmt::format("{:.1f},{:.1f} ", x_of(t[i]), y_of(f));
    }
    svg += fmt::format("<polyline fill=\"none\" style=\"{}\" points=\"{}\"/>", styles[k], points);
  }
  svg += fmt::format(
      "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"0\" y2=\"{1}\" stroke=\"#d62728\"/>"
      "<text x=\"3\" y=\"11\" font-size=\"10\">{2:.1f} N</text></svg>",
      x_of(t_capture_s), kH, f_max);
  return svg;
}

}  // namespace

std::string capture_gallery_section(const fs::path& run_dir) {
  std::ifstream in(run_dir / "captures.csv");
  if (!in) return {};
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = outputs::split_csv_line(line);
  const auto col = [&header](const char* name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::optional<CsvTable> log;
  if (fs::exists(run_dir / "log.csv")) log = CsvTable::read(run_dir / "log.csv");
  std::string cards;
  int n = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = outputs::split_csv_line(line);
    if (c.size() != header.size()) continue;
    ++n;
    const double t_s = std::stod(c[col("t_s")]);
    cards += fmt::format(
        "<figure class=\"capture\"><img src=\"{}\" width=\"160\" height=\"160\" alt=\"capture {} "
        "on {}\">{}<figcaption>#{} {} t = {:.3f} s<br>ref {} N, true {} N, measured {} N<br>"
        "area {} mm&sup2;, sharpness {}</figcaption></figure>\n",
        html_escape(url_path(c[col("file")])), html_escape(c[col("index")]),
        html_escape(c[col("sensor")]), log ? force_trace_svg(*log, t_s) : std::string(),
        html_escape(c[col("index")]), html_escape(c[col("sensor")]), t_s,
        html_escape(c[col("force_ref_N")]), html_escape(c[col("force_true_N")]),
        html_escape(c[col("force_measured_N")]), html_escape(c[col("contact_area_mm2")]),
        html_escape(c[col("sharpness")]));
  }
  if (n == 0) return {};
  return fmt::format(
      "<h2>Fingerprint captures ({})</h2>\n<p>Each image with the force around it (1 s before to "
      "0.3 s after; red: the capture; black: true force, blue: measured, grey dashed: the "
      "reference).</p>\n<style>figure.capture{{display:inline-block;width:230px;margin:4px;"
      "vertical-align:top;font-size:12px}}figure.capture img{{image-rendering:pixelated}}</style>\n"
      "<div class=\"gallery\">\n{}</div>\n",
      n, cards);
}

}  // namespace testbed::report
