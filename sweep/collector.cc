#include "sweep/collector.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "analysis/statistics.h"
#include "report/html_figure.h"
#include "report/html_page.h"
#include "report/line_chart.h"
#include "report/metrics.h"
#include "report/plot_canvas.h"
#include "report/text_escape.h"
#include "sweep/run_record.h"

namespace testbed::sweep {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Row {
  const SweepRun* run;
  RunRecord record;
  std::vector<double> figures;  // NaN: not in metrics.json (or the run did not finish)
};

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::optional<double> as_number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

const char* state_name(RunRecord::State s) {
  switch (s) {
    case RunRecord::State::kFinished:
      return "finished";
    case RunRecord::State::kFailed:
      return "failed";
    case RunRecord::State::kMissing:
      return "missing";
  }
  return "missing";
}

void write_table(const SweepFile& sweep, const std::vector<Row>& rows, const fs::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "index,status,exit_code";
  for (const std::string& k : sweep.swept_keys()) out << "," << csv_cell(k);
  for (const Figure& f : sweep.figures) out << "," << csv_cell(f.name);
  out << "\n";
  for (const Row& r : rows) {
    out << r.run->index << "," << state_name(r.record.state) << ",";
    if (r.record.state != RunRecord::State::kMissing) out << r.record.exit_code;
    for (const auto& [key, value] : r.run->values) out << "," << csv_cell(value);
    for (double v : r.figures) out << "," << (std::isfinite(v) ? report::format_number(v) : "");
    out << "\n";
  }
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
}

// Each figure against each swept key whose values are all numbers; one colour per
// combination of the swept keys that are not (e.g. the controller type): every run as a point,
// and a line through the mean at each value.
std::vector<std::string> write_plots(const SweepFile& sweep, const std::vector<Row>& rows,
                                     const fs::path& out_dir) {
  const std::vector<std::string> keys = sweep.swept_keys();
  std::vector<bool> numeric(keys.size(), true);
  for (const Row& r : rows) {
    for (size_t k = 0; k < keys.size(); ++k) {
      if (!as_number(r.run->values[k].second)) numeric[k] = false;
    }
  }
  std::vector<std::string> html;
  fs::create_directories(out_dir / "plots");
  for (size_t f = 0; f < sweep.figures.size(); ++f) {
    for (size_t k = 0; k < keys.size(); ++k) {
      if (!numeric[k]) continue;
      std::map<std::string, std::map<double, std::vector<double>>> groups;
      std::map<std::string, int> lacking;  // finished runs without the figure, per group
      std::set<double> xs;
      for (const Row& r : rows) {
        if (r.record.state != RunRecord::State::kFinished) continue;
        std::string group;
        for (size_t c = 0; c < keys.size(); ++c) {
          if (!numeric[c]) group += (group.empty() ? "" : ", ") + r.run->values[c].second;
        }
        const double x = *as_number(r.run->values[k].second);
        xs.insert(x);
        if (std::isfinite(r.figures[f])) {
          groups[group][x].push_back(r.figures[f]);
        } else {
          ++lacking[group];
        }
      }
      report::LineChart chart;
      chart.title = report::plplot_escape(sweep.figures[f].name + " against " + keys[k]);
      chart.x_label = report::plplot_escape(keys[k]);
      chart.y_label = report::plplot_escape(sweep.figures[f].name);
      int colour = 0;
      for (const auto& [group, by_x] : groups) {
        report::Series points{group.empty() ? "runs" : group + " (runs)",
                              {},
                              {},
                              report::Series::Style::kPoints,
                              report::series_colour(colour)};
        report::Series mean{group.empty() ? "mean" : group + " (mean)",
                            {},
                            {},
                            report::Series::Style::kLine,
                            report::series_colour(colour)};
        ++colour;
        for (const double x : xs) {
          const auto at = by_x.find(x);
          mean.x.push_back(x);
          if (at == by_x.end()) {
            // No run of this group has the figure here: a gap, not a line across.
            mean.y.push_back(kNaN);
            continue;
          }
          for (double y : at->second) {
            points.x.push_back(x);
            points.y.push_back(y);
          }
          mean.y.push_back(analysis::mean(at->second));
        }
        chart.series.push_back(std::move(points));
        if (by_x.size() > 1) chart.series.push_back(std::move(mean));
      }
      // Runs without the figure (a step that never settled) are not drawn: the caption says
      // how many, so a short line is not read as a good one.
      std::string caption = sweep.figures[f].name + " against " + keys[k];
      if (!lacking.empty()) {
        std::string list;
        for (const auto& [group, n] : lacking) {
          list +=
              fmt::format("{}{} {}", list.empty() ? "" : ", ", group.empty() ? "runs" : group, n);
        }
        caption += fmt::format(" (finished runs without the figure, not drawn: {})", list);
      }
      const std::string stem = fmt::format("{}_vs_{}", sweep.figures[f].name, keys[k]);
      try {
        const auto files = report::write_line_chart(chart, out_dir / "plots" / stem);
        html.push_back(report::html_figure(files, caption, "plots"));
      } catch (const std::invalid_argument&) {
        html.push_back(fmt::format("<p>{} against {}: no run has the figure.</p>",
                                   report::html_escape(sweep.figures[f].name),
                                   report::html_escape(keys[k])));
      }
    }
  }
  return html;
}

std::string runs_list(const std::vector<int>& indices) {
  std::string s;
  for (int i : indices) s += fmt::format("{}{:04d}", s.empty() ? "" : ", ", i);
  return s;
}

void write_page(const SweepFile& sweep, const std::vector<Row>& rows, const CollectSummary& sum,
                const std::vector<std::string>& plots, const fs::path& file) {
  using report::html_escape;
  std::string body = fmt::format("<h1>Sweep {}</h1>\n", html_escape(sweep.name));
  body += fmt::format(
      "<p>{} runs of <code>{}</code> from <code>{}</code>: {} finished, {} failed, {} "
      "missing. Table: <a href=\"results.csv\">results.csv</a>.</p>\n",
      rows.size(), html_escape(sweep.base.filename().string()),
      html_escape(sweep.file.filename().string()), sum.finished, sum.failed.size(),
      sum.missing.size());
  if (!sum.missing.empty()) {
    body += fmt::format("<p>Missing runs (not run yet, or interrupted): {}</p>\n",
                        runs_list(sum.missing));
  }
  if (!sum.failed.empty()) {
    body +=
        "<h2>Failed runs</h2>\n<table><tr><th>run</th><th>exit code</th><th>values</th>"
        "<th>last lines of stderr</th></tr>\n";
    for (const FailedRun& f : sum.failed) {
      body += fmt::format("<tr><td>{:04d}</td><td>{}</td><td>{}</td><td><pre>{}</pre></td></tr>\n",
                          f.index, f.exit_code, html_escape(rows[f.index].run->label()),
                          html_escape(f.message));
    }
    body += "</table>\n";
  }
  body += "<h2>Figures</h2>\n";
  for (const std::string& p : plots) body += p + "\n";
  report::write_text_file(file, report::html_document("Sweep " + sweep.name, body));
}

}  // namespace

