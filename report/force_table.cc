#include "report/force_table.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "report/html_figure.h"
#include "report/metrics.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNoValue = "-";

// Columns a table shows: all but the optional ones no row has a value in.
std::vector<size_t> shown_columns(const std::vector<ForceTableRow>& rows) {
  const std::vector<ForceTableColumn>& columns = force_table_columns();
  std::vector<size_t> out;
  for (size_t c = 0; c < columns.size(); ++c) {
    bool any = !columns[c].optional;
    for (const ForceTableRow& row : rows) any = any || row.cells[c] != kNoValue;
    if (any) out.push_back(c);
  }
  return out;
}

// A metric for display; null (a step that never settled) and absent both read "-".
std::string force_cell(const RunData& run, const std::string& key) {
  if (const auto value = metric_number(run.flat, key)) return format_number(*value);
  const auto text = metric_text(run.flat, key);
  return text && *text != "null" ? *text : kNoValue;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

const std::vector<ForceTableColumn>& force_table_columns() {
  static const std::vector<ForceTableColumn> columns = {
      {"force_control.controller", "controller", false, false},
      {"force_control.step.rise_time_10_90_s", "rise 10-90 [s]", true, false},
      {"force_control.step.rise_time_5_95_s", "rise 5-95 [s]", true, false},
      {"force_control.step.overshoot_percent", "overshoot [%]", true, false},
      {"force_control.step.settling_time_5_s", "settling 5% [s]", true, false},
      {"force_control.step.settling_time_2_s", "settling 2% [s]", true, false},
      {"force_control.step.steady_state_error_N", "steady-state error [N]", true, false},
      {"force_control.step.peak_force_N", "peak force [N]", true, false},
      {"force_control.solve_time_us.mean", "solve mean [us]", true, false},
      {"force_control.solve_time_us.max", "solve max [us]", true, false},
      {"force_control.true_stiffness_N_m", "contact stiffness [N/m]", true, true},
      {"force_control.rls.stiffness_estimate_N_m", "stiffness estimate [N/m]", true, true},
      {"force_control.rls.stiffness_error_percent", "stiffness error [%]", true, true},
      {"force_control.rls.damping_estimate_N_s_m", "damping estimate [N s/m]", true, true},
      {"force_control.rls.damping_error_percent", "damping error [%]", true, true},
      {"outcome.status", "outcome", false, false},
  };
  return columns;
}

ForceTableRow force_table_row(const std::string& label, const RunData& run) {
  ForceTableRow row{label, run.folder, run.dir, {}};
  for (const ForceTableColumn& c : force_table_columns())
    row.cells.push_back(force_cell(run, c.key));
  return row;
}

ForceTableRow force_table_row(const ForceBaselineRow& baseline) {
  ForceTableRow row{baseline.label, baseline.source, std::nullopt, {}};
  const std::pair<const char*, const std::string*> given[] = {
      {"force_control.controller", &baseline.controller},
      {"force_control.step.rise_time_10_90_s", &baseline.rise_time_10_90_s},
      {"force_control.step.rise_time_5_95_s", &baseline.rise_time_5_95_s},
      {"force_control.step.overshoot_percent", &baseline.overshoot_percent},
      {"force_control.step.settling_time_5_s", &baseline.settling_time_5_s},
      {"force_control.step.settling_time_2_s", &baseline.settling_time_2_s}};
  for (const ForceTableColumn& c : force_table_columns()) {
    std::string text = kNoValue;
    for (const auto& [key, value] : given) {
      if (c.key == key && !value->empty()) text = *value;
    }
    row.cells.push_back(text);
  }
  return row;
}

std::vector<ForceTableRow> with_baseline(const std::vector<ForceTableRow>& ours,
                                         const std::vector<ForceBaselineRow>& baseline) {
  std::vector<bool> placed(baseline.size(), false);
  std::vector<ForceTableRow> out;
  for (const ForceTableRow& row : ours) {
    out.push_back(row);
    for (size_t b = 0; b < baseline.size(); ++b) {
      // Column 0 is the controller.
      if (!placed[b] && baseline[b].controller == row.cells[0]) {
        out.push_back(force_table_row(baseline[b]));
        placed[b] = true;
      }
    }
  }
  for (size_t b = 0; b < baseline.size(); ++b) {
    if (!placed[b]) out.push_back(force_table_row(baseline[b]));
  }
  return out;
}

std::string force_table_markdown(const std::vector<ForceTableRow>& rows) {
  const std::vector<ForceTableColumn>& columns = force_table_columns();
  const std::vector<size_t> shown = shown_columns(rows);
  std::string out = "| name | run |";
  std::string rule = "|---|---|";
  for (const size_t c : shown) {
    out += " " + markdown_escape(columns[c].header) + " |";
    rule += columns[c].numeric ? "---:|" : "---|";
  }
  out += "\n" + rule + "\n";
  for (const ForceTableRow& row : rows) {
    out += "| " + markdown_escape(row.label) + " | " + markdown_escape(row.origin) + " |";
    for (const size_t c : shown) out += " " + markdown_escape(row.cells[c]) + " |";
    out += "\n";
  }
  return out;
}

namespace {

// The page shows the step's headline columns so the table fits a 1280 px window; every column
// is in force_table.md and .csv, linked from the page.
bool on_page(const ForceTableColumn& c) {
  for (const char* detail :
       {"rise_time_5_95_s", "settling_time_5_s", "solve_time_us.mean", "true_stiffness_N_m",
        "rls.stiffness_estimate_N_m", "rls.damping_estimate_N_s_m", "rls.damping_error_percent",
        "force_control.controller"}) {
    if (c.key.find(detail) != std::string::npos) return false;
  }
  return true;
}

// A cell as a page shows it: numbers to the digits that mean something.
std::string page_cell(const std::string& text) {
  if (text.empty() || text == kNoValue) return text;
  size_t used = 0;
  try {
    const double v = std::stod(text, &used);
    if (used == text.size()) return format_for_page(v);
  } catch (const std::exception&) {
  }
  return text;  // "<2" (a bound quoted from the thesis), "completed"
}

}  // namespace

std::string force_table_html(const std::vector<ForceTableRow>& rows, const fs::path& page_dir) {
  const std::vector<ForceTableColumn>& columns = force_table_columns();
  std::vector<size_t> shown;
  for (const size_t c : shown_columns(rows)) {
    if (on_page(columns[c])) shown.push_back(c);
  }
  std::string out = "<table>\n<tr><th>name</th><th>run</th>";
  for (const size_t c : shown) {
    out += fmt::format("<th title=\"{}\">{}</th>", html_escape(columns[c].key),
                       html_escape(columns[c].header));
  }
  out += "</tr>\n";
  for (const ForceTableRow& row : rows) {
    std::string label = html_escape(row.label);
    if (row.run_dir) {
      if (const auto rel = path_from_page(*row.run_dir / "report.html", page_dir)) {
        label = fmt::format("<a href=\"{}\">{}</a>", html_escape(url_path(*rel)), label);
      }
    }
    const std::string where = row.run_dir ? row.run_dir->string() : row.origin;
    out += fmt::format("<tr><td>{}</td><td title=\"{}\">{}</td>", label, html_escape(where),
                       html_escape(row.origin));
    for (const size_t c : shown) {
      out += fmt::format("<td{}>{}</td>", columns[c].numeric ? " class=\"num\"" : "",
                         html_escape(page_cell(row.cells[c])));
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string force_table_csv_header() {
  std::string out = "table,label,run";
  for (const ForceTableColumn& c : force_table_columns()) out += "," + csv_field(c.key);
  return out + "\n";
}

std::string force_table_csv_rows(const std::vector<ForceTableRow>& rows, const std::string& table) {
  std::string out;
  for (const ForceTableRow& row : rows) {
    out += csv_field(table) + "," + csv_field(row.label) + "," + csv_field(row.origin);
    for (const std::string& c : row.cells) out += "," + csv_field(c);
    out += "\n";
  }
  return out;
}

}  // namespace testbed::report
