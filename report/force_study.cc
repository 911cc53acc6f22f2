#include "report/force_study.h"

#include <fmt/format.h>

#include <fstream>
#include <set>
#include <stdexcept>

#include "report/folder_listing.h"
#include "report/force_series.h"
#include "report/html_figure.h"
#include "report/html_page.h"
#include "report/line_chart.h"
#include "report/plot_canvas.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

constexpr const char* kControllerTable = "controllers";

struct Entry {
  std::string label;
  RunData run;
};

std::vector<Entry> load_entries(const std::vector<ForceStudyEntry>& entries) {
  std::vector<Entry> out;
  for (const ForceStudyEntry& e : entries) out.push_back({e.label, load_run(e.run_dir)});
  return out;
}

std::vector<ForceTableRow> table_rows(const std::vector<Entry>& entries) {
  std::vector<ForceTableRow> rows;
  for (const Entry& e : entries) rows.push_back(force_table_row(e.label, e.run));
  return rows;
}

// `column` over the force_control rows against time since the loop started, so runs whose
// approach took different times line up; nullopt if the run cannot say when that was.
std::optional<Series> control_series(const RunData& run, const char* column,
                                     const std::string& label) {
  if (!run.log || !run.log->has("t_s") || !run.log->has(column)) return std::nullopt;
  const auto t0 = control_start_s(run);
  if (!t0) return std::nullopt;
  const std::vector<size_t> rows = rows_in_phase(*run.log, ForcePhase::kForceControl);
  Series s{label, pick_rows(run.log->column("t_s"), rows),
           pick_rows(run.log->column(column), rows)};
  for (double& t : s.x) t -= *t0;
  if (!any_finite(s.y)) return std::nullopt;
  return s;
}

std::vector<fs::path> write_if_any(const LineChart& chart, const fs::path& stem) {
  if (chart.series.empty()) return {};
  return write_line_chart(chart, stem);
}

std::vector<fs::path> step_overlay(const std::vector<Entry>& controllers, const fs::path& stem) {
  LineChart chart{"Contact force step response, all controllers",
                  "time since force control start [s]",
                  "true contact force force_true_N [N]",
                  {}};
  std::optional<Series> reference;
  for (size_t i = 0; i < controllers.size(); ++i) {
    const Entry& e = controllers[i];
    if (auto s = control_series(e.run, "force_true_N", e.label)) {
      s->colour = series_colour(i);
      chart.series.push_back(*s);
    }
    if (!reference) reference = control_series(e.run, "force_ref_N", "reference (" + e.label + ")");
  }
  // Dashed on top, the line every response is judged against.
  if (reference) {
    reference->style = Series::Style::kDashed;
    reference->colour = kForeground;
    chart.series.push_back(*reference);
  }
  return write_if_any(chart, stem);
}

std::vector<fs::path> rls_convergence(const std::vector<const Entry*>& entries,
                                      const fs::path& stem) {
  LineChart chart{"RLS contact stiffness estimate",
                  "time since force control start [s]",
                  "stiffness [N/m]",
                  {}};
  std::vector<Series> truths;
  std::set<double> true_values;
  for (const Entry* e : entries) {
    // Only runs with a true stiffness to compare with (a linear-model plant has none), each
    // named by its folder: the same controller appears in several tables.
    const auto truth = metric_number(e->run.flat, "force_control.true_stiffness_N_m");
    if (!truth) continue;
    auto s = control_series(e->run, "rls_stiffness_N_m", e->run.folder);
    if (!s) continue;
    s->colour = series_colour(chart.series.size());
    chart.series.push_back(*s);
    // One dashed line per distinct plate, in the colour of its first run.
    if (truth && true_values.insert(*truth).second) {
      truths.push_back(level_line("true " + format_number(*truth) + " N/m", *s, *truth, s->colour));
    }
  }
  chart.series.insert(chart.series.end(), truths.begin(), truths.end());
  return write_if_any(chart, stem);
}

// Every run once, in the order given, however many tables name it.
std::vector<const Entry*> distinct_runs(const std::vector<Entry>& controllers,
                                        const std::vector<std::vector<Entry>>& tables) {
  std::vector<const Entry*> out;
  std::set<fs::path> seen;
  auto add = [&](const Entry& e) {
    std::error_code ec;
    if (seen.insert(fs::weakly_canonical(e.run.dir, ec)).second) out.push_back(&e);
  };
  for (const Entry& e : controllers) add(e);
  for (const auto& table : tables) {
    for (const Entry& e : table) add(e);
  }
  return out;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Whatever the identification tool left: every plot, summary.md verbatim, links to its
// Markdown and JSON files (summary.md, identification.json, ...). Its files are not copied, only
// linked, so a rerun of it shows here at once.
std::string identification_section(const fs::path& dir, const fs::path& page_dir) {
  std::string out = "<h2>Contact identification</h2>\n";
  const auto rel = path_from_page(dir, page_dir);
  std::error_code ec;
  if (!rel || !fs::is_directory(dir, ec)) {
    return out + fmt::format("<p class=\"missing\">No identification results: {} not found.</p>\n",
                             html_escape(dir.string()));
  }
  std::string links;
  for (const char* extension : {".md", ".json"}) {
    for (const fs::path& file : sorted_files(dir, extension)) {
      links += fmt::format(" <a href=\"{}\">{}</a>", html_escape(url_path(*rel / file.filename())),
                           html_escape(file.filename().string()));
    }
  }
  if (!links.empty()) out += "<p>Files:" + links + "</p>\n";
  if (fs::is_regular_file(dir / "summary.md", ec)) {
    out += "<pre>" + html_escape(read_text(dir / "summary.md")) + "</pre>\n";
  }
  for (const fs::path& png : sorted_files(dir, ".png")) {
    std::vector<fs::path> files = {png};
    fs::path svg = png;
    svg.replace_extension(".svg");
    if (fs::is_regular_file(svg, ec)) files.push_back(svg);
    out += html_figure(files, png.stem().string(), *rel);
  }
  return out;
}

std::string markdown_image(const std::string& alt, const std::vector<fs::path>& files) {
  if (files.empty()) return {};
  return "\n![" + alt + "](" + url_path(shown_file(files).filename()) + ")\n";
}

}  // namespace

