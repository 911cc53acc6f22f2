#include "report/comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/bar_chart.h"
#include "report/html_figure.h"
#include "report/html_page.h"
#include "report/line_chart.h"
#include "report/run_data.h"
#include "report/run_series.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMissing = "-";

bool in_section(const std::string& key, const std::string& section) {
  return key.size() > section.size() && key.compare(0, section.size(), section) == 0 &&
         (key[section.size()] == '.' || key[section.size()] == '[');
}

std::vector<std::string> table_columns(const std::vector<RunData>& runs,
                                       const ComparisonOptions& options) {
  std::vector<std::string> columns = options.key_metrics;
  for (const std::string& section : options.sections) {
    for (const RunData& run : runs) {
      for (const FlatMetric& m : run.flat) {
        if (m.value.is_number() && in_section(m.key, section) &&
            std::find(columns.begin(), columns.end(), m.key) == columns.end()) {
          columns.push_back(m.key);
        }
      }
    }
  }
  return columns;
}

std::string cell(const RunData& run, const std::string& key) {
  return metric_text(run.flat, key).value_or(kMissing);
}

std::string markdown_table(const std::vector<RunData>& runs,
                           const std::vector<std::string>& columns) {
  std::string out = "| run | folder |";
  std::string rule = "|---|---|";
  for (const std::string& c : columns) {
    out += " " + markdown_escape(c) + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (const RunData& run : runs) {
    out += "| " + markdown_escape(run.name()) + " | " + markdown_escape(run.dir.string()) + " |";
    for (const std::string& c : columns) out += " " + markdown_escape(cell(run, c)) + " |";
    out += "\n";
  }
  return out;
}

// On the page a metric is a row and a run a column: a comparison of a few runs over many
// metrics then fits a 1280 px window (the Markdown keeps a run per row, for diffs).
std::string html_table(const std::vector<RunData>& runs, const std::vector<std::string>& columns,
                       const fs::path& out_dir) {
  std::string out = "<table>\n<tr><th>metric</th>";
  for (const RunData& run : runs) {
    // Link the run's own report when it has one, relative so the folders can move together.
    std::string name = html_escape(run.name());
    if (const auto rel = path_from_page(run.dir / "report.html", out_dir)) {
      name = fmt::format("<a href=\"{}\">{}</a>", html_escape(url_path(*rel)), name);
    }
    out += fmt::format("<th title=\"{}\">{}</th>", html_escape(run.dir.string()), name);
  }
  out += "</tr>\n";
  for (const std::string& c : columns) {
    out += "<tr><td>" + html_escape(c) + "</td>";
    for (const RunData& run : runs) {
      const auto value = metric_number(run.flat, c);
      out += fmt::format("<td{}>{}</td>", value ? " class=\"num\"" : "",
                         html_escape(value ? format_for_page(*value) : cell(run, c)));
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::vector<fs::path> error_overlay(const std::vector<RunData>& runs, const fs::path& stem) {
  LineChart chart{"In-plane tip tracking error |tip - tip_ref| (x-y), all runs",
                  "time [s]",
                  "error [mm] (log scale)",
                  {}};
  chart.log_y = true;
  for (const RunData& run : runs) {
    if (!run.log || !run.log->has("t_s")) continue;
    if (auto e = tip_plane_error_mm(*run.log)) {
      chart.series.push_back({run.name(), run.log->column("t_s"), *e});
    }
  }
  if (chart.series.empty()) return {};
  try {
    return write_line_chart(chart, stem);
  } catch (const std::invalid_argument&) {
    return {};  // logs present but without a finite sample: nothing to overlay
  }
}

std::vector<fs::path> bars(const std::vector<RunData>& runs, const ComparisonOptions& options,
                           const fs::path& stem) {
  BarChart chart;
  chart.title = "Metrics by run";
  for (const RunData& run : runs) chart.groups.push_back(run.name());
  for (const std::string& metric : options.bar_metrics) {
    std::vector<double> row;
    bool any = false;
    for (const RunData& run : runs) {
      const auto v = metric_number(run.flat, metric);
      any = any || v.has_value();
      row.push_back(v.value_or(std::nan("")));
    }
    if (!any) continue;
    chart.metrics.push_back(metric);
    chart.values.push_back(row);
  }
  if (chart.metrics.empty()) return {};
  return write_bar_chart(chart, stem);
}

}  // namespace

std::vector<fs::path> write_comparison(const std::vector<fs::path>& run_dirs,
                                       const fs::path& out_dir, const ComparisonOptions& options) {
  if (run_dirs.empty()) throw std::invalid_argument("write_comparison: no run folders given");
  std::vector<RunData> runs;
  for (const fs::path& dir : run_dirs) runs.push_back(load_run(dir));
  fs::create_directories(out_dir);
  const std::vector<std::string> columns = table_columns(runs, options);

  std::vector<fs::path> written;
  const std::vector<fs::path> error_files = error_overlay(runs, out_dir / "comparison_error");
  const std::vector<fs::path> bar_files = bars(runs, options, out_dir / "comparison_bars");

  const fs::path md = out_dir / "comparison.md";
  std::string md_text = "# Run comparison\n\n" + markdown_table(runs, columns);
  if (!error_files.empty()) {
    md_text += "\n![tracking error](" + url_path(shown_file(error_files).filename()) + ")\n";
  }
  if (!bar_files.empty()) {
    md_text += "\n![metrics](" + url_path(shown_file(bar_files).filename()) + ")\n";
  }
  write_text_file(md, md_text);
  written.push_back(md);

  std::string body = "<h2>Metrics</h2>\n" + html_table(runs, columns, out_dir);
  body += "<p>\"-\": the run does not report this metric.</p>\n";
  if (!error_files.empty()) {
    body += "<h2>Tracking error</h2>\n" + html_figure(error_files, "In-plane tip error, all runs");
  }
  if (!bar_files.empty())
    body += "<h2>Key metrics</h2>\n" + html_figure(bar_files, "Metrics by run");
  const fs::path html = out_dir / "comparison.html";
  write_text_file(html, html_document("Run comparison", body));
  written.push_back(html);
  written.insert(written.end(), error_files.begin(), error_files.end());
  written.insert(written.end(), bar_files.begin(), bar_files.end());
  return written;
}

}  // namespace testbed::report