CollectSummary collect_sweep(const SweepFile& sweep, const std::vector<SweepRun>& runs,
                             const fs::path& out_dir) {
  CollectSummary sum;
  std::vector<Row> rows;
  for (const SweepRun& run : runs) {
    const fs::path dir = run_dir(out_dir, run.index);
    Row row{&run, read_run_record(dir), std::vector<double>(sweep.figures.size(), kNaN)};
    if (row.record.state == RunRecord::State::kFinished) {
      ++sum.finished;
      try {
        const auto flat = report::flatten_metrics(report::load_metrics(dir / "metrics.json"));
        for (size_t f = 0; f < sweep.figures.size(); ++f) {
          row.figures[f] = report::metric_number(flat, sweep.figures[f].metric).value_or(kNaN);
        }
      } catch (const std::exception&) {
        // A finished run without a readable metrics.json: its figures stay empty.
      }
    } else if (row.record.state == RunRecord::State::kFailed) {
      sum.failed.push_back({run.index, row.record.exit_code, row.record.message});
    } else {
      sum.missing.push_back(run.index);
    }
    rows.push_back(std::move(row));
  }
  fs::create_directories(out_dir);
  sum.table = out_dir / "results.csv";
  write_table(sweep, rows, sum.table);
  sum.report = out_dir / "report.html";
  write_page(sweep, rows, sum, write_plots(sweep, rows, out_dir), sum.report);
  return sum;
}

}  // namespace testbed::sweep