std::vector<ForceBaselineRow> thesis_table_3_1() {
  const std::string source = "thesis Table 3.1";
  return {{"pid", "PID", source, "0.07", "0.09", "<2", "0.12", "0.15"},
          {"impedance_rls", "Adaptive", source, "0.65", "0.88", "<2", "0.93", "1.15"},
          {"lqg", "LQG", source, "0.07", "0.085", "9", "0.24", "0.3"},
          {"mpc", "MPC", source, "0.25", "0.29", "8", "0.51", "0.6"}};
}

std::vector<fs::path> write_force_study(const ForceStudyInput& input, const fs::path& out_dir) {
  // Everything is read before anything is written, so a typo in one folder leaves no half study.
  const std::vector<Entry> controllers = load_entries(input.controllers);
  std::vector<std::vector<Entry>> tables;
  for (const ForceStudyTable& t : input.extra_tables) tables.push_back(load_entries(t.entries));
  const std::vector<const Entry*> runs = distinct_runs(controllers, tables);
  if (runs.empty()) throw std::invalid_argument("write_force_study: no run folders given");
  fs::create_directories(out_dir);

  const std::vector<fs::path> overlay = step_overlay(controllers, out_dir / "step_overlay");
  const std::vector<fs::path> rls = rls_convergence(runs, out_dir / "rls_convergence");

  std::string md = "# " + input.title + "\n";
  std::string csv = force_table_csv_header();
  std::string body;
  if (!controllers.empty()) {
    const std::vector<ForceTableRow> rows = with_baseline(table_rows(controllers), input.baseline);
    md += "\n## Controllers: step response\n\n" + force_table_markdown(rows);
    csv += force_table_csv_rows(rows, kControllerTable);
    body += "<h2>Controllers: step response</h2>\n" + force_table_html(rows, out_dir);
    if (!input.baseline.empty()) {
      body +=
          "<p>Rows whose run column names a publication are quoted from it, each under our run "
          "of the same controller; a value such as \"&lt;2\" is a bound given there.</p>\n";
    }
  }
  // The comparison's plots right under its table; the further tables after them.
  body += "<div class=\"pair\">\n";
  if (!overlay.empty()) {
    body += html_figure(overlay, "True contact force after the step, all controllers");
  }
  if (!rls.empty()) {
    body += html_figure(rls, "RLS stiffness estimate against the true plate stiffness");
  }
  body += "</div>\n";
  for (size_t i = 0; i < tables.size(); ++i) {
    const std::vector<ForceTableRow> rows = table_rows(tables[i]);
    const std::string& title = input.extra_tables[i].title;
    md += "\n## " + markdown_escape(title) + "\n\n" + force_table_markdown(rows);
    csv += force_table_csv_rows(rows, title);
    body += "<h2>" + html_escape(title) + "</h2>\n" + force_table_html(rows, out_dir);
  }
  body +=
      "<p>\"-\": the run does not report this metric (or never reached it). Every column "
      "(rise 5-95 %, settling 5 %, solve times, RLS estimates): <a href=\"force_table.md\">"
      "force_table.md</a>, <a href=\"force_table.csv\">force_table.csv</a>.</p>\n";
  md += markdown_image("step response overlay", overlay) + markdown_image("RLS stiffness", rls);
  if (input.identification_dir) body += identification_section(*input.identification_dir, out_dir);
  body +=
      "<p>Files: <a href=\"force_table.md\">force_table.md</a> "
      "<a href=\"force_table.csv\">force_table.csv</a></p>\n";

  std::vector<fs::path> written = {out_dir / "force_table.md", out_dir / "force_table.csv",
                                   out_dir / "report.html"};
  write_text_file(written[0], md);
  write_text_file(written[1], csv);
  write_text_file(written[2], html_document(input.title, body));
  written.insert(written.end(), overlay.begin(), overlay.end());
  written.insert(written.end(), rls.begin(), rls.end());
  return written;
}

}  // namespace testbed::report
